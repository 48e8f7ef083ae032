// The integrator's rotation increment (kernel/src/exp_map.h) against libm:
// below kExpMapSeriesAngle its Taylor series must give the quaternion
// [cos(a/2), sin(a/2)/a theta] of std::cos and std::sin to a few ulps (the
// series' remainder is below 3e-20 there), of unit norm to round-off; above
// it, libm's own numbers.
#include "exp_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace motive::detail {
namespace {

Quat reference(const Vec3& theta) {
  const double a = theta.norm();
  const double s = std::sin(a / 2) / a;
  return Quat(std::cos(a / 2), theta.x() * s, theta.y() * s, theta.z() * s);
}

TEST(ExpMap, TheSeriesIsLibmsQuaternionToAFewUlps) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  int checked = 0;
  for (double a = 2e-8; a < kExpMapSeriesAngle; a *= 1.05) {
    for (int k = 0; k < 4; ++k) {
      const Vec3 theta = a * Vec3(n(rng), n(rng), n(rng)).normalized();
      const Quat q = exp_map(theta), r = reference(theta);
      EXPECT_NEAR(q.w(), r.w(), 4e-16) << "a = " << a;
      // the vector part is theta times sin(a/2)/a: relative to its size
      const double scale = r.vec().norm();
      EXPECT_LE((q.vec() - r.vec()).norm(), 4e-16 * scale) << "a = " << a;
      EXPECT_NEAR(q.norm(), 1.0, 4e-16) << "a = " << a;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(ExpMap, AboveTheSeriesItIsLibm) {
  for (double a : {kExpMapSeriesAngle, 0.2, 1.0, 3.0}) {
    const Vec3 theta = a * Vec3(1, -2, 2) / 3;
    const Quat q = exp_map(theta), r = reference(theta);
    EXPECT_EQ(q.w(), r.w());
    EXPECT_EQ(q.vec(), r.vec());
  }
}

}  // namespace
}  // namespace motive::detail
