#include "multi_link.h"

#include <cmath>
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
    vector3("Inertia", "kg m^2", "principal moments about the centre, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kUpperArmParams[] = {
    number("Mass", "kg", "mass of the upper arm").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, arm axes (x back to front pivot)")
        .greater_than(0),
    number("Radius", "m", "for display only").optional(),
    vector3("Location Chassis Front", "m", "front pivot on the chassis, left side"),
    vector3("Location Chassis Back", "m", "back pivot on the chassis, left side"),
    vector3("Location Upright", "m", "ball joint on the upright, left side"),
};

constexpr motive_param kLinkParams[] = {
    number("Mass", "kg", "mass of the link").greater_than(0),
    vector3("COM", "m", "centre of mass, left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, link axes (z along the link)").greater_than(0),
    number("Radius", "m", "for display only").optional(),
    vector3("Location Chassis", "m", "universal joint on the chassis, left side"),
    vector3("Location Upright", "m", "ball joint on the upright, left side"),
    vector3("Universal Joint Axis Link", "-", "universal joint axis staying with the chassis (Chrono's frame y)"),
    vector3("Universal Joint Axis Chassis", "-", "universal joint axis turning with the link (Chrono's frame x)"),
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
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Link", "m", "end on the trailing link, left side"),
    MOTIVE_WISHBONE_TSDA_LAWS,
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the upright"),
    object("Upright", kUprightParams, "the knuckle"),
    object("Upper Arm", kUpperArmParams, "upper A-arm"),
    object("Lateral", kLinkParams, "lateral link (track rod) between chassis and upright"),
    object("Trailing Link", kLinkParams, "trailing link between chassis and upright, carrying spring and shock"),
    object("Tierod", kTierodParams, "the link setting the upright's steer angle"),
    object("Spring", kSpringParams, "coil spring between chassis and trailing link"),
    object("Shock", kSpringParams, "damper between chassis and trailing link"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

std::string format(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

// A universal joint's two axes: non-zero, perpendicular to 1e-3 (the
// corpus gives them to 6 digits), returned unit and exactly perpendicular.
std::pair<Vec3, Vec3> read_universal_axes(const ConfigValue& link) {
  const Vec3 u = read_vec3(link, "Universal Joint Axis Chassis"), v = read_vec3(link, "Universal Joint Axis Link");
  for (const auto& [d, key] : {std::pair{u, "Universal Joint Axis Chassis"}, {v, "Universal Joint Axis Link"}})
    if (!(d.norm() > 1e-9)) throw ConfigError(require(link, key).where, "expected a direction, got " + format(d));
  const Vec3 x = u.normalized();
  const double c = x.dot(v.normalized());
  if (!(std::abs(c) < 1e-3))
    throw ConfigError(require(link, "Universal Joint Axis Link").where,
                      "the universal joint's axes must be perpendicular, got an angle of " +
                          std::to_string(std::acos(std::clamp(c, -1.0, 1.0)) * 180 / 3.14159265358979323846) +
                          " deg between " + format(u) + " and " + format(v));
  return {x, (v - x * x.dot(v)).normalized()};
}

MultiLink::Link read_link(const ConfigValue& config, const std::string& key) {
  const ConfigValue& node = require(config, key);
  MultiLink::Link l;
  l.body = independent::read_principal_body(node);
  l.chassis = read_vec3(node, "Location Chassis");
  l.upright = read_vec3(node, "Location Upright");
  std::tie(l.axis_chassis, l.axis_link) = read_universal_axes(node);
  return l;
}

// Axes of a link: z from its upright end to its chassis end, y normal to
// the plane of the link and `other` (ChMultiLink).
Mat3 link_axes(const Vec3& upright, const Vec3& chassis, const Vec3& other) {
  const Vec3 y = (upright - other).cross(chassis - other).normalized();
  const Vec3 z = (chassis - upright).normalized();
  Mat3 R;
  R << y.cross(z), y, z;
  return R;
}

}  // namespace

std::span<const motive_param> MultiLink::parameters() { return kParams; }

MultiLink::MultiLink(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "multi_link")) {
  using wishbone::point;
  params_.carrier = independent::read_wheel_carrier(config, "Upright");
  params_.upper_arm = independent::read_principal_body(require(config, "Upper Arm"));
  params_.lateral = read_link(config, "Lateral");
  params_.trailing = read_link(config, "Trailing Link");

  const NamedPoint af = point(config, "Upper Arm", "Location Chassis Front");
  const NamedPoint ab = point(config, "Upper Arm", "Location Chassis Back");
  const NamedPoint au = point(config, "Upper Arm", "Location Upright");
  const NamedPoint lc = point(config, "Lateral", "Location Chassis");
  const NamedPoint lu = point(config, "Lateral", "Location Upright");
  const NamedPoint tlc = point(config, "Trailing Link", "Location Chassis");
  const NamedPoint tlu = point(config, "Trailing Link", "Location Upright");
  const NamedPoint tc = point(config, "Tierod", "Location Chassis");
  const NamedPoint tu = point(config, "Tierod", "Location Upright");
  const NamedPoint kc = point(config, "Spring", "Location Chassis");
  const NamedPoint kl = point(config, "Spring", "Location Link");
  const NamedPoint dc = point(config, "Shock", "Location Chassis");
  const NamedPoint dl = point(config, "Shock", "Location Link");
  // links, the arm's pivot axis and the force lines need length; the
  // upright's four joints must be apart
  wishbone::require_distinct({{af, ab}, {af, au}, {ab, au}, {lc, lu}, {tlc, tlu}, {tc, tu}, {kc, kl}, {dc, dl},
                              {au, lu}, {au, tlu}, {au, tu}, {lu, tlu}, {lu, tu}, {tlu, tu}});
  require_not_collinear(af, ab, au, "the upper arm's three hardpoints");
  // the links' axes come from these planes (Chrono's construction)
  require_not_collinear(lu, lc, tlu, "the lateral link and the trailing link's upright end");
  require_not_collinear(tlu, tlc, kl, "the trailing link and the spring's end on it");
  for (const NamedPoint* q : {&au, &lu, &tlu, &tu, &kl, &dl}) independent::require_left(*q);

  params_.arm_front = af.p_R, params_.arm_back = ab.p_R, params_.arm_upright = au.p_R;
  params_.tierod_chassis = tc.p_R, params_.tierod_upright = tu.p_R;
  params_.tierod = independent::read_tierod_body(require(config, "Tierod"), tc.p_R, tu.p_R);
  params_.spring = wishbone::read_tsda(require(config, "Spring"), "Location Link", true, false);
  params_.shock = wishbone::read_tsda(require(config, "Shock"), "Location Link", false, true);
}

Status MultiLink::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    for (Side s : wishbone::kSides) build_side(ctx, s);
  });
}

void MultiLink::build_side(const BuildContext& ctx, Side s) {
  using wishbone::on_side;
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const BodyId chassis = ctx.attach_to;
  const std::string sfx = wishbone::suffix(s);
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * on_side(p_R, s)); };
  const Params& p = params_;
  const int i = wishbone::index(s);

  const wishbone::SideBodies sb = wishbone::build_spindle_upright(system, name_, X_WR, p.carrier, s, summary_);
  spindle_[i] = sb.spindle;
  upright_[i] = sb.upright;
  axle_[i] = sb.axle;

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

  // upper arm
  const BodyId arm = add_body(
      "upperArm", p.upper_arm,
      wishbone::arm_axes(on_side(p.arm_front, s), on_side(p.arm_back, s), on_side(p.arm_upright, s)));
  wishbone::add_arm_pivot(system, name_ + "_revoluteUA" + sfx, chassis, arm, W(p.arm_front), W(p.arm_back),
                          std::nullopt, summary_);
  system.add_spherical(name_ + "_sphericalUA" + sfx, arm, sb.upright, wishbone::make_frame(W(p.arm_upright), R_WR));
  ++summary_.joints;

  // lateral and trailing links: ball joint on the upright, universal on
  // the chassis (the link first, as Chrono initializes it)
  const auto add_link = [&](const std::string& tag, const Link& l, const Vec3& other_R) {
    const BodyId link =
        add_body(tag, l.body, link_axes(on_side(l.upright, s), on_side(l.chassis, s), on_side(other_R, s)));
    system.add_spherical(name_ + "_spherical" + tag + "Upright" + sfx, link, sb.upright,
                         wishbone::make_frame(W(l.upright), R_WR));
    const Vec3 u = R_WR * on_side(l.axis_chassis, s), v = R_WR * on_side(l.axis_link, s);
    Mat3 R_WJ;
    R_WJ << u, v, u.cross(v);
    system.add_universal(name_ + "_universal" + tag + "Chassis" + sfx, link, chassis,
                         wishbone::make_frame(W(l.chassis), R_WJ));
    summary_.joints += 2;
    return link;
  };
  add_link("lateral", p.lateral, p.trailing.upright);
  trailing_[i] = add_link("trailingLink", p.trailing, p.spring.p_other_R);

  independent::add_tierod(system, name_, ctx.tierod_anchor(), sb.upright, X_WR, p.tierod_chassis, p.tierod_upright,
                          p.tierod, s, summary_);

  wishbone::add_tsda(system, name_ + "_spring" + sfx, chassis, trailing_[i], X_WR, p.spring, s, summary_);
  wishbone::add_tsda(system, name_ + "_shock" + sfx, chassis, trailing_[i], X_WR, p.shock, s, summary_);
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_multi_link", "0.1.0", motive::plugins::MultiLink)
