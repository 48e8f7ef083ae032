#include "semi_trailing_arm.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using wishbone::kBushingParams;
using wishbone::kSpindleParams;

constexpr motive_param kArmParams[] = {
    number("Mass", "kg", "mass of the trailing arm").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, arm axes (x inner to outer pivot)")
        .greater_than(0),
    number("Radius", "m", "for display only").optional(),
    vector3("Location Chassis Outer", "m", "outer pivot on the chassis, left side"),
    vector3("Location Chassis Inner", "m", "inner pivot on the chassis, left side"),
    vector3("Location Spindle", "m", "where the arm carries the spindle, left side (sets the arm's plane)"),
    object("Bushing Data", kBushingParams, "a bushing to the chassis instead of the revolute joint").optional(),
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
    object("Trailing Arm", kArmParams, "the arm pivoting on the chassis"),
    object("Spring", kSpringParams, "coil spring between chassis and arm"),
    object("Shock", kSpringParams, "damper between chassis and arm"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> SemiTrailingArm::parameters() { return kParams; }

SemiTrailingArm::SemiTrailingArm(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "semi_trailing_arm")) {
  using wishbone::NamedPoint;
  using wishbone::point;
  params_.carrier = independent::read_wheel_carrier(config, "");
  const ConfigValue& arm = require(config, "Trailing Arm");
  params_.arm = independent::read_principal_body(arm);
  if (const ConfigValue* b = arm.find("Bushing Data")) params_.bushing = wishbone::read_bushing(*b);

  const NamedPoint o = point(config, "Trailing Arm", "Location Chassis Outer");
  const NamedPoint in = point(config, "Trailing Arm", "Location Chassis Inner");
  const NamedPoint sp = point(config, "Trailing Arm", "Location Spindle");
  const NamedPoint wc = point(config, "Spindle", "COM");
  const NamedPoint kc = point(config, "Spring", "Location Chassis");
  const NamedPoint ka = point(config, "Spring", "Location Arm");
  const NamedPoint dc = point(config, "Shock", "Location Chassis");
  const NamedPoint da = point(config, "Shock", "Location Arm");
  // the pivot axis, the arm's plane and the force lines need length
  wishbone::require_distinct({{o, in}, {o, sp}, {in, sp}, {kc, ka}, {dc, da}});
  require_not_collinear(o, in, sp, "the trailing arm's three hardpoints");
  // a wheel centre on the pivot axis could not travel
  require_not_collinear(o, in, wc, "the trailing arm's pivot axis and the wheel centre");
  for (const NamedPoint* q : {&sp, &ka, &da}) independent::require_left(*q);

  params_.pivot_outer = o.p_R, params_.pivot_inner = in.p_R, params_.arm_spindle = sp.p_R;
  params_.spring = wishbone::read_tsda(require(config, "Spring"), "Location Arm", true, false);
  params_.shock = wishbone::read_tsda(require(config, "Shock"), "Location Arm", false, true);
}

Status SemiTrailingArm::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    for (Side s : wishbone::kSides) build_side(ctx, s);
  });
}

void SemiTrailingArm::build_side(const BuildContext& ctx, Side s) {
  using wishbone::on_side;
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const BodyId chassis = ctx.attach_to;
  const std::string sfx = wishbone::suffix(s);
  const Params& p = params_;
  const int i = wishbone::index(s);

  // arm axes (ChSemiTrailingArm): x inner -> outer pivot, z along
  // (outer - spindle) x (inner - spindle)
  const Vec3 o = on_side(p.pivot_outer, s), in = on_side(p.pivot_inner, s), sp = on_side(p.arm_spindle, s);
  const Vec3 x = (o - in).normalized();
  const Vec3 z = (o - sp).cross(in - sp).normalized();
  Mat3 R_RA;
  R_RA << x, z.cross(x), z;
  BodySpec arm;
  arm.name = name_ + "_arm" + sfx;
  arm.mass = p.arm.mass;
  arm.inertia_B = wishbone::side_inertia(p.arm.inertia, false, R_RA, s);
  arm.position_W = X_WR * on_side(p.arm.p_RBo_R, s);
  arm.orientation_WB = Quat(X_WR.rotation() * R_RA);
  arm_[i] = system.add_body(arm);
  ++summary_.bodies;
  wishbone::add_arm_pivot(system, name_ + "_revoluteArm" + sfx, chassis, arm_[i], X_WR * o, X_WR * in, p.bushing,
                          summary_);

  const wishbone::SideBodies sb = independent::build_spindle_on(system, name_, X_WR, p.carrier, arm_[i], s, summary_);
  spindle_[i] = sb.spindle;
  axle_[i] = sb.axle;

  wishbone::add_tsda(system, name_ + "_spring" + sfx, chassis, arm_[i], X_WR, p.spring, s, summary_);
  wishbone::add_tsda(system, name_ + "_shock" + sfx, chassis, arm_[i], X_WR, p.shock, s, summary_);
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_semi_trailing_arm", "0.1.0", motive::plugins::SemiTrailingArm)
