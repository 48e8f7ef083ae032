#include "rig_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace motive::cli::rig {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the spin axis oriented towards +y
Vec3 left_axis(const WheelPose& p) {
  const Vec3 a = p.R_WS.col(1);
  return a.y() < 0 ? Vec3(-a) : a;
}
}  // namespace

Vec3 outward_axis(const WheelPose& p, Side side) {
  const Vec3 a = left_axis(p);
  return side == Side::Left ? a : Vec3(-a);
}

double heading(const WheelPose& p) {
  // the wheel's forward direction, y_spin x z, projected on the ground
  const Vec3 h = left_axis(p).cross(Vec3::UnitZ());
  return std::atan2(h.y(), h.x());
}

double toe(const WheelPose& p, Side side) { return side == Side::Left ? -heading(p) : heading(p); }

double camber(const WheelPose& p, Side side) {
  // the top leaning outward tips the outward axis down
  return std::asin(std::clamp(-outward_axis(p, side).z(), -1.0, 1.0));
}

Twist twist(const WheelPose& a, const WheelPose& b) {
  const Eigen::AngleAxisd aa(b.R_WS * a.R_WS.transpose());
  // the chord is the tangent at the arc's middle: refer it to the midpoint,
  // which makes the axis second-order accurate in the step
  return {aa.angle() * aa.axis(), b.centre_W - a.centre_W, 0.5 * (a.centre_W + b.centre_W)};
}

std::optional<Axis> steering_axis(const Twist& steer, const Twist* travel) {
  Vec3 w = steer.w, v = steer.v;
  if (travel) {
    // both at the steering motion's point
    const Vec3 wt = travel->w, vt = travel->v + travel->w.cross(steer.at - travel->at);
    // pitch (w - a wt).(v - a vt) = 0: A a^2 + B a + C = 0
    const double A = wt.dot(vt), B = -(wt.dot(v) + w.dot(vt)), C = w.dot(v);
    double a = 0;
    if (std::fabs(A) < 1e-14 * (std::fabs(B) + std::fabs(C)) || A == 0) {
      a = B != 0 ? -C / B : 0;
    } else {
      const double disc = B * B - 4 * A * C;
      if (disc < 0) {
        a = -B / (2 * A);  // the least pitch
      } else {
        const double r1 = (-B + std::sqrt(disc)) / (2 * A), r2 = (-B - std::sqrt(disc)) / (2 * A);
        a = std::fabs(r1) < std::fabs(r2) ? r1 : r2;
      }
    }
    w -= a * wt, v -= a * vt;
  }
  const double w2 = w.squaredNorm();
  if (!(w2 > 1e-16)) return std::nullopt;
  Axis out;
  // the point of the axis nearest `at`: where the velocity is along w
  out.point_W = steer.at + w.cross(v) / w2;
  out.direction_W = w.normalized();
  if (out.direction_W.z() < 0) out.direction_W = -out.direction_W;
  return out;
}

double caster(const Axis& k) { return std::atan2(-k.direction_W.x(), k.direction_W.z()); }

double kingpin_inclination(const Axis& k, Side side) {
  const double inward_y = side == Side::Left ? -k.direction_W.y() : k.direction_W.y();
  return std::atan2(inward_y, k.direction_W.z());
}

double scrub_radius(const Axis& k, const Vec3& contact_W, Side side, double ground_z) {
  if (!(std::fabs(k.direction_W.z()) > 1e-9)) return kNaN;
  const Vec3 g = k.point_W + k.direction_W * ((ground_z - k.point_W.z()) / k.direction_W.z());
  return side == Side::Left ? contact_W.y() - g.y() : g.y() - contact_W.y();
}

std::optional<Line2> instant_centre_line(const Vec3& contact_W, const Vec3& before_W, const Vec3& after_W) {
  const Vec2 v(after_W.y() - before_W.y(), after_W.z() - before_W.z());
  if (!(v.norm() > 1e-12)) return std::nullopt;
  Line2 l;
  l.point = Vec2(contact_W.y(), contact_W.z());
  l.direction = Vec2(-v.y(), v.x()).normalized();
  return l;
}

std::optional<Vec2> intersect(const Line2& a, const Line2& b) {
  // a.point + s a.direction = b.point + t b.direction
  const double det = -a.direction.x() * b.direction.y() + a.direction.y() * b.direction.x();
  if (!(std::fabs(det) > 1e-6)) return std::nullopt;  // the sine of their angle
  const Vec2 d = b.point - a.point;
  const double s = (-d.x() * b.direction.y() + d.y() * b.direction.x()) / det;
  return Vec2(a.point + s * a.direction);
}

double ackermann_percent(double left, double right, double wheelbase, double track) {
  // turning left the left wheel is the inner one; mirror a right turn
  const bool turning_left = left + right >= 0;
  const double inner = turning_left ? left : -right;
  const double outer = turning_left ? right : -left;
  if (!(inner > 0.5 * std::numbers::pi / 180) || !(wheelbase > 0) || !(track > 0)) return kNaN;
  const double ideal_outer = std::atan(1.0 / (1.0 / std::tan(inner) + track / wheelbase));
  return 100 * (inner - outer) / (inner - ideal_outer);
}

}  // namespace motive::cli::rig
