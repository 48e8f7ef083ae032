#include "leafspring_axle.h"

#include <numbers>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kSpindleParams[] = {
    number("Mass", "kg", "mass of the spindle").greater_than(0),
    vector3("COM", "m", "spindle centre (wheel centre), left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, spindle axes (y: spin axis)").greater_than(0),
    number("Radius", "m", "for display only").optional(),
    number("Width", "m", "for display only").optional(),
};

constexpr motive_param kTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored); the guide joint's centre"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kSpringParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    number("Spring Coefficient", "N/m", "the leaves' rate along the spring").at_least(0),
    number("Free Length", "m", "length at which the spring force is zero").greater_than(0),
    number("Preload", "N", "force pushing the ends apart").optional("0"),
    number("Minimum Length", "m", "with Maximum Length: Chrono's bump stop engages below").at_least(0).optional(),
    number("Maximum Length", "m", "with Minimum Length: Chrono's rebound stop engages above").at_least(0).optional(),
};

constexpr motive_param kShockParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    number("Damping Coefficient", "N s/m", "damping at low speed").at_least(0),
    number("Degressivity Compression", "s/m", "with Degressivity Expansion: force c v / (1 - d v) compressing")
        .at_least(0)
        .optional("0"),
    number("Degressivity Expansion", "s/m", "with Degressivity Compression: force c v / (1 + d v) extending")
        .at_least(0)
        .optional("0"),
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the axle tube"),
    object("Axle Tube", kTubeParams, "the beam, rolling and rising on its guide"),
    object("Spring", kSpringParams, "the leaf spring's rate, chassis to axle"),
    object("Shock", kShockParams, "damper between chassis and axle"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> LeafspringAxle::parameters() { return kParams; }

LeafspringAxle::LeafspringAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "leafspring_axle")) {
  constexpr double kDegree = std::numbers::pi / 180;
  Params& p = params_;
  p.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  p.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  p.spindle = axle::read_spindle(config);
  axle::require_left(wishbone::point(config, "Spindle", "COM"));
  const ConfigValue& tube = require(config, "Axle Tube");
  p.tube = axle::read_diag_body(tube);
  p.tube_com_R = read_vec3(tube, "COM");
  p.spring = axle::read_chrono_tsda(require(config, "Spring"), "Location Axle", true, false);
  p.shock = axle::read_chrono_tsda(require(config, "Shock"), "Location Axle", false, true);
  p.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");
}

Status LeafspringAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    axle::require_unsteered(ctx, "a LeafspringAxle");
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    const BodyId chassis = ctx.attach_to;
    const Params& p = params_;
    const Vec3 com_W = X_WR * p.tube_com_R;
    tube_ = axle::add_body(system, name_ + "_axleTube", p.tube, com_W, R_WR, summary_);
    // the guide: the tube rolls about R's x and slides along R's z
    system.add_revolute_translational(name_ + "_axleTubeGuide", tube_, com_W, R_WR.col(0), chassis, com_W, R_WR.col(2));
    ++summary_.joints;
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      const axle::SpindleBodies sb = axle::build_spindle(system, name_, X_WR, p.spindle, p.camber_rad, p.toe_rad,
                                                         p.axle_inertia, tube_, s, summary_);
      spindle_[i] = sb.spindle;
      axle_[i] = sb.axle;
      for (const auto& [tag, t] : {std::pair{"_spring", &p.spring}, std::pair{"_shock", &p.shock}}) {
        system.add_force_element(axle::make_chrono_tsda(system, name_ + tag + wishbone::suffix(s), chassis,
                                                        X_WR * wishbone::on_side(t->p_chassis_R, s), tube_,
                                                        X_WR * wishbone::on_side(t->p_other_R, s), *t));
        ++summary_.forces;
      }
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_leafspring_axle", "0.1.0", motive::plugins::LeafspringAxle)
