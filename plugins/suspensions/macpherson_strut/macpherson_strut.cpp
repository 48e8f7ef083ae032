#include "macpherson_strut.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using wishbone::kBushingParams;
using wishbone::kSpindleParams;

constexpr motive_param kUprightParams[] = {
    number("Mass", "kg", "mass of the upright").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kArmParams[] = {
    number("Mass", "kg", "mass of the lower control arm").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, arm axes (x back to front pivot)")
        .greater_than(0),
    number("Radius", "m", "for display only").optional(),
    vector3("Location Chassis Front", "m", "front pivot on the chassis, left side"),
    vector3("Location Chassis Back", "m", "back pivot on the chassis, left side"),
    vector3("Location Upright", "m", "ball joint on the upright, left side"),
    object("Bushing Data", kBushingParams, "a bushing to the chassis instead of the revolute joint").optional(),
};

constexpr motive_param kStrutParams[] = {
    number("Mass", "kg", "mass of the strut body (centre midway between the spring's ends)").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments about the centre, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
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

constexpr motive_param kSpringParams[] = {
    vector3("Location Chassis", "m", "top mount on the chassis, left side (the strut's universal joint)"),
    vector3("Location Upright", "m", "end on the upright, left side (the strut's cylindrical joint)"),
    MOTIVE_WISHBONE_TSDA_LAWS,
};

constexpr motive_param kShockParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Upright", "m", "end on the upright, left side"),
    MOTIVE_WISHBONE_TSDA_LAWS,
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the upright"),
    object("Upright", kUprightParams, "the knuckle, sliding on and turning about the strut"),
    object("Control Arm", kArmParams, "lower A-arm"),
    object("Strut", kStrutParams, "the strut tube between the top mount and the upright"),
    object("Tierod", kTierodParams, "the link setting the upright's steer angle"),
    object("Spring", kSpringParams, "coil spring between chassis and upright; its ends define the strut axis"),
    object("Shock", kShockParams, "damper between chassis and upright"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> MacPhersonStrut::parameters() { return kParams; }

MacPhersonStrut::MacPhersonStrut(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "macpherson_strut")) {
  using wishbone::NamedPoint;
  using wishbone::point;
  params_.carrier = independent::read_wheel_carrier(config, "Upright");

  const ConfigValue& arm = require(config, "Control Arm");
  params_.arm = independent::read_principal_body(arm);
  if (const ConfigValue* b = arm.find("Bushing Data")) params_.arm_bushing = wishbone::read_bushing(*b);

  const ConfigValue& strut = require(config, "Strut");
  params_.strut_mass = wishbone::read_positive(strut, "Mass");
  params_.strut_inertia = wishbone::read_inertia(strut, "Inertia", "");

  const NamedPoint af = point(config, "Control Arm", "Location Chassis Front");
  const NamedPoint ab = point(config, "Control Arm", "Location Chassis Back");
  const NamedPoint au = point(config, "Control Arm", "Location Upright");
  const NamedPoint sc = point(config, "Spring", "Location Chassis");
  const NamedPoint su = point(config, "Spring", "Location Upright");
  const NamedPoint dc = point(config, "Shock", "Location Chassis");
  const NamedPoint du = point(config, "Shock", "Location Upright");
  const NamedPoint tc = point(config, "Tierod", "Location Chassis");
  const NamedPoint tu = point(config, "Tierod", "Location Upright");
  // every link, joint axis and force line needs length
  wishbone::require_distinct({{af, ab}, {af, au}, {ab, au}, {sc, su}, {dc, du}, {tc, tu}, {au, su}, {au, tu}, {su, tu}});
  require_not_collinear(af, ab, au, "the control arm's three hardpoints");
  // the strut joints' y axis is normal to the plane of the strut and the
  // arm's back pivot (Chrono's construction)
  require_not_collinear(su, sc, ab, "the strut's ends and the control arm's back pivot");
  // the upright steers about the line from the ball joint to the top mount:
  // the tierod must act off that line
  require_not_collinear(au, sc, tu, "the steering axis (ball joint to top mount) and the tierod's outer end");
  for (const NamedPoint* q : {&au, &su, &du, &tu}) independent::require_left(*q);

  params_.arm_front = af.p_R, params_.arm_back = ab.p_R, params_.arm_upright = au.p_R;
  params_.tierod_chassis = tc.p_R, params_.tierod_upright = tu.p_R;
  params_.tierod = independent::read_tierod_body(require(config, "Tierod"), tc.p_R, tu.p_R);
  params_.spring = wishbone::read_tsda(require(config, "Spring"), "Location Upright", true, false);
  params_.shock = wishbone::read_tsda(require(config, "Shock"), "Location Upright", false, true);
}

Status MacPhersonStrut::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    for (Side s : wishbone::kSides) build_side(ctx, s);
  });
}

void MacPhersonStrut::build_side(const BuildContext& ctx, Side s) {
  using wishbone::on_side;
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const BodyId chassis = ctx.attach_to;
  const std::string sfx = wishbone::suffix(s);
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * on_side(p_R, s)); };
  const Params& p = params_;

  const wishbone::SideBodies sb = wishbone::build_spindle_upright(system, name_, X_WR, p.carrier, s, summary_);
  const int i = wishbone::index(s);
  spindle_[i] = sb.spindle;
  upright_[i] = sb.upright;
  axle_[i] = sb.axle;

  // strut: z from its upright end to its top mount, y normal to the plane
  // of the strut and the arm's back pivot (ChMacPhersonStrut)
  const Vec3 top_W = W(p.spring.p_chassis_R), bottom_W = W(p.spring.p_other_R), back_W = W(p.arm_back);
  const Vec3 z = (top_W - bottom_W).normalized();
  const Vec3 y = (bottom_W - back_W).cross(top_W - back_W).normalized();
  Mat3 R_WJ;
  R_WJ << y.cross(z), y, z;
  BodySpec strut;
  strut.name = name_ + "_strut" + sfx;
  strut.mass = p.strut_mass;
  strut.inertia_B = p.strut_inertia;
  strut.position_W = 0.5 * (top_W + bottom_W);
  strut.orientation_WB = Quat(R_WR);
  const BodyId strut_body = system.add_body(strut);
  ++summary_.bodies;
  system.add_cylindrical(name_ + "_cylindricalStrut" + sfx, strut_body, sb.upright,
                         wishbone::make_frame(bottom_W, R_WJ));
  system.add_universal(name_ + "_universalStrut" + sfx, chassis, strut_body, wishbone::make_frame(top_W, R_WJ));
  summary_.joints += 2;

  // lower control arm
  const Mat3 R_RA = wishbone::arm_axes(on_side(p.arm_front, s), on_side(p.arm_back, s), on_side(p.arm_upright, s));
  BodySpec arm;
  arm.name = name_ + "_LCA" + sfx;
  arm.mass = p.arm.mass;
  arm.inertia_B = wishbone::side_inertia(p.arm.inertia, false, R_RA, s);
  arm.position_W = W(p.arm.p_RBo_R);
  arm.orientation_WB = Quat(R_WR * R_RA);
  arm_[i] = system.add_body(arm);
  ++summary_.bodies;
  wishbone::add_arm_pivot(system, name_ + "_revoluteLCA" + sfx, chassis, arm_[i], W(p.arm_front), back_W,
                          p.arm_bushing, summary_);
  system.add_spherical(name_ + "_sphericalLCA" + sfx, arm_[i], sb.upright,
                       wishbone::make_frame(W(p.arm_upright), R_WR));
  ++summary_.joints;

  independent::add_tierod(system, name_, ctx.tierod_anchor(), sb.upright, X_WR, p.tierod_chassis, p.tierod_upright,
                          p.tierod, s, summary_);

  wishbone::add_tsda(system, name_ + "_spring" + sfx, chassis, sb.upright, X_WR, p.spring, s, summary_);
  wishbone::add_tsda(system, name_ + "_shock" + sfx, chassis, sb.upright, X_WR, p.shock, s, summary_);
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_macpherson_strut", "0.1.0", motive::plugins::MacPhersonStrut)
