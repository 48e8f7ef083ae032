#include "chrono_tsda.h"

#include "motive/kernel/line_force.h"

#include <algorithm>
#include <array>
#include <cstdio>

namespace motive::plugins::axle {

namespace {

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double non_negative(const ConfigValue& node, const std::string& key) {
  const double v = read_number(node, key);
  if (!(v >= 0)) throw ConfigError(require(node, key).where, "expected a number >= 0, got " + format(v));
  return v;
}

// Chrono's SpringForce::enable_stops table (from an ADAMS/Car example):
// overshoot m -> force N
constexpr std::array<std::pair<double, double>, 11> kStopTable = {{{0.0, 0.0},
                                                                   {2.0e-3, 200.0},
                                                                   {4.0e-3, 400.0},
                                                                   {6.0e-3, 600.0},
                                                                   {8.0e-3, 800.0},
                                                                   {10.0e-3, 1000.0},
                                                                   {20.0e-3, 2500.0},
                                                                   {30.0e-3, 4500.0},
                                                                   {40.0e-3, 7500.0},
                                                                   {50.0e-3, 12500.0},
                                                                   {60.0e-3, 125000.0}}};

class ChronoTsda final : public ForceElement, public LineForce {
 public:
  ChronoTsda(std::string name, BodyId a, BodyId c, const Vec3& sA, const Vec3& sC, ChronoTsdaParams t)
      : ForceElement(std::move(name)), nodes_{NodeRef::body(a), NodeRef::body(c)}, sA_(sA), sC_(sC), t_(t) {}

  const char* kind() const override { return "Chrono spring-damper"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  bool writes_every_output() const override { return true; }
  std::array<Vec3, 2> line_points_W(const KinematicsView& kin) const override {
    return {kin.body(nodes_[0]).point_W(sA_), kin.body(nodes_[1]).point_W(sC_)};
  }
  double line_tension(const KinematicsView& kin) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Vec3 d = C.point_W(sC_) - A.point_W(sA_);
    const double l = d.norm();
    const Vec3 n = l > 0 ? Vec3(d / l) : Vec3::UnitZ();
    const double v = n.dot(C.point_velocity_W(sC_) - A.point_velocity_W(sA_));
    return axle::evaluate(t_, l, v).tension;
  }

  void evaluate(const KinematicsView& kin, ForceOutput& out) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Vec3 d = C.point_W(sC_) - A.point_W(sA_);
    const double l = d.norm();
    const Vec3 n = l > 0 ? Vec3(d / l) : Vec3::UnitZ();
    // J = dl/d(v_A, w_A, v_C, w_C): n^T times the points' Jacobians,
    // n^T [I, -R [s]x] = [n^T, (s x R^T n)^T] (the kernel's kinematics.cpp)
    const Vec3 nA = A.R_WB.transpose() * n, nC = C.R_WB.transpose() * n;
    Eigen::Matrix<double, 1, 12> J;
    J << -n.transpose(), -sA_.cross(nA).transpose(), n.transpose(), sC_.cross(nC).transpose();
    // dl/dt = J v, the bodies' angular velocities being in their own frames
    const double v = n.dot(C.v_W - A.v_W) + nC.dot(C.w_B.cross(sC_)) - nA.dot(A.w_B.cross(sA_));
    const TsdaLaw f = axle::evaluate(t_, l, v);
    Eigen::Map<Eigen::Matrix<double, 12, 1>> Q(out.force);
    Q = -J.transpose() * f.tension;
    // K = J^T J dT/dl and C = J^T J dT/dl', row by row (each row one
    // vectorized scaling of J, where Eigen's lazy outer product is not)
    const double k = std::max(f.dT_dl, 0.0), c = std::max(f.dT_dv, 0.0);
    for (int i = 0; i < 12; ++i) {
      Eigen::Map<Eigen::Matrix<double, 1, 12>>(out.stiffness + 12 * i) = (J[i] * k) * J;
      Eigen::Map<Eigen::Matrix<double, 1, 12>>(out.damping + 12 * i) = (J[i] * c) * J;
    }
  }

 private:
  std::array<NodeRef, 2> nodes_;
  Vec3 sA_, sC_;
  ChronoTsdaParams t_;
};

// A table's value at x and its slope, held at the end values outside.
double interpolate(const std::vector<std::pair<double, double>>& table, double x, double& slope) {
  slope = 0;
  if (x <= table.front().first) return table.front().second;
  if (x >= table.back().first) return table.back().second;
  std::size_t i = 1;
  while (table[i].first < x) ++i;
  const auto [x0, y0] = table[i - 1];
  const auto [x1, y1] = table[i];
  slope = (y1 - y0) / (x1 - x0);
  return y0 + slope * (x - x0);
}

// A curve of [x, y] rows, x strictly increasing.
std::vector<std::pair<double, double>> read_curve(const ConfigValue& node, const std::string& key) {
  const ConfigValue& c = require(node, key);
  std::vector<std::pair<double, double>> table;
  for (const ConfigValue& row : c.elements()) {
    if (row.elements().size() != 2 || !row.elements()[0].is_number() || !row.elements()[1].is_number())
      throw ConfigError(row.where, "expected a row [x, y] of two numbers");
    if (!table.empty() && !(row.elements()[0].number > table.back().first))
      throw ConfigError(row.where, "expected x to increase from row to row, got " + format(row.elements()[0].number) +
                                       " after " + format(table.back().first));
    table.emplace_back(row.elements()[0].number, row.elements()[1].number);
  }
  if (table.size() < 2) throw ConfigError(c.where, "expected at least two rows [x, y], got " + format(table.size()));
  return table;
}

}  // namespace

double stop_force(double x, double* slope) {
  if (slope) *slope = 0;
  if (x <= 0) return 0;
  if (x >= kStopTable.back().first) return kStopTable.back().second;  // held beyond, as ChFunctionInterp
  std::size_t i = 1;
  while (kStopTable[i].first < x) ++i;
  const auto [x0, f0] = kStopTable[i - 1];
  const auto [x1, f1] = kStopTable[i];
  const double k = (f1 - f0) / (x1 - x0);
  if (slope) *slope = k;
  return f0 + k * (x - x0);
}

TsdaLaw evaluate(const ChronoTsdaParams& t, double l, double v) {
  TsdaLaw r;
  if (t.spring_curve.empty()) {
    r.tension = t.stiffness * (l - t.free_length) - t.preload;
    r.dT_dl = t.stiffness;
  } else {
    r.tension = interpolate(t.spring_curve, l - t.free_length, r.dT_dl) - t.preload;
  }
  if (t.min_length && t.max_length) {
    double s = 0;
    if (l < *t.min_length) {  // bump: pushes apart
      r.tension -= stop_force(*t.min_length - l, &s);
      r.dT_dl += s;
    }
    if (l > *t.max_length) {  // rebound: pulls together
      r.tension += stop_force(l - *t.max_length, &s);
      r.dT_dl += s;
    }
  }
  // the damper: a curve, or degressive when the file says so
  if (!t.damping_curve.empty()) {
    r.tension += interpolate(t.damping_curve, v, r.dT_dv);
    return r;
  }
  const double d = v >= 0 ? 1 + t.degressivity_expansion * v : 1 - t.degressivity_compression * v;
  r.tension += t.damping * v / d;
  r.dT_dv = t.damping / (d * d);
  return r;
}

ChronoTsdaParams read_chrono_tsda(const ConfigValue& node, const std::string& other_key, bool needs_spring,
                                  bool needs_damper) {
  ChronoTsdaParams t;
  t.p_chassis_R = read_vec3(node, "Location Chassis");
  t.p_other_R = read_vec3(node, other_key);
  if (const ConfigValue* v = node.find("Map Data"))
    throw ConfigError(v->where, "Map Data is not supported by this template yet");
  // Chrono's ReadTSDAFunctorJSON: a rate or a curve for the spring, a
  // coefficient or a curve for the damper
  const bool kc = node.find("Spring Curve Data"), cc = node.find("Damping Curve Data");
  const bool k = node.find("Spring Coefficient") || kc, c = node.find("Damping Coefficient") || cc;
  if (needs_spring && !k)
    throw ConfigError(node.where, "expected \"Spring Coefficient\" or \"Spring Curve Data\", found neither");
  if (needs_damper && !c)
    throw ConfigError(node.where, "expected \"Damping Coefficient\" or \"Damping Curve Data\", found neither");
  if (kc) t.spring_curve = read_curve(node, "Spring Curve Data");
  if (cc) t.damping_curve = read_curve(node, "Damping Curve Data");
  if (k) {
    if (!kc) t.stiffness = non_negative(node, "Spring Coefficient");
    t.free_length = read_number(node, "Free Length");
    if (!(t.free_length > 0))
      throw ConfigError(require(node, "Free Length").where, "expected a number > 0 m, got " + format(t.free_length));
  }
  t.preload = read_number(node, "Preload", 0);
  if (node.find("Minimum Length") && node.find("Maximum Length")) {
    t.min_length = non_negative(node, "Minimum Length");
    t.max_length = non_negative(node, "Maximum Length");
  }
  if (c && !cc) {
    t.damping = non_negative(node, "Damping Coefficient");
    if (node.find("Degressivity Compression") && node.find("Degressivity Expansion")) {
      t.degressivity_compression = non_negative(node, "Degressivity Compression");
      t.degressivity_expansion = non_negative(node, "Degressivity Expansion");
    }
  }
  if ((t.p_chassis_R - t.p_other_R).norm() < 1e-6)
    throw ConfigError(require(node, other_key).where,
                      "coincides with \"Location Chassis\"; a spring or damper needs a length");
  return t;
}

std::unique_ptr<ForceElement> make_chrono_tsda(const System& system, const std::string& name, BodyId a,
                                               const Vec3& point_A_W, BodyId c, const Vec3& point_C_W,
                                               const ChronoTsdaParams& t) {
  const BodyKinematics& A = system.body(a);
  const BodyKinematics& C = system.body(c);
  return std::make_unique<ChronoTsda>(name, a, c, A.R_WB.transpose() * (point_A_W - A.p_W),
                                      C.R_WB.transpose() * (point_C_W - C.p_W), t);
}

}  // namespace motive::plugins::axle
