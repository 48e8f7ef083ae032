// The shared contact-patch geometry of the semi-empirical tires
// (plugins/tires/common/tire_contact.h) against geometry worked by hand: a
// disc of radius r0 over a plane, flat or sloped, upright, cambered or
// yawed; the vertical load's spring, table and inverse; the practical slips
// (Pacejka, "Tire and Vehicle Dynamics", 3rd ed., sec. 2.2); apply() seen
// through the accelerations it gives a free body.
#include "tire_contact.h"

#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motive::plugins::tire_common {
namespace {

// The plane z = z0 + tan(theta) x (rising along +x), friction mu.
class PlaneTerrain final : public TerrainSubsystem {
 public:
  PlaneTerrain(double theta, double z0 = 0, double mu = 0.7)
      : TerrainSubsystem("plane"), tan_(std::tan(theta)), z0_(z0), mu_(mu),
        n_(Vec3(-std::sin(theta), 0, std::cos(theta))) {}
  Status initialize(const BuildContext&) noexcept override { return {}; }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }
  double height(double x, double) const noexcept override { return z0_ + tan_ * x; }
  Vec3 normal(double, double) const noexcept override { return n_; }
  double friction(double, double) const noexcept override { return mu_; }

 private:
  double tan_, z0_, mu_;
  Vec3 n_;
};

// A wheel body at p_W, turned by R_WB (spin axis its y), moving at v_W.
BodyKinematics wheel(const Vec3& p_W, const Mat3& R_WB = Mat3::Identity(), const Vec3& v_W = Vec3::Zero(),
                     const Vec3& w_B = Vec3::Zero()) {
  BodyKinematics b;
  b.p_W = p_W;
  b.R_WB = R_WB;
  b.q_WB = Quat(R_WB);
  b.v_W = v_W;
  b.w_B = w_B;
  return b;
}

Mat3 rot(double angle, const Vec3& axis) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

constexpr double kR0 = 0.47, kWidth = 0.32;
constexpr ContactMethod kMethods[] = {ContactMethod::SinglePoint, ContactMethod::FourPoint};

TEST(TireContact, UprightWheelOverFlatGroundIsDeflectedByR0MinusHeight) {
  for (ContactMethod m : kMethods) {
    for (const double h : {0.46, 0.44, 0.40}) {
      const Patch k = find_contact(wheel(Vec3(2, -1, h), Mat3::Identity(), Vec3(0, 0, -0.3)), nullptr, 0.8, kR0,
                                   kWidth, m);
      ASSERT_TRUE(k.in_contact);
      EXPECT_NEAR(k.deflection, kR0 - h, 1e-12);
      EXPECT_NEAR(k.deflection_rate, 0.3, 1e-12);  // sinking at 0.3 m/s
      EXPECT_TRUE(k.p_W.isApprox(Vec3(2, -1, 0), 1e-12)) << k.p_W.transpose();
      EXPECT_TRUE(k.R_WK.isApprox(Mat3::Identity(), 1e-12));
      EXPECT_NEAR(k.camber, 0, 1e-12);
      EXPECT_EQ(k.mu, 0.8);  // the default friction without a terrain
      EXPECT_EQ(k.r0, kR0);
    }
    // just clear of the ground: no contact
    EXPECT_FALSE(find_contact(wheel(Vec3(0, 0, kR0 + 1e-6)), nullptr, 0.8, kR0, kWidth, m).in_contact);
  }
}

TEST(TireContact, SlopeGivesTheNormalDeflectionAndPointOfTheClosedForm) {
  const double theta = 0.2;  // rad, rising along +x
  const PlaneTerrain slope(theta, 0.1, 0.55);
  const Vec3 n(-std::sin(theta), 0, std::cos(theta));
  const Vec3 c(3, 0.5, 0.1 + std::tan(theta) * 3 + 0.45);  // 0.45 m vertically above the ground
  // the centre's distance to the plane: its vertical height times cos(theta)
  const double d = 0.45 * std::cos(theta);
  for (ContactMethod m : kMethods) {
    // spin axis world y lies in the slope: the wheel stands upright on it
    const Patch k = find_contact(wheel(c, Mat3::Identity(), Vec3(4, 0, 0)), &slope, 0.8, kR0, kWidth, m);
    ASSERT_TRUE(k.in_contact);
    EXPECT_NEAR(k.deflection, kR0 - d, 1e-9);
    EXPECT_TRUE(k.R_WK.col(2).isApprox(n, 1e-9)) << k.R_WK.col(2).transpose();
    // heading y x n: up the slope
    EXPECT_TRUE(k.R_WK.col(0).isApprox(Vec3(std::cos(theta), 0, std::sin(theta)), 1e-9));
    EXPECT_TRUE(k.p_W.isApprox(c - d * n, 1e-9)) << k.p_W.transpose();
    EXPECT_NEAR(k.camber, 0, 1e-9);
    EXPECT_EQ(k.mu, 0.55);
    // moving along world x at 4 m/s: 4 cos(theta) along the slope, sinking into it at 4 sin(theta)
    EXPECT_NEAR(k.vx, 4 * std::cos(theta), 1e-9);
    EXPECT_NEAR(k.vy, 0, 1e-9);
    EXPECT_NEAR(k.deflection_rate, 4 * std::sin(theta), 1e-9);
  }
}

TEST(TireContact, WheelRolledAboutHeadingByGammaHasCamberGamma) {
  const double h = 0.43;
  for (ContactMethod m : kMethods) {
    for (const double gamma : {0.05, -0.08}) {
      const Patch k = find_contact(wheel(Vec3(0, 0, h), rot(gamma, Vec3::UnitX())), nullptr, 0.8, kR0, kWidth, m);
      ASSERT_TRUE(k.in_contact);
      EXPECT_NEAR(k.camber, gamma, 1e-12);
      EXPECT_TRUE(k.R_WK.col(0).isApprox(Vec3::UnitX(), 1e-12));
      // the rim's lowest radius reaches down to h / cos(gamma) in the wheel plane
      EXPECT_NEAR(k.deflection, kR0 - h / std::cos(gamma), 1e-12);
      // the point below the centre along the wheel plane: shifted to +y for +gamma (top leaning to -y)
      EXPECT_TRUE(k.p_W.isApprox(Vec3(0, h * std::tan(gamma), 0), 1e-12)) << k.p_W.transpose();
    }
  }
}

TEST(TireContact, ContactFrameFollowsTheHeadingAndGivesVelocitiesInIt) {
  const double psi = 0.7;
  const Vec3 v_W(10, 2, 0);
  const Patch k = find_contact(wheel(Vec3(0, 0, 0.44), rot(psi, Vec3::UnitZ()), v_W, Vec3(1, 25, 0)), nullptr, 0.8,
                               kR0, kWidth, ContactMethod::SinglePoint);
  ASSERT_TRUE(k.in_contact);
  const Vec3 x(std::cos(psi), std::sin(psi), 0), y(-std::sin(psi), std::cos(psi), 0);
  EXPECT_TRUE(k.R_WK.col(0).isApprox(x, 1e-12));
  EXPECT_TRUE(k.R_WK.col(1).isApprox(y, 1e-12));
  EXPECT_NEAR(k.vx, v_W.dot(x), 1e-12);
  EXPECT_NEAR(k.vy, v_W.dot(y), 1e-12);
  EXPECT_EQ(k.omega, 25);
}

TEST(VerticalLoad, LinearSpringAndDamperNeverPull) {
  const VerticalLoad v(2e5, 1e3);
  EXPECT_DOUBLE_EQ(v.force(0.01, 0), 2000);
  EXPECT_DOUBLE_EQ(v.force(0.01, 0.5), 2500);
  EXPECT_EQ(v.force(0.01, -5), 0);  // rebounding faster than the spring pushes
  EXPECT_EQ(v.force(-0.01, 0), 0);  // out of contact
  EXPECT_EQ(v.force(0, 10), 0);
  EXPECT_NEAR(v.static_deflection(3000), 0.015, 1e-9);
  EXPECT_EQ(v.stiffness(), 2e5);
  EXPECT_EQ(v.damping(), 1e3);
}

TEST(VerticalLoad, TableInterpolatesExtrapolatesWithTheLastSlopeAndInverts) {
  const VerticalLoad v({{0, 0}, {0.01, 1000}, {0.03, 5000}}, 0);
  EXPECT_DOUBLE_EQ(v.force(0.005, 0), 500);
  EXPECT_DOUBLE_EQ(v.force(0.02, 0), 3000);
  EXPECT_DOUBLE_EQ(v.force(0.03, 0), 5000);
  // beyond the table: the last segment's slope, 2e5 N/m
  EXPECT_DOUBLE_EQ(v.stiffness(), 2e5);
  EXPECT_NEAR(v.force(0.05, 0), 9000, 1e-9);
  // static_deflection inverts the spring inside and beyond the table
  for (const double Fz : {250.0, 1000.0, 4200.0, 12000.0}) {
    const double dz = v.static_deflection(Fz);
    EXPECT_NEAR(v.force(dz, 0), Fz, 1e-6 * Fz) << Fz;
  }
  EXPECT_NEAR(v.static_deflection(4200), 0.01 + 3200.0 / 2e5, 1e-9);
  EXPECT_EQ(v.force(-0.001, 0), 0);
  // a table must rise
  EXPECT_THROW(VerticalLoad({{0, 0}, {0.01, 1000}, {0.005, 2000}}, 0), std::invalid_argument);
  EXPECT_THROW(VerticalLoad({{0, 0}}, 0), std::invalid_argument);
}

TEST(PracticalSlips, DefinitionAndRegularizationAtStandStill) {
  // driving: r_e omega above the speed
  Slips s = practical_slips(10, 0, 25, 0.44);
  EXPECT_NEAR(s.kappa, (0.44 * 25 - 10) / 10, 1e-12);
  EXPECT_NEAR(s.alpha, 0, 1e-12);
  // reversing and braking: |vx| in the denominator
  s = practical_slips(-5, 0, -10, 0.45);
  EXPECT_NEAR(s.kappa, (0.45 * -10 + 5) / 5, 1e-12);
  // moving to the left of the heading: positive alpha
  s = practical_slips(10, 1, 10 / 0.44, 0.44);
  EXPECT_NEAR(s.alpha, std::atan(0.1), 1e-12);
  EXPECT_NEAR(s.kappa, 0, 1e-12);
  // at stand-still |vx| is kept at v_min
  s = practical_slips(0, 0.05, 1, 0.4, 0.1);
  EXPECT_NEAR(s.kappa, 0.4 / 0.1, 1e-12);
  EXPECT_NEAR(s.alpha, std::atan(0.5), 1e-12);
  EXPECT_TRUE(std::isfinite(practical_slips(0, 0, 0, 0.4).kappa));
}

TEST(EffectiveRollingRadius, IsTwoThirdsUnloadedPlusOneThirdLoaded) {
  EXPECT_NEAR(effective_rolling_radius(0.47, 0.03), 2.0 / 3 * 0.47 + 1.0 / 3 * 0.44, 1e-12);
}

// apply(): the force at the contact point and the torque reach the body; a
// free body (no gravity) gets a = F/m and, from the force's lever arm about
// its centre plus the torque, an angular acceleration I^-1 (r x F + M).
TEST(TireContact, ApplyActsAtTheContactPoint) {
  System system;
  system.set_gravity(Vec3::Zero());
  BodySpec spec;
  spec.name = "wheel";
  spec.mass = 40;
  spec.inertia_B = Vec3(4, 7, 4).asDiagonal();
  spec.position_W = Vec3(0, 0, 0.44);
  const BodyId b = system.add_body(spec);
  system.finalize();
  const Patch k = find_contact(system.body(b), nullptr, 0.8, kR0, kWidth, ContactMethod::SinglePoint);
  ASSERT_TRUE(k.in_contact);
  const Vec3 F_K(400, -200, 0), M_K(0, 0, 30);
  // the kernel's integrator spreads a load's onset over the first steps
  // (system.h), so compare the directions and the ratio of the linear and
  // angular responses, which a common factor does not change
  const double h = 1e-4;
  apply(system, b, k, F_K, M_K);
  system.step(h);
  const Vec3 v1 = system.body(b).v_W, w1 = system.body(b).w_B;
  system.clear_external_loads();
  apply(system, b, k, F_K, M_K);
  system.step(h);
  const Vec3 a = (system.body(b).v_W - v1) / h, dw = (system.body(b).w_B - w1) / h;
  // lever from the centre to the contact point: -0.44 z
  const Vec3 torque = Vec3(0, 0, -0.44).cross(F_K) + M_K;
  const Vec3 alpha = Vec3(torque.x() / 4, torque.y() / 7, torque.z() / 4);
  const double c = a.x() / (F_K.x() / 40);
  EXPECT_NEAR(c, 1, 0.05);
  EXPECT_TRUE(a.isApprox(c * F_K / 40, 1e-6)) << a.transpose();
  EXPECT_TRUE(dw.isApprox(c * alpha, 1e-4)) << dw.transpose() << " against " << c * alpha.transpose();
}

// A dual wheel's tire sits `offset` along the spindle's spin axis (Chrono's
// ChWheel offset): its centre is there, and its velocity is the spindle's
// plus w x r (rigid-body kinematics, by hand); a yawing spindle moves the
// outer wheel's centre faster than its own.
TEST(TireContact, AnOffsetWheelIsTheSpindleMovedAlongItsAxisWithRigidBodyVelocity) {
  const double psi = 0.3, offset = 0.17;
  const Mat3 R = rot(psi, Vec3::UnitZ());
  const Vec3 w_B(0, 20, 0.5);  // spin and a yaw rate, body axes
  const BodyKinematics s = wheel(Vec3(1, 2, 0.44), R, Vec3(10, 0, 0), w_B);
  const BodyKinematics b = offset_along_spin_axis(s, offset);
  const Vec3 r_W = offset * R.col(1);
  EXPECT_TRUE(b.p_W.isApprox(s.p_W + r_W, 1e-12));
  EXPECT_TRUE(b.v_W.isApprox(s.v_W + (R * w_B).cross(r_W), 1e-12));
  EXPECT_TRUE(b.w_B.isApprox(w_B, 0) && b.R_WB.isApprox(R, 0));
  // the yaw rate 0.5 rad/s about z at 0.17 m to the left slows the point: -0.085 m/s along x_B
  EXPECT_NEAR((R.transpose() * (b.v_W - s.v_W)).x(), -0.5 * offset, 1e-12);
  // its patch is the offset centre's: same deflection, the point moved by r
  const Patch k0 = find_contact(s, nullptr, 0.8, kR0, kWidth, ContactMethod::SinglePoint);
  const Patch k1 = find_contact(b, nullptr, 0.8, kR0, kWidth, ContactMethod::SinglePoint);
  ASSERT_TRUE(k0.in_contact && k1.in_contact);
  EXPECT_NEAR(k1.deflection, k0.deflection, 1e-12);
  EXPECT_TRUE(k1.p_W.isApprox(k0.p_W + r_W, 1e-12));
  EXPECT_TRUE(offset_along_spin_axis(s, 0).p_W == s.p_W);
}

}  // namespace
}  // namespace motive::plugins::tire_common
