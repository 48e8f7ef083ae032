#include "axle_common.h"

#include <cstdio>
#include <stdexcept>

namespace motive::plugins::axle {

namespace {

std::string format(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

// Three moments, each > 0 (Chrono's SetInertiaXX: principal moments).
Vec3 read_moments(const ConfigValue& node, const std::string& key) {
  const Vec3 m = read_vec3(node, key);
  if (!(m.minCoeff() > 0))
    throw ConfigError(require(node, key).where, "expected three moments of inertia > 0 kg m^2, got " + format(m));
  return m;
}

}  // namespace

SpindleParams read_spindle(const ConfigValue& config) {
  const ConfigValue& node = require(config, "Spindle");
  SpindleParams p;
  p.mass = wishbone::read_positive(node, "Mass");
  p.p_RSo_R = read_vec3(node, "COM");
  p.inertia = read_vec3(node, "Inertia");
  if (!(p.inertia.minCoeff() >= 0))
    throw ConfigError(require(node, "Inertia").where,
                      "expected three moments of inertia >= 0 kg m^2, got " + format(p.inertia));
  return p;
}

DiagBody read_diag_body(const ConfigValue& node) {
  DiagBody b;
  b.mass = wishbone::read_positive(node, "Mass");
  b.inertia = read_moments(node, "Inertia");
  return b;
}

BodyId add_body(System& system, const std::string& name, const DiagBody& b, const Vec3& position_W, const Mat3& R_WB,
                BuildSummary& summary) {
  BodySpec spec;
  spec.name = name;
  spec.mass = b.mass;
  spec.inertia_B = b.inertia.asDiagonal();
  spec.position_W = position_W;
  spec.orientation_WB = Quat(R_WB);
  ++summary.bodies;
  return system.add_body(spec);
}

Mat3 direction_axes(const Vec3& v_hint, const Vec3& w) {
  const Vec3 z = w.normalized();
  const Vec3 y = v_hint.normalized();
  Mat3 R;
  R << y.cross(z), y, z;
  return R;
}

SpindleBodies build_spindle(System& system, const std::string& name, const Eigen::Isometry3d& X_WR,
                            const SpindleParams& p, double camber_rad, double toe_rad, double axle_inertia,
                            BodyId carrier, Side s, BuildSummary& summary) {
  const Mat3 R_WS = X_WR.rotation() * wishbone::R_RS(camber_rad, toe_rad, s);
  const Vec3 centre_W = X_WR * wishbone::on_side(p.p_RSo_R, s);
  SpindleBodies out;
  // moments may be zero: the wheel and tire the vehicle adds complete them
  // (System::add_body_mass; finalize() requires the sum positive definite)
  out.spindle = add_body(system, name + "_spindle" + wishbone::suffix(s), {p.mass, p.inertia}, centre_W, R_WS, summary);
  system.add_revolute(name + "_revolute" + wishbone::suffix(s), carrier, out.spindle,
                      frame_from_z_axis(centre_W, R_WS.col(1)));
  ++summary.joints;
  // the axle shaft turns with the spindle against the ground, about minus
  // the spin axis, as in Chrono, so that drivelines ported with Chrono's
  // data turn the wheels the same way
  ShaftSpec axle;
  axle.name = name + "_axle" + wishbone::suffix(s);
  axle.inertia = axle_inertia;
  out.axle = system.add_shaft(axle);
  system.add_shaft_body_coupling(name + "_axle_to_spindle" + wishbone::suffix(s), out.axle, out.spindle, kGround,
                                 -R_WS.col(1));
  ++summary.shafts;
  ++summary.joints;
  return out;
}

void require_unsteered(const BuildContext& ctx, const std::string& what) {
  if (ctx.steering_link.index >= 0)
    throw std::runtime_error(what + " cannot be steered: its axle must not have a \"Steering Index\"");
}

void require_left(const wishbone::NamedPoint& p) {
  if (!(p.p_R.y() > 0)) throw ConfigError(p.where->where, "expected a left-side point (y > 0 m), got " + format(p.p_R));
}

}  // namespace motive::plugins::axle
