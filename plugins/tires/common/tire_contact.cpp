#include "tire_contact.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motive::plugins::tire_common {

namespace {

struct Ground {
  double height;
  Vec3 normal_W;
  double mu;
};

Ground sample(const TerrainSubsystem* terrain, double default_mu, double x, double y) {
  if (!terrain) return {0, Vec3::UnitZ(), default_mu};
  return {terrain->height(x, y), terrain->normal(x, y).normalized(), terrain->friction(x, y)};
}

}  // namespace

BodyKinematics offset_along_spin_axis(const BodyKinematics& b, double offset) {
  if (offset == 0) return b;
  BodyKinematics k = b;
  const Vec3 s_B(0, offset, 0);
  k.p_W = b.point_W(s_B);
  k.v_W = b.point_velocity_W(s_B);
  return k;
}

Patch find_contact(const BodyKinematics& b, const TerrainSubsystem* terrain, double default_mu, double r0,
                   double width, ContactMethod method) {
  Patch k;
  k.r0 = r0;
  const Vec3 c_W = b.p_W;
  const Vec3 a_W = b.R_WB.col(1);
  k.spin_axis_W = a_W;
  const Ground g = sample(terrain, default_mu, c_W.x(), c_W.y());
  Vec3 n_W = g.normal_W;
  Vec3 q_W(c_W.x(), c_W.y(), g.height);  // a point of the terrain plane
  if (method == ContactMethod::FourPoint) {
    // heading on the ground from the centre sample's normal, then four
    // samples around the point below the centre; the plane through their
    // mean with the normal of the diagonals' cross product
    Vec3 x_W = a_W.cross(n_W);
    if (x_W.norm() > 1e-6) {
      x_W.normalize();
      const Vec3 y_W = n_W.cross(x_W);
      const double dx = 0.1 * r0, dy = 0.3 * width;
      Vec3 p[4];
      const double sx[4] = {dx, -dx, -dx, dx}, sy[4] = {dy, dy, -dy, -dy};
      for (int i = 0; i < 4; ++i) {
        const Vec3 s_W = q_W + sx[i] * x_W + sy[i] * y_W;
        p[i] = Vec3(s_W.x(), s_W.y(), sample(terrain, default_mu, s_W.x(), s_W.y()).height);
      }
      const Vec3 n = (p[0] - p[2]).cross(p[1] - p[3]);
      if (n.norm() > 1e-12 && n.z() > 0) {
        n_W = n.normalized();
        q_W = (p[0] + p[1] + p[2] + p[3]) / 4;
      }
    }
  }
  k.mu = g.mu;
  const double d = (c_W - q_W).dot(n_W);  // centre height above the plane
  Vec3 u_W = n_W - n_W.dot(a_W) * a_W;    // in the wheel plane, towards the normal
  const double un = u_W.norm();
  if (un < 1e-6) return k;  // wheel lying flat on the ground
  u_W /= un;
  // the disc's point towards the plane is at c - r0 u; its depth below the
  // plane along n is r0 un - d, i.e. a radial deflection (r0 un - d) / un
  const double deflection = r0 - d / un;
  if (!(deflection > 0)) return k;
  const Vec3 x_W = a_W.cross(n_W).normalized();
  k.R_WK.col(0) = x_W;
  k.R_WK.col(1) = n_W.cross(x_W);
  k.R_WK.col(2) = n_W;
  k.p_W = c_W - (d / un) * u_W;
  k.deflection = deflection;
  k.deflection_rate = -b.v_W.dot(n_W) / un;
  k.camber = std::asin(std::clamp(a_W.dot(n_W), -1.0, 1.0));
  k.vx = b.v_W.dot(x_W);
  k.vy = b.v_W.dot(k.R_WK.col(1));
  k.omega = b.w_B.y();
  k.in_contact = true;
  return k;
}

VerticalLoad::VerticalLoad(std::vector<std::pair<double, double>> curve, double damping)
    : curve_(std::move(curve)), damping_(damping) {
  if (curve_.size() < 2) throw std::invalid_argument("vertical load curve needs at least two points");
  for (std::size_t i = 1; i < curve_.size(); ++i)
    if (!(curve_[i].first > curve_[i - 1].first) || curve_[i].second < curve_[i - 1].second)
      throw std::invalid_argument("vertical load curve must rise with deflection");
  const auto& a = curve_[curve_.size() - 2];
  const auto& z = curve_.back();
  stiffness_ = (z.second - a.second) / (z.first - a.first);
}

double VerticalLoad::spring(double x) const {
  if (curve_.empty()) return stiffness_ * x;
  // below the table: from (0, 0) to its first point, so a table that does
  // not start at zero deflection has no force step at first touch
  if (x <= curve_.front().first)
    return curve_.front().first > 0 ? curve_.front().second * std::max(0.0, x) / curve_.front().first
                                    : curve_.front().second;
  if (x >= curve_.back().first) return curve_.back().second + stiffness_ * (x - curve_.back().first);
  const auto hi = std::upper_bound(curve_.begin(), curve_.end(), x,
                                   [](double v, const std::pair<double, double>& p) { return v < p.first; });
  const auto lo = hi - 1;
  return lo->second + (hi->second - lo->second) * (x - lo->first) / (hi->first - lo->first);
}

double VerticalLoad::force(double deflection, double rate) const {
  if (deflection <= 0) return 0;
  return std::max(0.0, spring(deflection) + damping_ * rate);
}

double VerticalLoad::static_deflection(double Fz) const {
  double lo = 0, hi = 1e-3;
  while (spring(hi) < Fz && hi < 1e3) hi *= 2;
  for (int i = 0; i < 100; ++i) {
    const double mid = (lo + hi) / 2;
    (spring(mid) < Fz ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

Slips practical_slips(double vx, double vy, double omega, double r_effective, double v_min) {
  const double v = std::max(std::fabs(vx), v_min);
  return {(r_effective * omega - vx) / v, std::atan(vy / v)};
}

void apply(System& system, BodyId wheel, const Patch& patch, const Vec3& force_K, const Vec3& moment_K) {
  const Vec3 F_W = patch.R_WK * force_K;
  const Vec3 M_W = patch.R_WK * moment_K;
  system.add_external_force(wheel, F_W, patch.p_W);
  system.add_external_torque(wheel, M_W);
}

}  // namespace motive::plugins::tire_common
