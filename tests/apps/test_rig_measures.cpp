// The suspension rig's wheel measures (apps/motive/rig_measures.h) on poses
// built from their definitions (SAE J670, ISO 8855): a wheel steered,
// cambered, turned about a known axis; a roll centre from two known instant
// centres; Ackermann of an ideal Ackermann pair.
#include "rig_measures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace motive;
using namespace motive::cli::rig;
constexpr double kDeg = std::numbers::pi / 180;

Mat3 about(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

WheelPose wheel(double y, const Mat3& R) { return {Vec3(0, y, 0), R}; }

TEST(RigMeasures, ToeInIsPositiveOnBothSides) {
  // the left wheel's front towards the centre line: heading to the right
  EXPECT_NEAR(toe(wheel(0.8, about(Vec3::UnitZ(), -2 * kDeg)), Side::Left), 2 * kDeg, 1e-12);
  EXPECT_NEAR(toe(wheel(-0.8, about(Vec3::UnitZ(), 2 * kDeg)), Side::Right), 2 * kDeg, 1e-12);
  EXPECT_NEAR(heading(wheel(0.8, about(Vec3::UnitZ(), 10 * kDeg))), 10 * kDeg, 1e-12);  // steer left positive
  // a right spindle whose y axis points to the right measures the same
  EXPECT_NEAR(toe(wheel(-0.8, about(Vec3::UnitZ(), 2 * kDeg) * about(Vec3::UnitZ(), std::numbers::pi)), Side::Right),
              2 * kDeg, 1e-12);
}

TEST(RigMeasures, CamberIsNegativeWhenTheTopLeansInward) {
  // left wheel, top towards -y: a turn about +x tips its spin axis up
  EXPECT_NEAR(camber(wheel(0.8, about(Vec3::UnitX(), 3 * kDeg)), Side::Left), -3 * kDeg, 1e-12);
  // right wheel, top towards +y (inward): about -x
  EXPECT_NEAR(camber(wheel(-0.8, about(Vec3::UnitX(), -3 * kDeg)), Side::Right), -3 * kDeg, 1e-12);
  EXPECT_NEAR(camber(wheel(-0.8, about(Vec3::UnitX(), 3 * kDeg)), Side::Right), 3 * kDeg, 1e-12);
}

TEST(RigMeasures, SteeringAxisOfATurnAboutAKnownAxis) {
  // a left wheel turning about an axis through (0.05, 0.7, -0.3) whose top
  // leans 4 deg rearward and 10 deg inward
  const Vec3 p(0.05, 0.7, -0.3);
  const Vec3 k = Vec3(-std::tan(4 * kDeg), -std::tan(10 * kDeg), 1).normalized();
  const WheelPose a{Vec3(0, 0.9, 0), Mat3::Identity()};
  const double angle = 1e-4;
  const WheelPose b{p + about(k, angle) * (a.centre_W - p), about(k, angle)};
  // the rig's travel motion: a pure lift (no rotation), which the pure
  // turn does not need
  const Twist lift{Vec3::Zero(), Vec3(0, 0, 1e-3), a.centre_W};
  const auto axis = steering_axis(twist(a, b), &lift);
  ASSERT_TRUE(axis);
  EXPECT_NEAR(caster(*axis), 4 * kDeg, 1e-6);
  EXPECT_NEAR(kingpin_inclination(*axis, Side::Left), 10 * kDeg, 1e-6);
  // the axis meets the ground z = -0.45 at y = 0.7 + 0.15 tan(10 deg)
  const double ground_y = 0.7 + 0.15 * std::tan(10 * kDeg);
  EXPECT_NEAR(scrub_radius(*axis, Vec3(0, 0.9, -0.45), Side::Left, -0.45), 0.9 - ground_y, 1e-6);
  // mixed with some lift, the zero-pitch part is the same turn
  Twist mixed = twist(a, b);
  mixed.v += 0.3 * lift.v;
  const auto again = steering_axis(mixed, &lift);
  ASSERT_TRUE(again);
  EXPECT_NEAR(caster(*again), 4 * kDeg, 1e-6);
  EXPECT_NEAR(kingpin_inclination(*again, Side::Left), 10 * kDeg, 1e-6);
}

TEST(RigMeasures, RollCentreFromTwoInstantCentres) {
  // swing arms pivoting at (y, z) = (+-0.2, 0.3): each contact centre
  // (+-0.8, 0) moves normal to the line to its pivot; by symmetry the lines
  // meet on the centre line at 0.3 * 0.8 / 0.6 = 0.4 m
  auto contact_line = [](double y) {
    const Vec3 c(0, y, 0), ic(0, y > 0 ? 0.2 : -0.2, 0.3);
    const Vec3 r = c - ic, v = Vec3::UnitX().cross(r) * 1e-3;  // turning about x
    return *instant_centre_line(c, c - v, c + v);
  };
  const auto rc = intersect(contact_line(0.8), contact_line(-0.8));
  ASSERT_TRUE(rc);
  EXPECT_NEAR(rc->x(), 0, 1e-12);
  EXPECT_NEAR(rc->y(), 0.4, 1e-12);
  // a rigid axle rising: both lines horizontal, no centre
  const Vec3 up(0, 0, 1e-3);
  EXPECT_FALSE(intersect(*instant_centre_line(Vec3(0, 0.8, 0), Vec3(0, 0.8, 0) - up, Vec3(0, 0.8, 0) + up),
                         *instant_centre_line(Vec3(0, -0.8, 0), Vec3(0, -0.8, 0) - up, Vec3(0, -0.8, 0) + up)));
}

TEST(RigMeasures, AckermannOfIdealAckermannIsAHundredPercent) {
  const double L = 3, t = 1.6, inner = 25 * kDeg;
  const double outer = std::atan(1 / (1 / std::tan(inner) + t / L));
  EXPECT_NEAR(ackermann_percent(inner, outer, L, t), 100, 1e-9);       // turning left
  EXPECT_NEAR(ackermann_percent(-outer, -inner, L, t), 100, 1e-9);     // turning right
  EXPECT_NEAR(ackermann_percent(inner, inner, L, t), 0, 1e-9);         // parallel steer
  EXPECT_TRUE(std::isnan(ackermann_percent(0, 0, L, t)));
}

}  // namespace
