#include "toebar_rigid_panhard_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace rigid_panhard::param_tables;
using wishbone::NamedPoint;

constexpr motive_param kKnuckleParams[] = {
    number("Mass", "kg", "mass of the knuckle").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, knuckle axes (those of the spindle at design)").greater_than(0),
    vector3("Location Lower", "m", "lower kingpin point on the axle, left side"),
    vector3("Location Upper", "m", "upper kingpin point on the axle, left side"),
    vector3("Location Draglink", "m", "the draglink's universal joint on the left knuckle"),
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
    vector3("Location Chassis", "m", "spherical joint on the steering link (the chassis if not steered)"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", wishbone::kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Knuckle", kKnuckleParams, "the steering knuckle turning on the axle about the kingpin"),
    object("Axle Tube", kTubeParams, "the beam carrying both knuckles, on a planar guide"),
    object("Tierod", kTierodParams, "the toe bar joining the knuckles"),
    object("Draglink", kDraglinkParams, "steering link (or chassis) to the left knuckle"),
    object("Panhard Rod", kPanhardParams, "lateral rod, axle tube to chassis"),
    object("Anti Roll Bar", kArbParams, "torsion bar on the chassis, its arms on the axle tube"),
    object("Spring", kSpringParams, "spring between chassis and axle tube"),
    object("Shock", kShockParams, "damper between chassis and axle tube"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> ToeBarRigidPanhardAxle::parameters() { return kParams; }

ToeBarRigidPanhardAxle::ToeBarRigidPanhardAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "toebar_rigid_panhard_axle")) {
  Params& p = params_;
  p.located = rigid_panhard::read_panhard(config);
  const ConfigValue& knuckle = require(config, "Knuckle");
  p.knuckle = axle::read_diag_body(knuckle);
  p.knuckle_com_R = read_vec3(knuckle, "COM");
  p.tierod = axle::read_diag_body(require(config, "Tierod"));
  p.draglink = axle::read_diag_body(require(config, "Draglink"));
  const NamedPoint kl = wishbone::point(config, "Knuckle", "Location Lower");
  const NamedPoint ku = wishbone::point(config, "Knuckle", "Location Upper");
  const NamedPoint kd = wishbone::point(config, "Knuckle", "Location Draglink");
  const NamedPoint tk = wishbone::point(config, "Tierod", "Location Knuckle");
  const NamedPoint dc = wishbone::point(config, "Draglink", "Location Chassis");
  // the kingpin and the draglink need lengths; the toe bar's ends must be
  // apart (off the centre plane)
  wishbone::require_distinct({{ku, kl}, {kd, dc}});
  for (const NamedPoint* q : {&kl, &ku, &tk}) axle::require_left(*q);
  p.kingpin_lower_R = kl.p_R, p.kingpin_upper_R = ku.p_R, p.knuckle_draglink_R = kd.p_R;
  p.tierod_knuckle_R = tk.p_R, p.draglink_chassis_R = dc.p_R;
}

Status ToeBarRigidPanhardAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    const Params& p = params_;
    const rigid_panhard::PanhardParams& l = p.located;
    tube_ = rigid_panhard::build_guided_tube(system, name_, X_WR, ctx.attach_to, l, summary_);
    const Vec3 tk_L = X_WR * p.tierod_knuckle_R, tk_R = X_WR * wishbone::on_side(p.tierod_knuckle_R, Side::Right);
    tierod_ = axle::add_body(system, name_ + "_tierodBody", p.tierod, 0.5 * (tk_L + tk_R), R_WR, summary_);
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * wishbone::on_side(p_R, s)); };
      // knuckle on the kingpin, spindle on the knuckle
      const Mat3 R_WK = R_WR * wishbone::R_RS(l.camber_rad, l.toe_rad, s);
      knuckle_[i] = axle::add_body(system, name_ + "_knuckle" + wishbone::suffix(s), p.knuckle, W(p.knuckle_com_R),
                                   R_WK, summary_);
      const Vec3 ku_W = W(p.kingpin_upper_R), kl_W = W(p.kingpin_lower_R);
      system.add_revolute(name_ + "_revoluteKingpin" + wishbone::suffix(s), tube_, knuckle_[i],
                          frame_from_z_axis(0.5 * (ku_W + kl_W), kl_W - ku_W));
      ++summary_.joints;
      const axle::SpindleBodies sb = axle::build_spindle(system, name_, X_WR, l.spindle, l.camber_rad, l.toe_rad,
                                                         l.axle_inertia, knuckle_[i], s, summary_);
      spindle_[i] = sb.spindle;
      axle_[i] = sb.axle;
      // toe bar: spherical on the left knuckle, universal on the right one
      if (s == Side::Left) {
        system.add_spherical(name_ + "_sphericalTierod_L", tierod_, knuckle_[i], wishbone::make_frame(tk_L, R_WR));
      } else {
        Mat3 R_RX;  // Chrono's chassis rotation times a quarter turn about x
        R_RX << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
        system.add_universal(name_ + "_universalTierod_R", tierod_, knuckle_[i],
                             wishbone::make_frame(tk_R, R_WR * R_RX));
      }
      ++summary_.joints;
    }
    // draglink: from the steering link to the left knuckle; its axes from
    // the cross product of the two ends' positions in V (Chrono's, in W)
    const Eigen::Isometry3d X_VR = ctx.X_VR;
    const Vec3 dc_V = X_VR * p.draglink_chassis_R, kd_V = X_VR * p.knuckle_draglink_R;
    Vec3 v = kd_V.cross(dc_V);
    if (!(v.norm() > 1e-9 * kd_V.norm() * dc_V.norm()))
      v = (dc_V - kd_V).cross(Vec3::UnitX());  // ends in line with V's origin
    const Mat3 R_WD = ctx.X_WV.rotation() * axle::direction_axes(v, dc_V - kd_V);
    const Vec3 dc_W = X_WR * p.draglink_chassis_R, kd_W = X_WR * p.knuckle_draglink_R;
    const BodyId draglink =
        axle::add_body(system, name_ + "_draglink", p.draglink, 0.5 * (dc_W + kd_W), R_WD, summary_);
    system.add_spherical(name_ + "_sphericalDraglink", draglink, ctx.tierod_anchor(), wishbone::make_frame(dc_W, R_WR));
    system.add_universal(name_ + "_universalDraglink", draglink, knuckle_[0], wishbone::make_frame(kd_W, R_WD));
    summary_.joints += 2;
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_toebar_rigid_panhard_axle", "0.1.0", motive::plugins::ToeBarRigidPanhardAxle)
