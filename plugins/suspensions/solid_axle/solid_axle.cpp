#include "solid_axle.h"

#include <numbers>

namespace motive::plugins {

namespace {

using namespace motive::param;
using wishbone::NamedPoint;

constexpr motive_param kSpindleParams[] = {
    number("Mass", "kg", "mass of the spindle").greater_than(0),
    vector3("COM", "m", "spindle centre (wheel centre), left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, spindle axes (y: spin axis)").greater_than(0),
    number("Radius", "m", "for display only").optional(),
    number("Width", "m", "for display only").optional(),
};

constexpr motive_param kKnuckleParams[] = {
    number("Mass", "kg", "mass of the knuckle").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, knuckle axes (those of the spindle at design)").greater_than(0),
    vector3("Location Lower", "m", "lower kingpin point on the axle, left side"),
    vector3("Location Upper", "m", "upper kingpin point on the axle, left side"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kLinkParams[] = {
    number("Mass", "kg", "mass of the link").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, link axes (z along the link)").greater_than(0),
    vector3("Location Axle", "m", "spherical joint on the axle tube, left side"),
    vector3("Location Chassis", "m", "universal joint on the chassis, left side"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kTrackbarParams[] = {
    number("Mass", "kg", "mass of the trackbar").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Axle", "m", "spherical joint on the axle tube (as given, not mirrored)"),
    vector3("Location Chassis", "m", "spherical joint on the chassis (as given, not mirrored)"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kTierodParams[] = {
    number("Mass", "kg", "mass of the tierod").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Knuckle", "m", "joint on the knuckle, left side (spherical left, universal right)"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kDraglinkParams[] = {
    number("Mass", "kg", "mass of the draglink").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, draglink axes (z along the link)").greater_than(0),
    vector3("Location Chassis", "m", "spherical joint on the steering link (the chassis if not steered)"),
    vector3("Location Bell Crank", "m", "universal joint on the bell crank"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kCrankParams[] = {
    number("Mass", "kg", "mass of the bell crank").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, the draglink's axes").greater_than(0),
    vector3("Location Tierod", "m", "point held in the tierod's plane normal to y"),
    vector3("Location Axle", "m", "revolute joint on the axle tube, about the suspension's z axis"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kSpringParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    MOTIVE_WISHBONE_TSDA_LAWS,
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Knuckle", kKnuckleParams, "the steering knuckle turning on the axle about the kingpin"),
    object("Upper Link", kLinkParams, "upper locating link, chassis to axle"),
    object("Lower Link", kLinkParams, "lower locating link, chassis to axle"),
    object("Axle Tube", kTubeParams, "the beam carrying both knuckles"),
    object("Trackbar", kTrackbarParams, "Panhard rod, axle to chassis").optional("none (Chrono requires one)"),
    object("Tierod", kTierodParams, "the rod joining the knuckles"),
    object("Draglink", kDraglinkParams, "steering link (or chassis) to bell crank"),
    object("Bell Crank", kCrankParams, "lever on the axle moving the tierod"),
    object("Spring", kSpringParams, "coil spring between chassis and axle"),
    object("Shock", kSpringParams, "damper between chassis and axle"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

SolidAxle::Link read_link(const ConfigValue& config, const std::string& key) {
  const ConfigValue& node = require(config, key);
  SolidAxle::Link l;
  l.body = axle::read_diag_body(node);
  l.p_RBo_R = read_vec3(node, "COM");
  l.axle_R = read_vec3(node, "Location Axle");
  l.chassis_R = read_vec3(node, "Location Chassis");
  return l;
}

}  // namespace

std::span<const motive_param> SolidAxle::parameters() { return kParams; }

SolidAxle::SolidAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "solid_axle")) {
  constexpr double kDegree = std::numbers::pi / 180;
  Params& p = params_;
  p.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  p.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  p.spindle = axle::read_spindle(config);
  const ConfigValue& knuckle = require(config, "Knuckle");
  p.knuckle = axle::read_diag_body(knuckle);
  p.knuckle_com_R = read_vec3(knuckle, "COM");
  p.upper = read_link(config, "Upper Link");
  p.lower = read_link(config, "Lower Link");
  const ConfigValue& tube = require(config, "Axle Tube");
  p.tube = axle::read_diag_body(tube);
  p.tube_com_R = read_vec3(tube, "COM");
  const ConfigValue& tierod = require(config, "Tierod");
  p.tierod = axle::read_diag_body(tierod);
  p.draglink = axle::read_diag_body(require(config, "Draglink"));
  p.crank = axle::read_diag_body(require(config, "Bell Crank"));
  p.spring = wishbone::read_tsda(require(config, "Spring"), "Location Axle", true, false);
  p.shock = wishbone::read_tsda(require(config, "Shock"), "Location Axle", false, true);
  p.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");

  // the hardpoints, checked: every link has a length, every body's axes a
  // plane to come from, every left-side point is off the centre plane
  const NamedPoint sc = wishbone::point(config, "Spindle", "COM");
  const NamedPoint kl = wishbone::point(config, "Knuckle", "Location Lower");
  const NamedPoint ku = wishbone::point(config, "Knuckle", "Location Upper");
  const NamedPoint ula = wishbone::point(config, "Upper Link", "Location Axle");
  const NamedPoint ulc = wishbone::point(config, "Upper Link", "Location Chassis");
  const NamedPoint lla = wishbone::point(config, "Lower Link", "Location Axle");
  const NamedPoint llc = wishbone::point(config, "Lower Link", "Location Chassis");
  const NamedPoint tk = wishbone::point(config, "Tierod", "Location Knuckle");
  const NamedPoint dc = wishbone::point(config, "Draglink", "Location Chassis");
  const NamedPoint db = wishbone::point(config, "Draglink", "Location Bell Crank");
  const NamedPoint bt = wishbone::point(config, "Bell Crank", "Location Tierod");
  const NamedPoint ba = wishbone::point(config, "Bell Crank", "Location Axle");
  wishbone::require_distinct(
      {{ku, kl},
       {ula, ulc},
       {lla, llc},
       {ula, lla},
       {dc, db},
       {ba, db},
       {ba, bt},
       {db, bt},
       {wishbone::point(config, "Spring", "Location Chassis"), wishbone::point(config, "Spring", "Location Axle")},
       {wishbone::point(config, "Shock", "Location Chassis"), wishbone::point(config, "Shock", "Location Axle")}});
  wishbone::require_not_collinear(lla, ula, ulc, "the upper link and the lower link's axle point");
  wishbone::require_not_collinear(ula, llc, lla, "the lower link and the upper link's axle point");
  wishbone::require_not_collinear(lla, db, dc, "the draglink and the lower link's axle point");
  for (const NamedPoint* q : {&sc, &kl, &ku, &ula, &lla, &tk}) axle::require_left(*q);
  p.kingpin_lower_R = kl.p_R, p.kingpin_upper_R = ku.p_R;
  p.upper.axle_R = ula.p_R, p.upper.chassis_R = ulc.p_R;
  p.lower.axle_R = lla.p_R, p.lower.chassis_R = llc.p_R;
  p.tierod_knuckle_R = tk.p_R;
  p.draglink_chassis_R = dc.p_R, p.draglink_crank_R = db.p_R;
  p.crank_tierod_R = bt.p_R, p.crank_axle_R = ba.p_R;

  if (const ConfigValue* tb = config.find("Trackbar")) {
    Params::Trackbar t;
    t.body = axle::read_diag_body(*tb);
    const NamedPoint a = wishbone::point(config, "Trackbar", "Location Axle");
    const NamedPoint c = wishbone::point(config, "Trackbar", "Location Chassis");
    wishbone::require_distinct({{a, c}});
    t.axle_R = a.p_R, t.chassis_R = c.p_R;
    p.trackbar = t;
  }
}

Status SolidAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    const BodyId chassis = ctx.attach_to;
    const Params& p = params_;
    const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * p_R); };

    tube_ = axle::add_body(system, name_ + "_axleTube", p.tube, W(p.tube_com_R), R_WR, summary_);
    if (p.trackbar) {
      const Vec3 a_W = W(p.trackbar->axle_R), c_W = W(p.trackbar->chassis_R);
      const BodyId bar =
          axle::add_body(system, name_ + "_trackbar", p.trackbar->body, 0.5 * (a_W + c_W), R_WR, summary_);
      system.add_spherical(name_ + "_sphericalTrackbarAxle", bar, tube_, wishbone::make_frame(a_W, R_WR));
      system.add_spherical(name_ + "_sphericalTrackbarChassis", bar, chassis, wishbone::make_frame(c_W, R_WR));
      summary_.joints += 2;
    }
    const Vec3 tk_L = W(p.tierod_knuckle_R), tk_R = W(wishbone::on_side(p.tierod_knuckle_R, Side::Right));
    tierod_ = axle::add_body(system, name_ + "_tierodBody", p.tierod, 0.5 * (tk_L + tk_R), R_WR, summary_);
    for (Side s : wishbone::kSides) build_side(ctx, s);
    build_steering_linkage(ctx);
  });
}

void SolidAxle::build_side(const BuildContext& ctx, Side s) {
  using wishbone::on_side;
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const BodyId chassis = ctx.attach_to;
  const Params& p = params_;
  const std::string sfx = wishbone::suffix(s);
  const int i = wishbone::index(s);
  // this side's points in R and in W
  const auto R = [&](const Vec3& p_R) { return on_side(p_R, s); };
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * on_side(p_R, s)); };

  // knuckle: axes of the spindle at design (Chrono sets both so)
  const Mat3 R_WK = R_WR * wishbone::R_RS(p.camber_rad, p.toe_rad, s);
  knuckle_[i] = axle::add_body(system, name_ + "_knuckle" + sfx, p.knuckle, W(p.knuckle_com_R), R_WK, summary_);
  const axle::SpindleBodies sb = axle::build_spindle(system, name_, X_WR, p.spindle, p.camber_rad, p.toe_rad,
                                                     p.axle_inertia, knuckle_[i], s, summary_);
  spindle_[i] = sb.spindle;
  axle_[i] = sb.axle;

  // links: y normal to the plane of the link and the other link's axle
  // point, z along the link (Chrono's ChSolidAxle); universal on the chassis
  // crossing the chassis-side x and the link-side y, spherical on the axle
  const Vec3 ula = R(p.upper.axle_R), ulc = R(p.upper.chassis_R);
  const Vec3 lla = R(p.lower.axle_R), llc = R(p.lower.chassis_R);
  const Mat3 R_RU = axle::direction_axes((ula - lla).cross(ulc - lla), ulc - ula);
  const Mat3 R_RL = axle::direction_axes((llc - ula).cross(lla - ula), lla - llc);
  const auto add_link = [&](const Link& l, const Mat3& R_RB, const char* tag) {
    const BodyId link = axle::add_body(system, name_ + "_" + tag + sfx, l.body, W(l.p_RBo_R), R_WR * R_RB, summary_);
    system.add_universal(name_ + "_universal" + tag + sfx, chassis, link,
                         wishbone::make_frame(W(l.chassis_R), R_WR * R_RB));
    system.add_spherical(name_ + "_spherical" + tag + sfx, tube_, link, wishbone::make_frame(W(l.axle_R), R_WR));
    summary_.joints += 2;
  };
  add_link(p.upper, R_RU, "upperLink");
  add_link(p.lower, R_RL, "lowerLink");

  // kingpin: the knuckle turns on the axle about the line from the upper to
  // the lower point
  const Vec3 ku_W = W(p.kingpin_upper_R), kl_W = W(p.kingpin_lower_R);
  system.add_revolute(name_ + "_revoluteKingpin" + sfx, tube_, knuckle_[i],
                      frame_from_z_axis(0.5 * (ku_W + kl_W), kl_W - ku_W));
  ++summary_.joints;

  // tierod: spherical on the left knuckle, universal on the right one with
  // its cross along R's x (in the rod) and R's z (in the knuckle)
  const Vec3 tk_W = W(p.tierod_knuckle_R);
  if (s == Side::Left) {
    system.add_spherical(name_ + "_sphericalTierod" + sfx, tierod_, knuckle_[i], wishbone::make_frame(tk_W, R_WR));
  } else {
    Mat3 R_RX;  // Chrono's chassis rotation times a quarter turn about x
    R_RX << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
    system.add_universal(name_ + "_universalTierod" + sfx, tierod_, knuckle_[i],
                         wishbone::make_frame(tk_W, R_WR * R_RX));
  }
  ++summary_.joints;

  wishbone::add_tsda(system, name_ + "_spring" + sfx, chassis, tube_, X_WR, p.spring, s, summary_);
  wishbone::add_tsda(system, name_ + "_shock" + sfx, chassis, tube_, X_WR, p.shock, s, summary_);
}

void SolidAxle::build_steering_linkage(const BuildContext& ctx) {
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const Params& p = params_;
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * p_R); };
  const Vec3 dc = p.draglink_chassis_R, db = p.draglink_crank_R;
  // the draglink's axes (and the crank's): y normal to the plane of the
  // draglink and the lower link's left axle point, z from the crank to the
  // steering end
  const Mat3 R_RD = axle::direction_axes((db - p.lower.axle_R).cross(dc - p.lower.axle_R), dc - db);
  const BodyId draglink =
      axle::add_body(system, name_ + "_draglink", p.draglink, W(0.5 * (dc + db)), R_WR * R_RD, summary_);
  system.add_spherical(name_ + "_sphericalDraglink", draglink, ctx.tierod_anchor(), wishbone::make_frame(W(dc), R_WR));
  const BodyId crank = axle::add_body(system, name_ + "_bellCrank", p.crank,
                                      W((db + p.crank_axle_R + p.crank_tierod_R) / 3.0), R_WR * R_RD, summary_);
  system.add_universal(name_ + "_universalDraglink", draglink, crank, wishbone::make_frame(W(db), R_WR * R_RD));
  system.add_revolute(name_ + "_revoluteBellCrank", crank, tube_, wishbone::make_frame(W(p.crank_axle_R), R_WR));
  // the crank's tierod point stays in the tierod's plane normal to R's y
  Mat3 R_RP;
  R_RP << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
  system.add_point_on_plane(name_ + "_pointPlaneBellCrank", tierod_, crank,
                            wishbone::make_frame(W(p.crank_tierod_R), R_WR * R_RP));
  summary_.joints += 4;
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_solid_axle", "0.1.0", motive::plugins::SolidAxle)
