#include "toebar_dedion_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace leafspring::param_tables;
using wishbone::NamedPoint;

constexpr motive_param kKnuckleParams[] = {
    number("Mass", "kg", "mass of the knuckle").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, knuckle axes (those of the spindle at design)").greater_than(0),
    vector3("Location Lower", "m", "lower kingpin point on the axle, left side"),
    vector3("Location Upper", "m", "upper kingpin point on the axle, left side"),
    vector3("Location Draglink", "m", "draglink joint on the knuckle: y > 0 the left knuckle, y < 0 the right one"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kTierodParams[] = {
    number("Mass", "kg", "mass of the toe bar").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Knuckle", "m", "joint on the knuckle, left side (spherical left, universal right)"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kDraglinkParams[] = {
    number("Mass", "kg", "mass of the draglink").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, draglink axes (z along the link)").greater_than(0),
    vector3("Location Chassis", "m", "spherical joint on the steering link (the chassis if not steered), not mirrored"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Knuckle", kKnuckleParams, "the steering knuckle turning on the axle about the kingpin"),
    object("Axle Tube", dedion::param_tables::kTubeParams, "the beam, on the push bar's joint and the Watt linkage"),
    object("Watt Mechanism", dedion::param_tables::kWattParams, "the lateral guide: a centre link and two side links"),
    object("Tierod", kTierodParams, "the toe bar joining the knuckles"),
    object("Draglink", kDraglinkParams, "steering link (or chassis) to one knuckle"),
    object("Spring", kSpringParams, "spring between chassis and axle tube"),
    object("Shock", kShockParams, "damper between chassis and axle tube"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> ToeBarDeDionAxle::parameters() { return kParams; }

ToeBarDeDionAxle::ToeBarDeDionAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "toebar_dedion_axle")) {
  Params& p = params_;
  p.dedion = dedion::read_dedion(config, dedion::WattPivot::Midpoint);
  const ConfigValue& knuckle = require(config, "Knuckle");
  p.knuckle = axle::read_diag_body(knuckle);
  p.knuckle_com_R = read_vec3(knuckle, "COM");
  p.tierod = axle::read_diag_body(require(config, "Tierod"));
  p.draglink = axle::read_diag_body(require(config, "Draglink"));
  const NamedPoint kl = wishbone::point(config, "Knuckle", "Location Lower");
  const NamedPoint ku = wishbone::point(config, "Knuckle", "Location Upper");
  NamedPoint kd = wishbone::point(config, "Knuckle", "Location Draglink");
  const NamedPoint tk = wishbone::point(config, "Tierod", "Location Knuckle");
  const NamedPoint dc = wishbone::point(config, "Draglink", "Location Chassis");
  // Chrono's reader: a negative y names the right knuckle
  if (kd.p_R.y() < 0) {
    p.actuated = Side::Right;
    kd.p_R.y() = -kd.p_R.y();
  }
  // the kingpin and the draglink need lengths; the toe bar's ends must be
  // apart (off the centre plane)
  wishbone::require_distinct({{ku, kl}});
  if (!((wishbone::on_side(kd.p_R, p.actuated) - dc.p_R).norm() > 1e-6))
    throw ConfigError(dc.where->where, dc.label + ": coincides with " + kd.label + " (the draglink needs a length)");
  for (const NamedPoint* q : {&kl, &ku, &tk}) axle::require_left(*q);
  p.kingpin_lower_R = kl.p_R, p.kingpin_upper_R = ku.p_R, p.knuckle_draglink_R = kd.p_R;
  p.tierod_knuckle_R = tk.p_R, p.draglink_chassis_R = dc.p_R;
}

Status ToeBarDeDionAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    const BodyId chassis = ctx.attach_to;
    const Params& p = params_;
    const leafspring::LeafParams& leaf = p.dedion.leaf;
    tube_ = dedion::build_guided_tube(system, name_, X_WR, chassis, p.dedion, summary_);
    const Vec3 tk_L = X_WR * p.tierod_knuckle_R, tk_R = X_WR * wishbone::on_side(p.tierod_knuckle_R, Side::Right);
    tierod_ = axle::add_body(system, name_ + "_tierodBody", p.tierod, 0.5 * (tk_L + tk_R), R_WR, summary_);
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * wishbone::on_side(p_R, s)); };
      const Mat3 R_WK = R_WR * wishbone::R_RS(leaf.camber_rad, leaf.toe_rad, s);
      knuckle_[i] = axle::add_body(system, name_ + "_knuckle" + wishbone::suffix(s), p.knuckle, W(p.knuckle_com_R),
                                   R_WK, summary_);
      const Vec3 ku_W = W(p.kingpin_upper_R), kl_W = W(p.kingpin_lower_R);
      system.add_revolute(name_ + "_revoluteKingpin" + wishbone::suffix(s), tube_, knuckle_[i],
                          frame_from_z_axis(0.5 * (ku_W + kl_W), kl_W - ku_W));
      ++summary_.joints;
      const axle::SpindleBodies sb = axle::build_spindle(system, name_, X_WR, leaf.spindle, leaf.camber_rad,
                                                         leaf.toe_rad, leaf.axle_inertia, knuckle_[i], s, summary_);
      spindle_[i] = sb.spindle;
      axle_[i] = sb.axle;
      if (s == Side::Left) {
        system.add_spherical(name_ + "_sphericalTierod_L", tierod_, knuckle_[i], wishbone::make_frame(tk_L, R_WR));
      } else {
        Mat3 R_RX;  // Chrono's chassis rotation times a quarter turn about x
        R_RX << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
        system.add_universal(name_ + "_universalTierod_R", tierod_, knuckle_[i],
                             wishbone::make_frame(tk_R, R_WR * R_RX));
      }
      ++summary_.joints;
      leafspring::add_spring_and_shock(system, name_, X_WR, chassis, tube_, leaf, s, summary_);
    }
    // the draglink, spherical at both ends (its spin about its own axis is
    // free, held only by its inertia, as in Chrono)
    const Vec3 kd_R = wishbone::on_side(p.knuckle_draglink_R, p.actuated);
    const Eigen::Isometry3d X_VR = ctx.X_VR;
    const Vec3 dc_V = X_VR * p.draglink_chassis_R, kd_V = X_VR * kd_R;
    Vec3 v = kd_V.cross(dc_V);
    if (!(v.norm() > 1e-9 * kd_V.norm() * dc_V.norm()))
      v = (dc_V - kd_V).cross(Vec3::UnitX());  // ends in line with V's origin
    if (!(v.norm() > 0)) v = (dc_V - kd_V).cross(Vec3::UnitZ());
    const Mat3 R_WD = ctx.X_WV.rotation() * axle::direction_axes(v, dc_V - kd_V);
    const Vec3 dc_W = X_WR * p.draglink_chassis_R, kd_W = X_WR * kd_R;
    const BodyId draglink =
        axle::add_body(system, name_ + "_draglink", p.draglink, 0.5 * (dc_W + kd_W), R_WD, summary_);
    system.add_spherical(name_ + "_sphericalDraglinkPitman", draglink, ctx.tierod_anchor(),
                         wishbone::make_frame(dc_W, R_WR));
    system.add_spherical(name_ + "_sphericalDraglinkKnuckle", draglink, knuckle_[wishbone::index(p.actuated)],
                         wishbone::make_frame(kd_W, R_WR));
    summary_.joints += 2;
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_toebar_dedion_axle", "0.1.0", motive::plugins::ToeBarDeDionAxle)
