#include "map_spring_damper.h"

#include "motive/kernel/line_force.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace motive::plugins::wishbone {

namespace {

constexpr double kStopStiffness = 1e6;  // N/m, as the kernel's spring-damper

// Segment i of the sorted abscissae xs holding x, and the fraction along it,
// clamped to [0, 1]; `inside` tells whether x was within the table.
struct Where {
  std::size_t i;
  double s;
  bool inside;
};
Where locate(const std::vector<double>& xs, double x) {
  const std::size_t n = xs.size();
  if (x <= xs.front()) return {0, 0, false};
  if (x >= xs.back()) return {n - 2, 1, false};
  const std::size_t i = std::upper_bound(xs.begin(), xs.end(), x) - xs.begin() - 1;
  return {i, (x - xs[i]) / (xs[i + 1] - xs[i]), true};
}

class MapSpringDamper final : public ForceElement, public LineForce {
 public:
  MapSpringDamper(std::string name, BodyId a, BodyId c, const Vec3& sA, const Vec3& sC, TsdaParams t)
      : ForceElement(std::move(name)), nodes_{NodeRef::body(a), NodeRef::body(c)}, sA_(sA), sC_(sC), t_(std::move(t)) {}

  const char* kind() const override { return "map spring-damper"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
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
    return evaluate_map(t_, l, v).force;
  }

  void evaluate(const KinematicsView& kin, ForceOutput& out) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Vec3 d = C.point_W(sC_) - A.point_W(sA_);
    const double l = d.norm();
    const Vec3 n = l > 0 ? Vec3(d / l) : Vec3::UnitZ();
    Eigen::Matrix<double, 1, 12> J;
    J.head<6>() = -n.transpose() * point_jacobian(A, sA_);
    J.tail<6>() = n.transpose() * point_jacobian(C, sC_);
    const double v = n.dot(C.point_velocity_W(sC_) - A.point_velocity_W(sA_));
    const MapLaw f = evaluate_map(t_, l, v);
    // tension pulls the points together
    Eigen::Map<Eigen::Matrix<double, 12, 1>> Q(out.force);
    Q = -J.transpose() * f.force;
    Eigen::Map<Eigen::Matrix<double, 12, 12, Eigen::RowMajor>> K(out.stiffness), Cm(out.damping);
    K.noalias() = (J.transpose() * std::max(f.dF_dl, 0.0)).lazyProduct(J);
    Cm.noalias() = (J.transpose() * std::max(f.dF_dv, 0.0)).lazyProduct(J);
  }

 private:
  std::array<NodeRef, 2> nodes_;
  Vec3 sA_, sC_;
  TsdaParams t_;
};

}  // namespace

MapLaw evaluate_map(const TsdaParams& t, double l, double v) {
  const Where a = locate(t.map_lengths, l);
  const Where b = locate(t.map_speeds, v);
  const auto& F = t.map_force;
  const double f00 = F[b.i][a.i], f01 = F[b.i][a.i + 1], f10 = F[b.i + 1][a.i], f11 = F[b.i + 1][a.i + 1];
  const double dl = t.map_lengths[a.i + 1] - t.map_lengths[a.i];
  const double dv = t.map_speeds[b.i + 1] - t.map_speeds[b.i];
  MapLaw r;
  r.force = (1 - b.s) * ((1 - a.s) * f00 + a.s * f01) + b.s * ((1 - a.s) * f10 + a.s * f11);
  if (a.inside) r.dF_dl = ((1 - b.s) * (f01 - f00) + b.s * (f11 - f10)) / dl;
  if (b.inside) r.dF_dv = ((1 - a.s) * (f10 - f00) + a.s * (f11 - f01)) / dv;
  r.force -= t.preload;
  if (t.min_length && l < *t.min_length) {
    r.force += kStopStiffness * (l - *t.min_length);
    r.dF_dl += kStopStiffness;
  }
  if (t.max_length && l > *t.max_length) {
    r.force += kStopStiffness * (l - *t.max_length);
    r.dF_dl += kStopStiffness;
  }
  return r;
}

std::unique_ptr<ForceElement> make_map_spring_damper(const System& system, const std::string& name, BodyId a,
                                                     const Vec3& point_A_W, BodyId c, const Vec3& point_C_W,
                                                     const TsdaParams& t) {
  const BodyKinematics& A = system.body(a);
  const BodyKinematics& C = system.body(c);
  return std::make_unique<MapSpringDamper>(name, a, c, A.R_WB.transpose() * (point_A_W - A.p_W),
                                           C.R_WB.transpose() * (point_C_W - C.p_W), t);
}

}  // namespace motive::plugins::wishbone
