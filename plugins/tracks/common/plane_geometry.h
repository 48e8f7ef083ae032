// Small helpers of the gears' 2-D geometry in the gear's x-z plane
// ((u, v) = (x_G, z_G), angles atan2(v, u)): sprocket_profile.cpp and
// band_tooth_contact.cpp.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace motive::plugins::tracks::plane {

using Vec2 = Eigen::Vector2d;

inline constexpr double kTwoPi = 2 * std::numbers::pi;

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline Vec2 polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }
inline double angle_of(const Vec2& p) { return std::atan2(p.y(), p.x()); }
// x mod 2 pi in [0, 2 pi)
inline double wrap(double x) {
  x = std::fmod(x, kTwoPi);
  return x < 0 ? x + kTwoPi : x;
}
// p turned counter-clockwise by `angle`
inline Vec2 rotate(const Vec2& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

}  // namespace motive::plugins::tracks::plane
