#include "rigid_pinned_axle.h"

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
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Pin Location", "m", "the roll pin on the chassis (axis along the suspension's x)"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    object("Spindle", kSpindleParams, "the wheel carrier turning on the axle tube"),
    object("Tube", kTubeParams, "the rigid axle, pinned to the chassis"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> RigidPinnedAxle::parameters() { return kParams; }

RigidPinnedAxle::RigidPinnedAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "rigid_pinned_axle")) {
  params_.spindle = axle::read_spindle(config);
  axle::require_left(wishbone::point(config, "Spindle", "COM"));
  const ConfigValue& tube = require(config, "Tube");
  params_.tube = axle::read_diag_body(tube);
  params_.tube_com_R = read_vec3(tube, "COM");
  params_.pin_R = read_vec3(tube, "Pin Location");
  params_.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");
}

Status RigidPinnedAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    axle::require_unsteered(ctx, "a RigidPinnedAxle");
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    tube_ = axle::add_body(system, name_ + "_axleTube", params_.tube, X_WR * params_.tube_com_R, R_WR, summary_);
    // the pin: a revolute about R's x
    system.add_revolute(name_ + "_axlePin", tube_, ctx.attach_to, frame_from_z_axis(X_WR * params_.pin_R, R_WR.col(0)));
    ++summary_.joints;
    for (Side s : wishbone::kSides) {
      const axle::SpindleBodies sb =
          axle::build_spindle(system, name_, X_WR, params_.spindle, 0, 0, params_.axle_inertia, tube_, s, summary_);
      spindle_[wishbone::index(s)] = sb.spindle;
      axle_[wishbone::index(s)] = sb.axle;
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rigid_pinned_axle", "0.1.0", motive::plugins::RigidPinnedAxle)
