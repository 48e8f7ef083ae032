#include "three_link_irs.h"

#include <cstdio>

namespace motive::plugins {

namespace {

using namespace motive::param;
using wishbone::kBushingParams;
using wishbone::kSpindleParams;
using wishbone::NamedPoint;

constexpr motive_param kArmParams[] = {
    number("Mass", "kg", "mass of the trailing arm").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, arm axes (x spindle to chassis point)")
        .greater_than(0),
    number("Radius", "m", "for display only").optional(),
    vector3("Location Chassis", "m", "spherical joint on the chassis, left side"),
    vector3("Location Spindle", "m", "where the arm carries the spindle, left side (sets the arm's axes)"),
    object("Bushing Data Chassis", kBushingParams, "a bushing to the chassis instead of the spherical joint")
        .optional(),
};

constexpr motive_param kLinkParams[] = {
    number("Mass", "kg", "mass of the link").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, link axes (x chassis to arm end)")
        .greater_than(0),
    number("Radius", "m", "for display only").optional(),
    vector3("Location Chassis", "m", "universal joint on the chassis, left side"),
    vector3("Location Arm", "m", "spherical joint on the trailing arm, left side"),
    vector3("Universal Joint Axis", "-", "the universal joint's axis turning with the link (frame x), left side"),
    object("Bushing Data Arm", kBushingParams, "a bushing to the arm instead of the spherical joint").optional(),
    object("Bushing Data Chassis", kBushingParams, "a bushing to the chassis instead of the universal joint")
        .optional(),
};

constexpr motive_param kSpringParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Arm", "m", "end on the trailing arm, left side"),
    MOTIVE_WISHBONE_TSDA_LAWS,
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the trailing arm"),
    object("Trailing Arm", kArmParams, "the arm carrying the spindle"),
    object("Upper Link", kLinkParams, "upper link between chassis and arm"),
    object("Lower Link", kLinkParams, "lower link between chassis and arm"),
    object("Spring", kSpringParams, "coil spring between chassis and arm"),
    object("Shock", kSpringParams, "damper between chassis and arm"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

std::string format(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

// Chrono's axes for the arm and the links: x along `x`, y = z_R cross x,
// z = x cross y.
Mat3 level_axes(const Vec3& x_R) {
  const Vec3 x = x_R.normalized();
  const Vec3 y = Vec3::UnitZ().cross(x).normalized();
  Mat3 R;
  R << x, y, x.cross(y);
  return R;
}

// A direction that must not be vertical (the axes above need a horizontal
// part): throws at `where`.
void require_not_vertical(const Vec3& d, const ConfigValue& where, const std::string& what) {
  if (!(d.norm() > 1e-9) || !(Vec3::UnitZ().cross(d.normalized()).norm() > 1e-6))
    throw ConfigError(where.where, what + " must not be vertical or zero, got " + format(d));
}

ThreeLinkIRS::Link read_link(const ConfigValue& config, const std::string& key) {
  const ConfigValue& node = require(config, key);
  ThreeLinkIRS::Link l;
  l.body = independent::read_principal_body(node);
  l.chassis = read_vec3(node, "Location Chassis");
  l.arm = read_vec3(node, "Location Arm");
  const Vec3 axis = read_vec3(node, "Universal Joint Axis");
  require_not_vertical(axis, require(node, "Universal Joint Axis"), "the universal joint axis");
  l.axis = axis.normalized();
  require_not_vertical(l.arm - l.chassis, require(node, "Location Arm"), "the link (chassis end to arm end)");
  if (const ConfigValue* b = node.find("Bushing Data Arm")) l.bushing_arm = wishbone::read_bushing(*b);
  if (const ConfigValue* b = node.find("Bushing Data Chassis")) l.bushing_chassis = wishbone::read_bushing(*b);
  return l;
}

}  // namespace

std::span<const motive_param> ThreeLinkIRS::parameters() { return kParams; }

ThreeLinkIRS::ThreeLinkIRS(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "three_link_irs")) {
  using wishbone::point;
  params_.carrier = independent::read_wheel_carrier(config, "");
  const ConfigValue& arm = require(config, "Trailing Arm");
  params_.arm = independent::read_principal_body(arm);
  if (const ConfigValue* b = arm.find("Bushing Data Chassis")) params_.arm_bushing = wishbone::read_bushing(*b);

  const NamedPoint ac = point(config, "Trailing Arm", "Location Chassis");
  const NamedPoint as = point(config, "Trailing Arm", "Location Spindle");
  const NamedPoint uc = point(config, "Upper Link", "Location Chassis");
  const NamedPoint ua = point(config, "Upper Link", "Location Arm");
  const NamedPoint lc = point(config, "Lower Link", "Location Chassis");
  const NamedPoint la = point(config, "Lower Link", "Location Arm");
  const NamedPoint kc = point(config, "Spring", "Location Chassis");
  const NamedPoint ka = point(config, "Spring", "Location Arm");
  const NamedPoint dc = point(config, "Shock", "Location Chassis");
  const NamedPoint da = point(config, "Shock", "Location Arm");
  wishbone::require_distinct({{ac, as}, {uc, ua}, {lc, la}, {kc, ka}, {dc, da}, {ac, ua}, {ac, la}, {ua, la}});
  // the arm turns about its chassis joint; the two links' ends on it must
  // not lie on one line with that joint, or the arm could spin about it
  require_not_collinear(ac, ua, la, "the arm's chassis joint and the two links' ends on it");
  require_not_vertical(ac.p_R - as.p_R, *ac.where, "the trailing arm (spindle point to chassis point)");
  for (const NamedPoint* q : {&as, &ua, &la, &ka, &da}) independent::require_left(*q);

  params_.arm_chassis = ac.p_R, params_.arm_spindle = as.p_R;
  params_.upper = read_link(config, "Upper Link");
  params_.lower = read_link(config, "Lower Link");
  params_.spring = wishbone::read_tsda(require(config, "Spring"), "Location Arm", true, false);
  params_.shock = wishbone::read_tsda(require(config, "Shock"), "Location Arm", false, true);
}

Status ThreeLinkIRS::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    for (Side s : wishbone::kSides) build_side(ctx, s);
  });
}

void ThreeLinkIRS::build_side(const BuildContext& ctx, Side s) {
  using independent::JointKind;
  using wishbone::on_side;
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const BodyId chassis = ctx.attach_to;
  const std::string sfx = wishbone::suffix(s);
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * on_side(p_R, s)); };
  const Params& p = params_;
  const int i = wishbone::index(s);

  const auto add_body = [&](const std::string& tag, const wishbone::BodyParams& b, const Mat3& R_RB) {
    BodySpec spec;
    spec.name = name_ + "_" + tag + sfx;
    spec.mass = b.mass;
    spec.inertia_B = wishbone::side_inertia(b.inertia, false, R_RB, s);
    spec.position_W = W(b.p_RBo_R);
    spec.orientation_WB = Quat(R_WR * R_RB);
    ++summary_.bodies;
    return system.add_body(spec);
  };

  arm_[i] = add_body("arm", p.arm, level_axes(on_side(p.arm_chassis, s) - on_side(p.arm_spindle, s)));
  independent::add_joint(system, name_ + "_sphericalArm" + sfx, JointKind::Spherical, chassis, arm_[i],
                         wishbone::make_frame(W(p.arm_chassis), R_WR), p.arm_bushing, summary_);
  const wishbone::SideBodies sb = independent::build_spindle_on(system, name_, X_WR, p.carrier, arm_[i], s, summary_);
  spindle_[i] = sb.spindle;
  axle_[i] = sb.axle;

  const auto add_link = [&](const std::string& tag, const Link& l) {
    const BodyId link = add_body(tag, l.body, level_axes(on_side(l.arm, s) - on_side(l.chassis, s)));
    independent::add_joint(system, name_ + "_spherical" + tag + sfx, JointKind::Spherical, link, arm_[i],
                           wishbone::make_frame(W(l.arm), R_WR), l.bushing_arm, summary_);
    // universal frame (ChThreeLinkIRS): x along the axis, z = x cross z_R
    const Vec3 x = R_WR * on_side(l.axis, s);
    const Vec3 z = x.cross(R_WR.col(2)).normalized();
    Mat3 R_WJ;
    R_WJ << x, z.cross(x), z;
    independent::add_joint(system, name_ + "_universal" + tag + sfx, JointKind::Universal, link, chassis,
                           wishbone::make_frame(W(l.chassis), R_WJ), l.bushing_chassis, summary_);
  };
  add_link("upper", p.upper);
  add_link("lower", p.lower);

  wishbone::add_tsda(system, name_ + "_spring" + sfx, chassis, arm_[i], X_WR, p.spring, s, summary_);
  wishbone::add_tsda(system, name_ + "_shock" + sfx, chassis, arm_[i], X_WR, p.shock, s, summary_);
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_three_link_irs", "0.1.0", motive::plugins::ThreeLinkIRS)
