// The rotation increment of the integrator's Lie-group update,
// q_n+1 = q_n exp(dq_rot) (integrator.cpp): the unit quaternion of the
// rotation vector theta (body frame), [cos(a/2), sin(a/2)/a theta], a = |theta|.
#pragma once

#include "motive/kernel/types.h"

#include <cmath>

namespace motive::detail {

// rad: below it exp_map sums the Taylor series instead of calling sincos
constexpr double kExpMapSeriesAngle = 0.1;

inline Quat exp_map(const Vec3& theta) {
  const double a = theta.norm();
  if (a < 1e-8) {
    // second-order series keeps the unit norm to round-off
    Quat q(1 - a * a / 8, theta.x() / 2, theta.y() / 2, theta.z() / 2);
    return q.normalized();
  }
  if (a < kExpMapSeriesAngle) {
    // a step's rotation (a wheel at 32 rad/s turns 0.065 rad in 2 ms): the
    // Taylor series of cos(a/2) and sin(a/2)/a to x^8, x = a/2, whose
    // remainders (x^10/10!, x^10/11!) are below 3e-20 for a < 0.1, instead
    // of a call to sincos per body and update (66 a step on the UAZ SAE:
    // 0.5 of the integrator's own 5.3 us); the results move by rounding
    const double x2 = a * a / 4;
    const double c = 1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30 * (1 - x2 / 56)));
    const double s = 0.5 * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42 * (1 - x2 / 72))));
    return Quat(c, theta.x() * s, theta.y() * s, theta.z() * s);
  }
  const double s = std::sin(a / 2) / a;
  return Quat(std::cos(a / 2), theta.x() * s, theta.y() * s, theta.z() * s);
}

}  // namespace motive::detail
