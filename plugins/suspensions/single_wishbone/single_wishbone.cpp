#include "single_wishbone.h"

#include <cstdio>

namespace motive::plugins {

namespace {

using namespace motive::param;
using wishbone::kBushingParams;
using wishbone::kSpindleParams;
using wishbone::NamedPoint;

constexpr motive_param kUprightParams[] = {
    number("Mass", "kg", "mass of the upright").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Moments of Inertia", "kg m^2", "Ixx, Iyy, Izz about the centre, suspension axes").at_least(0),
    vector3("Products of Inertia", "kg m^2", "Ixy, Ixz, Iyz about the centre, suspension axes").optional("[0, 0, 0]"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kArmParams[] = {
    number("Mass", "kg", "mass of the control arm").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Moments of Inertia", "kg m^2", "Ixx, Iyy, Izz about the centre, arm axes (y along the arm)").at_least(0),
    vector3("Products of Inertia", "kg m^2", "Ixy, Ixz, Iyz about the centre, arm axes").optional("[0, 0, 0]"),
    number("Radius", "m", "for display only").optional(),
    vector3("Location Chassis", "m", "revolute joint on the chassis (axis along x), left side"),
    vector3("Location Upright", "m", "revolute joint on the upright (the steering axis, vertical), left side"),
    object("Bushing Data", kBushingParams, "a bushing to the chassis instead of the revolute joint").optional(),
};

constexpr motive_param kTierodParams[] = {
    vector3("Location Chassis", "m", "inner end, on the steering link or the chassis, left side"),
    vector3("Location Upright", "m", "outer end, on the upright, left side"),
    number("Mass", "kg", "given: the tierod is a body; absent: a distance constraint").greater_than(0).optional(),
    vector3("Inertia", "kg m^2", "principal moments, tierod axes (z along the rod); needed with Mass")
        .greater_than(0)
        .optional(),
    number("Radius", "m", "for display only").optional(),
    object("Bushing Data", kBushingParams, "with Mass: bushings instead of the tierod body's two joints").optional(),
};

constexpr motive_param kShockParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Arm", "m", "end on the control arm, left side"),
    MOTIVE_WISHBONE_TSDA_LAWS,
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    boolean("Vehicle-Frame Inertia", "true: arm and upright inertias in the suspension's axes, false: in body axes")
        .optional("false"),
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the upright"),
    object("Upright", kUprightParams, "the knuckle, steering on the control arm"),
    object("Control Arm", kArmParams, "the single arm"),
    object("Tierod", kTierodParams, "the link setting the upright's steer angle"),
    object("Shock", kShockParams, "coil-over (spring and damper) between chassis and arm"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

std::string format(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

// The arm's axes (ChSingleWishbone): y from the chassis joint to the
// upright joint, x = y cross z_R, z = x cross y.
Mat3 arm_axes(const Vec3& chassis, const Vec3& upright) {
  const Vec3 y = (upright - chassis).normalized();
  const Vec3 x = y.cross(Vec3::UnitZ()).normalized();
  Mat3 R;
  R << x, y, x.cross(y);
  return R;
}

// The arm's inertia in its body axes on side s from the left arm's (in its
// body axes, or in R's with `vehicle_frame`): the right arm is the left's
// mirror image, J_R -> M J_R M with M = diag(1, -1, 1).
Mat3 arm_inertia(const Mat3& J, bool vehicle_frame, const Mat3& R_RA_left, const Mat3& R_RA, Side s) {
  const Mat3 J_R_left = vehicle_frame ? J : Mat3(R_RA_left * J * R_RA_left.transpose());
  return R_RA.transpose() * wishbone::mirror_inertia(J_R_left, s) * R_RA;
}

wishbone::BodyParams read_body(const ConfigValue& node) {
  wishbone::BodyParams b;
  b.mass = wishbone::read_positive(node, "Mass");
  b.p_RBo_R = read_vec3(node, "COM");
  b.inertia = wishbone::read_inertia(node, "Moments of Inertia", "Products of Inertia");
  return b;
}

}  // namespace

std::span<const motive_param> SingleWishbone::parameters() { return kParams; }

SingleWishbone::SingleWishbone(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "single_wishbone")) {
  using wishbone::point;
  params_.carrier = independent::read_wheel_carrier(config, "");
  params_.carrier.upright = read_body(require(config, "Upright"));
  params_.vehicle_frame_inertia = read_bool(config, "Vehicle-Frame Inertia", false);
  const ConfigValue& arm = require(config, "Control Arm");
  params_.arm = read_body(arm);
  if (const ConfigValue* b = arm.find("Bushing Data")) params_.arm_bushing = wishbone::read_bushing(*b);

  const NamedPoint ac = point(config, "Control Arm", "Location Chassis");
  const NamedPoint au = point(config, "Control Arm", "Location Upright");
  const NamedPoint tc = point(config, "Tierod", "Location Chassis");
  const NamedPoint tu = point(config, "Tierod", "Location Upright");
  const NamedPoint sc = point(config, "Shock", "Location Chassis");
  const NamedPoint sa = point(config, "Shock", "Location Arm");
  wishbone::require_distinct({{ac, au}, {tc, tu}, {sc, sa}, {au, tu}});
  // the arm's axes need a horizontal arm
  const Vec3 d = au.p_R - ac.p_R;
  if (!(d.normalized().cross(Vec3::UnitZ()).norm() > 1e-6))
    throw ConfigError(au.where->where, "the control arm (chassis joint to upright joint) must not be vertical, got " +
                                           format(au.p_R) + " above " + format(ac.p_R));
  // the tierod must act off the steering axis (vertical through the upright joint)
  const Vec3 r = tu.p_R - au.p_R;
  if (!(Vec3(r.x(), r.y(), 0).norm() > 1e-6))
    throw ConfigError(tu.where->where, "lies on the steering axis (vertical through /Control Arm/Location Upright); "
                                       "the tierod needs a lever arm, got " +
                                           format(tu.p_R));
  for (const NamedPoint* q : {&au, &tu, &sa}) independent::require_left(*q);

  params_.arm_chassis = ac.p_R, params_.arm_upright = au.p_R;
  params_.tierod_chassis = tc.p_R, params_.tierod_upright = tu.p_R;
  params_.tierod = independent::read_tierod_body(require(config, "Tierod"), tc.p_R, tu.p_R);
  params_.shock = wishbone::read_tsda(require(config, "Shock"), "Location Arm", false, false);
  const ConfigValue& shock = require(config, "Shock");
  if (!(shock.find("Spring Coefficient") || shock.find("Spring Curve Data") || shock.find("Damping Coefficient") ||
        shock.find("Damping Curve Data") || shock.find("Map Data")))
    throw ConfigError(shock.where,
                      "expected a spring or damping law (\"Spring Coefficient\", \"Damping Coefficient\", "
                      "their curves, or \"Map Data\"), found none");
}

Status SingleWishbone::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    for (Side s : wishbone::kSides) build_side(ctx, s);
  });
}

void SingleWishbone::build_side(const BuildContext& ctx, Side s) {
  using wishbone::on_side;
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const BodyId chassis = ctx.attach_to;
  const std::string sfx = wishbone::suffix(s);
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * on_side(p_R, s)); };
  const Params& p = params_;
  const int i = wishbone::index(s);

  // the upright's inertia is given in R's axes (or, without the flag, in
  // its body axes, which are R's): mirrored for the right side either way
  const wishbone::SideBodies sb = wishbone::build_spindle_upright(system, name_, X_WR, p.carrier, s, summary_);
  spindle_[i] = sb.spindle;
  upright_[i] = sb.upright;
  axle_[i] = sb.axle;

  const Mat3 R_RA = arm_axes(on_side(p.arm_chassis, s), on_side(p.arm_upright, s));
  BodySpec arm;
  arm.name = name_ + "_arm" + sfx;
  arm.mass = p.arm.mass;
  arm.inertia_B = arm_inertia(p.arm.inertia, p.vehicle_frame_inertia, arm_axes(p.arm_chassis, p.arm_upright), R_RA, s);
  arm.position_W = W(p.arm.p_RBo_R);
  arm.orientation_WB = Quat(R_WR * R_RA);
  arm_[i] = system.add_body(arm);
  ++summary_.bodies;

  // chassis pivot about R's x; a bushing in the same frame
  const Vec3 pivot_W = W(p.arm_chassis);
  wishbone::add_arm_pivot(system, name_ + "_revoluteCA" + sfx, chassis, arm_[i], pivot_W + R_WR.col(0),
                          pivot_W - R_WR.col(0), p.arm_bushing, summary_);
  // the steering axis: R's z at the upright joint, fixed in the arm
  system.add_revolute(name_ + "_revoluteUA" + sfx, arm_[i], sb.upright,
                      frame_from_z_axis(W(p.arm_upright), R_WR.col(2)));
  ++summary_.joints;

  independent::add_tierod(system, name_, ctx.tierod_anchor(), sb.upright, X_WR, p.tierod_chassis, p.tierod_upright,
                          p.tierod, s, summary_);
  wishbone::add_tsda(system, name_ + "_shock" + sfx, chassis, arm_[i], X_WR, p.shock, s, summary_);
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_single_wishbone", "0.1.0", motive::plugins::SingleWishbone)
