#include "wishbone_common.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "map_spring_damper.h"

namespace motive::plugins::wishbone {

namespace {

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string format(const Vec3& v) { return "[" + format(v.x()) + ", " + format(v.y()) + ", " + format(v.z()) + "]"; }

constexpr double kDegree = std::numbers::pi / 180;

BodyParams read_body(const ConfigValue& node, const std::string& moments_key, const std::string& products_key) {
  BodyParams b;
  b.mass = read_number(node, "Mass");
  b.p_RBo_R = read_vec3(node, "COM");
  b.inertia = read_inertia(node, moments_key, products_key);
  return b;
}

// Chrono's 2-D map: "Deformation" [l_0..l_n-1] and rows [v, F(l_0)..F(l_n-1)].
void read_map(const ConfigValue& node, TsdaParams& t) {
  const ConfigValue* defs = node.find("Deformation");
  const ConfigValue& map = require(node, "Map Data");
  if (!defs) throw ConfigError(map.where, "Map Data needs the \"Deformation\" lengths of its columns");
  for (const ConfigValue& e : defs->elements()) t.map_lengths.push_back(e.number);
  const std::size_t n = t.map_lengths.size();
  for (std::size_t j = 1; j < n; ++j)
    if (!(t.map_lengths[j] > t.map_lengths[j - 1]))
      throw ConfigError(defs->elements()[j].where, "the Deformation lengths must increase strictly, got " +
                                                     format(t.map_lengths[j - 1]) + " then " +
                                                     format(t.map_lengths[j]));
  if (n < 2) throw ConfigError(defs->where, "expected at least 2 Deformation lengths, got " + std::to_string(n));
  if (!map.is_array() || map.elements().size() < 2)
    throw ConfigError(map.where, "expected at least 2 rows [speed, force...], got " + map.describe());
  for (const ConfigValue& row : map.elements()) {
    if (!row.is_array() || row.elements().size() != n + 1)
      throw ConfigError(row.where, "expected a row of " + std::to_string(n + 1) +
                                       " numbers (speed, then one force per "
                                       "Deformation length), got " +
                                       row.describe());
    for (const ConfigValue& e : row.elements())
      if (!e.is_number() || !std::isfinite(e.number))
        throw ConfigError(e.where, "expected a number, got " + e.describe());
    const double v = row.elements()[0].number;
    if (!t.map_speeds.empty() && !(v > t.map_speeds.back()))
      throw ConfigError(row.elements()[0].where, "the speeds of Map Data must increase strictly, got " +
                                                   format(t.map_speeds.back()) + " then " + format(v));
    t.map_speeds.push_back(v);
    std::vector<double> f;
    for (std::size_t j = 1; j <= n; ++j) f.push_back(row.elements()[j].number);
    t.map_force.push_back(std::move(f));
  }
}

void check_curve(const ConfigValue& node, const std::string& key, const std::vector<std::pair<double, double>>& c) {
  if (c.size() < 2)
    throw ConfigError(require(node, key).where, "expected at least 2 points, got " + std::to_string(c.size()));
  for (std::size_t i = 1; i < c.size(); ++i)
    if (!(c[i].first > c[i - 1].first))
      throw ConfigError(
          require(node, key).elements()[i].where,
          "the abscissae must increase strictly, got " + format(c[i - 1].first) + " then " + format(c[i].first));
}

}  // namespace

Mat3 inertia_matrix(const Vec3& moments, const Vec3& products) {
  Mat3 J;
  J << moments.x(), products.x(), products.y(),  //
      products.x(), moments.y(), products.z(),   //
      products.y(), products.z(), moments.z();
  return J;
}

Mat3 read_inertia(const ConfigValue& node, const std::string& moments_key, const std::string& products_key) {
  const Vec3 products = products_key.empty() ? Vec3::Zero() : read_vec3(node, products_key, Vec3::Zero());
  const Mat3 J = inertia_matrix(read_vec3(node, moments_key), products);
  // positive definite is required; the triangle inequality of a real body is
  // not (Chrono's arm moments are rounded below it and used as given)
  const Vec3 p = Eigen::SelfAdjointEigenSolver<Mat3>(J).eigenvalues();
  if (!(p[0] > 0))
    throw ConfigError(
        require(node, products_key.empty() || !node.find(products_key) ? moments_key : products_key).where,
        "the inertia is not positive definite (principal moments " + format(p) + " kg m^2)");
  return J;
}

double read_positive(const ConfigValue& node, const std::string& key) {
  const double v = read_number(node, key);
  if (!(v > 0)) throw ConfigError(require(node, key).where, "expected a number > 0, got " + format(v));
  return v;
}

BushingParams read_bushing(const ConfigValue& b) {
  BushingParams p;
  p.k_lin = read_number(b, "Stiffness Linear");
  p.c_lin = read_number(b, "Damping Linear");
  p.k_rot = read_number(b, "Stiffness Rotational");
  p.c_rot = read_number(b, "Damping Rotational");
  if (const ConfigValue* dof = b.find("DOF")) {
    p.k_lin_dof = read_number(*dof, "Stiffness Linear", 0);
    p.c_lin_dof = read_number(*dof, "Damping Linear", 0);
    p.k_rot_dof = read_number(*dof, "Stiffness Rotational", 0);
    p.c_rot_dof = read_number(*dof, "Damping Rotational", 0);
  }
  return p;
}

TsdaParams read_tsda(const ConfigValue& node, const std::string& other_key, bool needs_spring, bool needs_damper) {
  TsdaParams t;
  t.p_chassis_R = read_vec3(node, "Location Chassis");
  t.p_other_R = read_vec3(node, other_key);
  if (node.find("Free Length")) t.free_length = read_number(node, "Free Length");
  t.preload = read_number(node, "Preload", 0);
  if (node.find("Minimum Length")) t.min_length = read_number(node, "Minimum Length");
  if (node.find("Maximum Length")) t.max_length = read_number(node, "Maximum Length");
  if (t.min_length && t.max_length && !(*t.min_length < *t.max_length))
    throw ConfigError(require(node, "Maximum Length").where, "the maximum length must exceed the minimum length " +
                                                                 format(*t.min_length) + " m, got " +
                                                                 format(*t.max_length));
  const bool k = node.find("Spring Coefficient"), kc = node.find("Spring Curve Data");
  const bool c = node.find("Damping Coefficient"), cc = node.find("Damping Curve Data");
  const bool map = node.find("Map Data");
  if (k) t.stiffness = read_number(node, "Spring Coefficient");
  if (kc) {
    t.stiffness_curve = read_table(node, "Spring Curve Data");
    check_curve(node, "Spring Curve Data", t.stiffness_curve);
  }
  if (c) t.damping = read_number(node, "Damping Coefficient");
  if (cc) {
    t.damping_curve = read_table(node, "Damping Curve Data");
    check_curve(node, "Damping Curve Data", t.damping_curve);
  }
  if (map) read_map(node, t);
  if (k && kc)
    throw ConfigError(require(node, "Spring Curve Data").where,
                      "give either \"Spring Coefficient\" or \"Spring Curve "
                      "Data\", not both");
  if (c && cc)
    throw ConfigError(require(node, "Damping Curve Data").where,
                      "give either \"Damping Coefficient\" or \"Damping "
                      "Curve Data\", not both");
  if (map && (k || kc || c || cc))
    throw ConfigError(require(node, "Map Data").where,
                      "Map Data gives the whole force law; it cannot be combined with "
                      "spring or damping coefficients or curves");
  if (needs_spring && !(k || kc || map))
    throw ConfigError(node.where, "expected \"Spring Coefficient\" or \"Spring Curve Data\", found neither");
  if (needs_damper && !(c || cc || map))
    throw ConfigError(node.where,
                      "expected \"Damping Coefficient\", \"Damping Curve Data\" or \"Map Data\", found none");
  if ((k || kc) && !t.free_length) throw ConfigError(node.where, "a spring needs its \"Free Length\"");
  return t;
}

NamedPoint point(const ConfigValue& config, const std::string& object, const std::string& key) {
  const ConfigValue& o = require(config, object);
  return {read_vec3(o, key), &require(o, key), "/" + object + "/" + key};
}

void require_distinct(const std::vector<std::pair<NamedPoint, NamedPoint>>& pairs, double tolerance) {
  for (const auto& [a, b] : pairs)
    if ((a.p_R - b.p_R).norm() < tolerance)
      throw ConfigError(b.where->where, "coincides with " + a.label + " " + format(a.p_R) +
                                            " m; the two hardpoints must be distinct, got " + format(b.p_R));
}

void require_not_collinear(const NamedPoint& a, const NamedPoint& b, const NamedPoint& c, const std::string& what) {
  // sine of the angle at a below 1e-9: collinear to rounding
  const Vec3 u = b.p_R - a.p_R, v = c.p_R - a.p_R;
  if (!(u.cross(v).norm() > 1e-9 * u.norm() * v.norm()))
    throw ConfigError(c.where->where, "lies on the line through " + a.label + " and " + b.label + "; " + what +
                                          " must span a plane, got " + format(c.p_R));
}

CommonParams read_common(const ConfigValue& config, const std::string& upright_inertia_key) {
  CommonParams p;
  p.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  p.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  p.spindle = read_body(require(config, "Spindle"), "Inertia", "");
  p.spindle.inertia = p.spindle.inertia;
  const bool moments = upright_inertia_key == "Moments of Inertia";
  p.upright = read_body(require(config, "Upright"), upright_inertia_key, moments ? "Products of Inertia" : "");
  p.upright.inertia = p.upright.inertia;

  const NamedPoint uf = point(config, "Upper Control Arm", "Location Chassis Front");
  const NamedPoint ub = point(config, "Upper Control Arm", "Location Chassis Back");
  const NamedPoint uu = point(config, "Upper Control Arm", "Location Upright");
  const NamedPoint lf = point(config, "Lower Control Arm", "Location Chassis Front");
  const NamedPoint lb = point(config, "Lower Control Arm", "Location Chassis Back");
  const NamedPoint lu = point(config, "Lower Control Arm", "Location Upright");
  const NamedPoint tc = point(config, "Tierod", "Location Chassis");
  const NamedPoint tu = point(config, "Tierod", "Location Upright");
  const NamedPoint sc = point(config, "Spindle", "COM");
  require_distinct(
      {{uf, ub}, {uf, uu}, {ub, uu}, {lf, lb}, {lf, lu}, {lb, lu}, {tc, tu}, {uu, lu}, {lu, tu}, {uu, tu}, {uu, sc}});
  require_not_collinear(uf, ub, uu, "an arm's three hardpoints");
  require_not_collinear(lf, lb, lu, "an arm's three hardpoints");
  require_not_collinear(uu, lu, tu, "the upright's ball joints and tierod end");
  p.uca_front = uf.p_R, p.uca_back = ub.p_R, p.uca_upright = uu.p_R;
  p.lca_front = lf.p_R, p.lca_back = lb.p_R, p.lca_upright = lu.p_R;
  p.tierod_chassis = tc.p_R, p.tierod_upright = tu.p_R;
  // the spindle and the ball joints must be off the left side's centre
  // plane, or the mirrored right side would overlap the left
  for (const NamedPoint* q : {&sc, &uu, &lu, &tu})
    if (!(q->p_R.y() > 0))
      throw ConfigError(q->where->where, "expected a left-side point (y > 0 m), got " + format(q->p_R));
  p.axle_inertia = read_positive(require(config, "Axle"), "Inertia");
  return p;
}

Mat3 mirror_inertia(const Mat3& J_R, Side s) {
  if (s == Side::Left) return J_R;
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();
  return M * J_R * M;
}

Mat3 R_RS(double camber_rad, double toe_rad, Side s) {
  const double sign = s == Side::Left ? -1 : 1;
  return (Eigen::AngleAxisd(sign * toe_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(sign * camber_rad, Vec3::UnitX()))
      .toRotationMatrix();
}

Mat3 arm_axes(const Vec3& front, const Vec3& back, const Vec3& upright) {
  const Vec3 z = (back - upright).cross(front - upright).normalized();
  const Vec3 x = (front - back).normalized();
  Mat3 R;
  R << x, z.cross(x), z;
  return R;
}

Mat3 tierod_axes(const Vec3& chassis, const Vec3& upright) {
  const Vec3 z = (upright - chassis).normalized();
  // a tierod along x (unusual) takes its x from R's z instead
  const Vec3 hint = std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitZ();
  const Vec3 y = z.cross(hint).normalized();
  Mat3 R;
  R << y.cross(z), y, z;
  return R;
}

Mat3 side_inertia(const Mat3& J, bool vehicle_frame, const Mat3& R_RB, Side s) {
  if (vehicle_frame) return R_RB.transpose() * mirror_inertia(J, s) * R_RB;
  // the right side's body axes are the mirror image of the left's with z
  // reversed (they must stay right-handed): Ixz and Iyz change sign
  const Mat3 D = Vec3(1, 1, s == Side::Left ? 1 : -1).asDiagonal();
  return D * J * D;
}

Frame make_frame(const Vec3& origin_W, const Mat3& R_WF) {
  Frame f;
  f.origin_W = origin_W;
  f.R_WF = R_WF;
  return f;
}

SideBodies build_spindle_upright(System& system, const std::string& name, const Eigen::Isometry3d& X_WR,
                                 const CommonParams& p, Side s, BuildSummary& summary) {
  const Mat3 R_WR = X_WR.rotation();
  const Mat3 R_WS = R_WR * R_RS(p.camber_rad, p.toe_rad, s);
  SideBodies out;
  BodySpec spindle;
  spindle.name = name + "_spindle" + suffix(s);
  spindle.mass = p.spindle.mass;
  spindle.inertia_B = p.spindle.inertia;
  spindle.position_W = X_WR * on_side(p.spindle.p_RBo_R, s);
  spindle.orientation_WB = Quat(R_WS);
  out.spindle = system.add_body(spindle);

  BodySpec upright;
  upright.name = name + "_upright" + suffix(s);
  upright.mass = p.upright.mass;
  upright.inertia_B = mirror_inertia(p.upright.inertia, s);
  upright.position_W = X_WR * on_side(p.upright.p_RBo_R, s);
  upright.orientation_WB = Quat(R_WR);
  out.upright = system.add_body(upright);
  summary.bodies += 2;

  // the spindle turns on the upright about its own y axis
  system.add_revolute(name + "_revolute" + suffix(s), out.upright, out.spindle,
                      frame_from_z_axis(spindle.position_W, R_WS.col(1)));
  ++summary.joints;

  // axle shaft: its speed is the spindle's absolute spin about minus the
  // spindle's y axis, Chrono's convention (ChShaftBodyRotation with direction
  // (0, -1, 0)), so that drivelines ported with Chrono's data turn the wheels
  // the same way; coupled to the ground, not the upright, as in Chrono, so a
  // driveline's torque acts on the spindle alone
  ShaftSpec axle;
  axle.name = name + "_axle" + suffix(s);
  axle.inertia = p.axle_inertia;
  out.axle = system.add_shaft(axle);
  system.add_shaft_body_coupling(name + "_axle_to_spindle" + suffix(s), out.axle, out.spindle, kGround, -R_WS.col(1));
  ++summary.shafts;
  ++summary.joints;
  return out;
}

void add_arm_pivot(System& system, const std::string& name, BodyId chassis, BodyId arm, const Vec3& front_W,
                   const Vec3& back_W, const std::optional<BushingParams>& bushing, BuildSummary& summary) {
  const Frame f = frame_from_z_axis(0.5 * (front_W + back_W), front_W - back_W);
  if (!bushing) {
    system.add_revolute(name, chassis, arm, f);
    ++summary.joints;
    return;
  }
  // Chrono's vehicle bushing: stiff in the five directions a revolute locks,
  // the "DOF" values about its axis
  BushingSpec b;
  b.name = name;
  b.body_A = chassis;
  b.body_C = arm;
  b.frame = f;
  b.stiffness << bushing->k_lin, bushing->k_lin, bushing->k_lin, bushing->k_rot, bushing->k_rot, bushing->k_rot_dof;
  b.damping << bushing->c_lin, bushing->c_lin, bushing->c_lin, bushing->c_rot, bushing->c_rot, bushing->c_rot_dof;
  system.add_bushing(b);
  ++summary.forces;
}

void add_tsda(System& system, const std::string& name, BodyId chassis, BodyId other, const Eigen::Isometry3d& X_WR,
              const TsdaParams& t, Side s, BuildSummary& summary) {
  const Vec3 a_W = X_WR * on_side(t.p_chassis_R, s);
  const Vec3 c_W = X_WR * on_side(t.p_other_R, s);
  ++summary.forces;
  if (t.has_map()) {
    system.add_force_element(make_map_spring_damper(system, name, chassis, a_W, other, c_W, t));
    return;
  }
  SpringDamperSpec spec;
  spec.name = name;
  spec.body_A = chassis;
  spec.body_C = other;
  spec.point_A_W = a_W;
  spec.point_C_W = c_W;
  spec.stiffness = t.stiffness;
  spec.damping = t.damping;
  if (!t.stiffness_curve.empty()) spec.stiffness_curve = Table1D(t.stiffness_curve, name + " spring curve");
  if (!t.damping_curve.empty()) spec.damping_curve = Table1D(t.damping_curve, name + " damping curve");
  // a pure damper has no free length: the length at assembly is as good as any
  spec.free_length = t.free_length;
  spec.preload = t.preload;
  spec.min_length = t.min_length;
  spec.max_length = t.max_length;
  system.add_spring_damper(spec);
}

}  // namespace motive::plugins::wishbone
