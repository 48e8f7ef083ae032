// The Pac02Tire plugin through the registry, on a wheel in a System, built
// from Motive's HMMWV config (configs/vehicles/hmmwv/HMMWV_Pac02Tire.yaml and
// its .tir): it carries the static load at the deflection of the file's
// spring (VERTICAL_STIFFNESS LCZ), a wheel spun on the spot is braked by its
// Fx, a wheel sliding sideways is held back by its Fy (the sign convention),
// its slip states save and restore, and a wheel on the right of the vehicle
// (y < 0 in the vehicle frame) gives the mirror image of the same wheel on
// the left, the file's TYRESIDE (MF-Tyre's convention).
#include "tire_rig_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace motive {
namespace {

namespace fs = std::filesystem;

class Pac02TirePlugin : public tire_rig::TirePluginRig {
 protected:
  void SetUp() override {
    load_tire(fs::path(MOTIVE_SOURCE_DIR) / "configs", "vehicles/hmmwv/HMMWV_Pac02Tire.yaml");
  }
};

TEST_F(Pac02TirePlugin, CarriesTheStaticLoadAtItsDeflection) {
  EXPECT_STREQ(tire_->category(), "Tire");
  EXPECT_EQ(tire_->num_states(), 3);  // the two slips, the vehicle step
  EXPECT_DOUBLE_EQ(tire().unloaded_radius(), 0.4699);
  // VERTICAL_STIFFNESS 1e6 N/m times LCZ 0.4419 carries carrier and wheel
  // (the sled's weight goes into its joint).  The file's damping is light
  // (500 N s/m, 2 % of critical here), so the wheel, started 1 mm off, still
  // rings: its mean height over whole periods is the static one.
  const double dz = (400 + 37.6) * 9.81 / (1e6 * 0.4419);
  build_sled_rig(0.4699 - dz + 0.001, 400, 0);
  run(1.0, 1e-3);
  double sum = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    run(1e-3, 1e-3);
    sum += system_.body(wheel_).p_W.z();
  }
  EXPECT_NEAR(sum / n, 0.4699 - dz, 0.01 * dz);
  EXPECT_TRUE(tire().report().in_contact);
}

TEST_F(Pac02TirePlugin, SpinOnTheSpotIsBrakedByTheTire) { expect_spin_on_the_spot_braked(0.455); }

TEST_F(Pac02TirePlugin, SidewaysSlideIsHeldBackByFy) { expect_sideways_slide_held_back(0.46); }

// One free wheel body (no joints, never stepped) at lateral position y_W,
// rolling at 10 m/s with lateral speed vy, camber gamma and spin
// spin_ratio vx / r_e, attached with the vehicle frame X_WV: the tire's slip
// states settle on the steady state of these kinematics, whose forces the
// report gives.  A fresh plugin instance and System each.
class SteadyWheel : public Pac02TirePlugin {
 public:
  void TestBody() override {}
  TireSubsystem::Report run(double y_W, double vy, double gamma, double spin_ratio,
                            const Eigen::Isometry3d& X_WV = Eigen::Isometry3d::Identity()) {
    SetUp();
    const double r0 = 0.4699, dz = 0.02, vx = 10;
    BodySpec wheel;
    wheel.name = "wheel";
    wheel.mass = 37.6;
    wheel.inertia_B = Vec3(3.84, 6.69, 3.84).asDiagonal();
    wheel.position_W = Vec3(0, y_W, (r0 - dz) * std::cos(gamma));
    wheel.orientation_WB = Quat(Eigen::AngleAxisd(gamma, Vec3::UnitX()));
    wheel.velocity_W = Vec3(vx, vy, 0);
    wheel.angular_velocity_B = Vec3(0, spin_ratio * vx / (r0 - dz / 3), 0);
    const BodyId b = system_.add_body(wheel);
    BuildContext ctx{system_};
    ctx.attach_to = b;
    ctx.X_WV = X_WV;
    EXPECT_TRUE(tire_->initialize(ctx).ok);
    system_.finalize();
    hold(3.0, 1e-3);
    return tire().report();
  }
};

TireSubsystem::Report steady(double y_W, double vy, double gamma, double spin_ratio,
                             const Eigen::Isometry3d& X_WV = Eigen::Isometry3d::Identity()) {
  SteadyWheel w;
  return w.run(y_W, vy, gamma, spin_ratio, X_WV);
}

TEST(Pac02TireSide, RightWheelIsTheMirrorImageOfTheLeftOne) {
  const TireSubsystem::Report left = steady(0.9, 0.3, 0.03, 1.02);
  const TireSubsystem::Report right = steady(-0.9, -0.3, -0.03, 1.02);
  ASSERT_TRUE(left.in_contact && right.in_contact);
  const double Fz = left.force_K.z();
  EXPECT_GT(Fz, 5000);
  EXPECT_NEAR(right.force_K.z(), Fz, 1e-9 * Fz);
  EXPECT_NEAR(right.force_K.x(), left.force_K.x(), 1e-6 * Fz);
  EXPECT_NEAR(right.force_K.y(), -left.force_K.y(), 1e-6 * Fz);
  EXPECT_NEAR(right.moment_K.x(), -left.moment_K.x(), 1e-6 * Fz);
  EXPECT_NEAR(right.moment_K.z(), -left.moment_K.z(), 1e-6 * Fz);
  EXPECT_NEAR(right.moment_K.y(), left.moment_K.y(), 1e-6 * Fz);
  EXPECT_NEAR(right.slip_angle, -left.slip_angle, 1e-9);
  EXPECT_NEAR(right.camber, -left.camber, 1e-9);
  EXPECT_GT(std::fabs(left.force_K.y()), 1000);
  // not what the measured (left) data give at the right wheel's slips: the
  // HMMWV file is asymmetric, so the mirroring is what makes them equal
  const TireSubsystem::Report unmirrored = steady(0.9, -0.3, -0.03, 1.02);
  EXPECT_GT(std::fabs(unmirrored.force_K.y() - right.force_K.y()), 50);
}

TEST(Pac02TireSide, OnTheCentreLineTheDataAreUsedAsMeasured) {
  const TireSubsystem::Report centre = steady(0.0, -0.3, -0.03, 1.0);
  const TireSubsystem::Report left = steady(0.9, -0.3, -0.03, 1.0);
  EXPECT_NEAR(centre.force_K.y(), left.force_K.y(), 1e-6 * left.force_K.z());
  EXPECT_NEAR(centre.moment_K.z(), left.moment_K.z(), 1e-6 * left.force_K.z());
}

TEST(Pac02TireSide, SideIsTakenInTheVehicleFrame) {
  // a vehicle turned by 180 degrees about z: world y < 0 is its left
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  X_WV.linear() = Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix();
  const TireSubsystem::Report turned = steady(-0.9, 0.3, 0.03, 1.0, X_WV);
  const TireSubsystem::Report left = steady(0.9, 0.3, 0.03, 1.0);
  const TireSubsystem::Report right = steady(-0.9, 0.3, 0.03, 1.0);
  EXPECT_NEAR(turned.force_K.y(), left.force_K.y(), 1e-6 * left.force_K.z());
  EXPECT_GT(std::fabs(turned.force_K.y() - right.force_K.y()), 50);
}

}  // namespace
}  // namespace motive
