#include "independent_common.h"

#include <cstdio>
#include <numbers>

namespace motive::plugins::independent {

namespace {

constexpr double kDegree = std::numbers::pi / 180;

std::string format(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

BodyParams read_principal_body(const ConfigValue& node) {
  BodyParams b;
  b.mass = wishbone::read_positive(node, "Mass");
  b.p_RBo_R = read_vec3(node, "COM");
  b.inertia = wishbone::read_inertia(node, "Inertia", "");
  return b;
}

wishbone::CommonParams read_wheel_carrier(const ConfigValue& config, const std::string& upright) {
  wishbone::CommonParams p;
  p.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  p.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  p.spindle = read_principal_body(require(config, "Spindle"));
  if (!upright.empty()) p.upright = read_principal_body(require(config, upright));
  p.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");
  require_left(wishbone::point(config, "Spindle", "COM"));
  return p;
}

std::optional<TierodBody> read_tierod_body(const ConfigValue& tierod, const Vec3& chassis_R, const Vec3& upright_R) {
  if (!tierod.find("Mass")) {
    if (tierod.find("Bushing Data"))
      throw ConfigError(require(tierod, "Bushing Data").where,
                        "tierod bushings need a tierod body: give its \"Mass\" and \"Inertia\"");
    return std::nullopt;
  }
  if (!tierod.find("Inertia"))
    throw ConfigError(require(tierod, "Mass").where, "a tierod body needs its \"Inertia\" too");
  TierodBody t;
  t.body.mass = wishbone::read_positive(tierod, "Mass");
  t.body.p_RBo_R = 0.5 * (chassis_R + upright_R);
  t.body.inertia = wishbone::read_inertia(tierod, "Inertia", "");
  if (const ConfigValue* b = tierod.find("Bushing Data")) t.bushing = wishbone::read_bushing(*b);
  return t;
}

void require_left(const NamedPoint& p) {
  if (!(p.p_R.y() > 0))
    throw ConfigError(p.where->where, "expected a left-side point (y > 0 m), got " + format(p.p_R));
}

wishbone::SideBodies build_spindle_on(System& system, const std::string& name, const Eigen::Isometry3d& X_WR,
                                      const wishbone::CommonParams& p, BodyId carrier, Side s,
                                      BuildSummary& summary) {
  const Mat3 R_WS = X_WR.rotation() * wishbone::R_RS(p.camber_rad, p.toe_rad, s);
  wishbone::SideBodies out;
  out.upright = carrier;
  BodySpec spindle;
  spindle.name = name + "_spindle" + wishbone::suffix(s);
  spindle.mass = p.spindle.mass;
  spindle.inertia_B = p.spindle.inertia;
  spindle.position_W = X_WR * wishbone::on_side(p.spindle.p_RBo_R, s);
  spindle.orientation_WB = Quat(R_WS);
  out.spindle = system.add_body(spindle);
  ++summary.bodies;
  system.add_revolute(name + "_revolute" + wishbone::suffix(s), carrier, out.spindle,
                      frame_from_z_axis(spindle.position_W, R_WS.col(1)));
  // the axle's speed is the spindle's absolute spin about minus its y axis
  // (Chrono's ChShaftBodyRotation with direction (0, -1, 0))
  ShaftSpec axle;
  axle.name = name + "_axle" + wishbone::suffix(s);
  axle.inertia = p.axle_inertia;
  out.axle = system.add_shaft(axle);
  system.add_shaft_body_coupling(name + "_axle_to_spindle" + wishbone::suffix(s), out.axle, out.spindle, kGround,
                                 -R_WS.col(1));
  ++summary.shafts;
  summary.joints += 2;
  return out;
}

void add_joint(System& system, const std::string& name, JointKind kind, BodyId a, BodyId c, const Frame& f,
               const std::optional<wishbone::BushingParams>& bushing, BuildSummary& summary) {
  if (!bushing) {
    if (kind == JointKind::Spherical)
      system.add_spherical(name, a, c, f);
    else
      system.add_universal(name, a, c, f);
    ++summary.joints;
    return;
  }
  // stiffness order: translations x, y, z, then rotations about x, y, z
  const wishbone::BushingParams& p = *bushing;
  const bool z_locked = kind == JointKind::Universal;
  BushingSpec b;
  b.name = name;
  b.body_A = a;
  b.body_C = c;
  b.frame = f;
  b.stiffness << p.k_lin, p.k_lin, p.k_lin, p.k_rot_dof, p.k_rot_dof, z_locked ? p.k_rot : p.k_rot_dof;
  b.damping << p.c_lin, p.c_lin, p.c_lin, p.c_rot_dof, p.c_rot_dof, z_locked ? p.c_rot : p.c_rot_dof;
  system.add_bushing(b);
  ++summary.forces;
}

std::optional<BodyId> add_tierod(System& system, const std::string& name, BodyId anchor, BodyId upright,
                                 const Eigen::Isometry3d& X_WR, const Vec3& chassis_R, const Vec3& upright_R,
                                 const std::optional<TierodBody>& body, Side s, BuildSummary& summary) {
  using wishbone::on_side;
  const Mat3 R_WR = X_WR.rotation();
  const Vec3 tc_W = X_WR * on_side(chassis_R, s), tu_W = X_WR * on_side(upright_R, s);
  const std::string sfx = wishbone::suffix(s);
  if (!body) {
    system.add_distance(name + "_distTierod" + sfx, anchor, tc_W, upright, tu_W);
    ++summary.joints;
    return std::nullopt;
  }
  const Mat3 R_RT = wishbone::tierod_axes(on_side(chassis_R, s), on_side(upright_R, s));
  BodySpec spec;
  spec.name = name + "_tierodBody" + sfx;
  spec.mass = body->body.mass;
  spec.inertia_B = body->body.inertia;
  spec.position_W = 0.5 * (tc_W + tu_W);
  spec.orientation_WB = Quat(R_WR * R_RT);
  const BodyId rod = system.add_body(spec);
  ++summary.bodies;
  add_joint(system, name + "_sphericalTierod" + sfx, JointKind::Spherical, upright, rod,
            wishbone::make_frame(tu_W, R_WR), body->bushing, summary);
  add_joint(system, name + "_universalTierod" + sfx, JointKind::Universal, anchor, rod,
            wishbone::make_frame(tc_W, R_WR * R_RT), body->bushing, summary);
  return rod;
}

}  // namespace motive::plugins::independent
