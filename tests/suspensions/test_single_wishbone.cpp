// Suspension SingleWishbone: Chrono's Gator file builds, assembles and
// steps; the wheel swings with the arm about its chassis axis (R's x) and
// steers about the arm's vertical axis at the upright joint, so camber and
// toe over travel follow from the arm angle a and the steer angle d the
// tierod leaves: spin axis Rx(a) Rz(d) y, camber -asin(cos d sin a); the
// wheel load balances the coil-over through the motion ratio; the right
// side mirrors the left; bad input is a config error naming file and key.
#include <gtest/gtest.h>

#include <cmath>

#include "independent_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

struct SwingArm {
  Vec3 pivot, joint, tierod_inner, tierod_outer, wheel_centre, shock_chassis, shock_arm;
  static SwingArm read(const ConfigValue& n) {
    using test::vec3;
    return {vec3(n, "Control Arm", "Location Chassis"), vec3(n, "Control Arm", "Location Upright"),
            vec3(n, "Tierod", "Location Chassis"),      vec3(n, "Tierod", "Location Upright"),
            vec3(n, "Spindle", "COM"),                  vec3(n, "Shock", "Location Chassis"),
            vec3(n, "Shock", "Location Arm")};
  }
  static Mat3 Rx(double a) { return Mat3(Eigen::AngleAxisd(a, Vec3::UnitX())); }
  static Mat3 Rz(double d) { return Mat3(Eigen::AngleAxisd(d, Vec3::UnitZ())); }
  Vec3 on_arm(const Vec3& p, double a) const { return pivot + Rx(a) * (p - pivot); }
  Vec3 on_upright(const Vec3& p, double a, double d) const { return on_arm(joint + Rz(d) * (p - joint), a); }
  // (a, d) for a wheel travel: the tierod at its length, the wheel centre
  // at the height (Newton, numerical Jacobian)
  Eigen::Vector2d angles(double travel) const {
    const double tie = (tierod_outer - tierod_inner).norm();
    const auto f = [&](const Eigen::Vector2d& x) {
      return Eigen::Vector2d((on_upright(tierod_outer, x[0], x[1]) - tierod_inner).norm() - tie,
                             on_upright(wheel_centre, x[0], x[1]).z() - wheel_centre.z() - travel);
    };
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    for (int it = 0; it < 50 && f(x).norm() > 1e-15; ++it) {
      Eigen::Matrix2d J;
      for (int j = 0; j < 2; ++j) {
        Eigen::Vector2d dx = Eigen::Vector2d::Zero();
        dx[j] = 1e-7;
        J.col(j) = (f(x + dx) - f(x - dx)) / 2e-7;
      }
      x -= J.lu().solve(f(x));
    }
    EXPECT_LT(f(x).norm(), 1e-12);
    return x;
  }
  double shock_length(double travel) const { return (on_arm(shock_arm, angles(travel)[0]) - shock_chassis).norm(); }
  double motion_ratio(double travel) const {
    const double e = 1e-5;
    return (shock_length(travel + e) - shock_length(travel - e)) / (2 * e);
  }
};

void check_wheel_travel(const LoadedConfig& config) {
  test::Rig rig;
  rig.build(config, test::staircase());
  if (::testing::Test::HasFatalFailure()) return;
  const SwingArm g = SwingArm::read(config.value());
  const ConfigValue& shock = *config.value().find("Shock");
  std::vector<double> camber;
  test::run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const BodyKinematics& s = rig.spindle(Side::Left);
    const double travel = s.p_W.z() - g.wheel_centre.z();
    EXPECT_NEAR(travel, level, 1e-9);
    const Eigen::Vector2d x = g.angles(travel);
    EXPECT_LT((s.p_W - g.on_upright(g.wheel_centre, x[0], x[1])).norm(), 1e-6) << s.p_W.transpose();
    const Vec3 axis = s.R_WB.col(1);
    const double a = x[0], d = x[1];
    EXPECT_NEAR(test::camber_left(axis), -std::asin(std::cos(d) * std::sin(a)), 1e-6);
    EXPECT_NEAR(test::toe_left(axis), std::atan2(-std::sin(d), std::cos(d) * std::cos(a)), 1e-6);
    camber.push_back(test::camber_left(axis));
    const double expected = test::spring_tension(shock, g.shock_length(travel)) * g.motion_ratio(travel);
    EXPECT_NEAR(rig.system.reaction(rig.plane[0]).force_W.z(), expected, 1e-3 * std::abs(expected) + 1.0);
  });
  // a swing arm's camber changes about as fast as the arm turns: visibly
  ASSERT_EQ(camber.size(), test::travel_levels().size());
  EXPECT_GT(std::abs(camber[1] - camber[4]), 0.05);
}

class SingleWishboneCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

constexpr const char* kGator = "gator/json/Gator_SingleWishboneFront.json";

TEST_F(SingleWishboneCorpus, GatorBuildsAssemblesAndSteps) {
  const LoadedConfig config(test::corpus_dir(), kGator);
  ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  const BuildSummary b = test::check_builds_and_steps(config);
  if (HasFatalFailure()) return;
  EXPECT_EQ(b.bodies, 6);   // spindle, upright, arm, per side
  EXPECT_EQ(b.shafts, 2);
  EXPECT_EQ(b.joints, 10);  // spindle revolute, axle coupling, arm pivot, steering revolute, tierod
  EXPECT_EQ(b.forces, 2);   // the coil-over
}

TEST_F(SingleWishboneCorpus, GatorCamberAndToeFollowTheArm) { check_wheel_travel(LoadedConfig(test::corpus_dir(), kGator)); }

TEST_F(SingleWishboneCorpus, GatorRightSideMirrorsLeft) {
  test::check_left_right_agree(LoadedConfig(test::corpus_dir(), kGator));
}

// The Gator's file with a skewed tierod (bump steer) and the keys the
// refusals break.
const std::string kInline = R"json({
  "Name": "SW",
  "Type": "Suspension",
  "Template": "SingleWishbone",
  "Vehicle-Frame Inertia": false,
  "Spindle": { "Mass": 3.0, "COM": [0, 0.56, -0.02], "Inertia": [0.001, 0.0018, 0.001], "Radius": 0.06, "Width": 0.025 },
  "Upright": { "Mass": 1.5, "COM": [0, 0.5, -0.02], "Moments of Inertia": [0.0138, 0.0146, 0.00283],
               "Products of Inertia": [0, 0, 0], "Radius": 0.01 },
  "Control Arm": { "Mass": 4.0, "COM": [0, 0.21, -0.01], "Moments of Inertia": [0.03, 0.03, 0.06276],
                   "Products of Inertia": [0.001, 0.002, 0.003], "Radius": 0.03,
                   "Location Chassis": [0, 0.06, 0], "Location Upright": ARM_UPRIGHT },
  "Tierod": { "Location Chassis": [-0.05, 0.21, 0.12], "Location Upright": TIEROD_OUTER },
  "Shock": { "Location Chassis": [0, 0.28, 0.34], "Location Arm": [0, 0.39, -0.015],
             "Spring Coefficient": 300000.0, "Damping Coefficient": 20000.0, "Free Length": 0.3717 },
  "Axle": { "Inertia": 0.4 }
})json";

std::string inline_config(const std::string& arm_upright = "[0, 0.48, -0.02]",
                          const std::string& tierod_outer = "[-0.05, 0.48, 0.08]") {
  return test::replaced(test::replaced(kInline, "ARM_UPRIGHT", arm_upright), "TIEROD_OUTER", tierod_outer);
}

TEST(SingleWishbone, BumpSteerFollowsTheTierod) {
  TempFolder dir;
  dir.write("sw.json", inline_config());
  const LoadedConfig config(dir.path(), "sw.json");
  check_wheel_travel(config);
  test::check_left_right_agree(config);
}

// The arm's axes and inertia: y along the arm, the right arm the mirror
// image of the left, products of inertia included.
TEST(SingleWishbone, ArmAxesAndMirroredInertia) {
  TempFolder dir;
  dir.write("sw.json", inline_config());
  const LoadedConfig config(dir.path(), "sw.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  const System& sys = rig.system;
  const BodyId left = *sys.find_body("SW_arm_L"), right = *sys.find_body("SW_arm_R");
  EXPECT_EQ(rig.suspension().antiroll_body(Side::Left), left);
  EXPECT_LT((sys.body(left).R_WB.col(1) - Vec3(0, 0.42, -0.02).normalized()).norm(), 1e-12);
  Mat3 J;
  J << 0.03, 0.001, 0.002, 0.001, 0.03, 0.003, 0.002, 0.003, 0.06276;
  EXPECT_LT((sys.body_inertia(left) - J).norm(), 1e-15);
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();
  const auto world = [&](BodyId b) { return Mat3(sys.body(b).R_WB * sys.body_inertia(b) * sys.body(b).R_WB.transpose()); };
  EXPECT_LT((world(right) - M * world(left) * M).norm(), 1e-14);
}

TEST(SingleWishbone, VerticalArmIsRefused) {
  const std::string m = test::refusal("bad_sw.json", inline_config("[0, 0.06, -0.3]"));
  EXPECT_EQ(m.rfind("bad_sw.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Control Arm/Location Upright: the control arm (chassis joint to upright joint) must not be vertical"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension SingleWishbone]"), std::string::npos) << m;
}

TEST(SingleWishbone, TierodOnTheSteeringAxisIsRefused) {
  const std::string m = test::refusal("bad_sw.json", inline_config("[0, 0.48, -0.02]", "[0, 0.48, 0.1]"));
  EXPECT_NE(m.find("/Tierod/Location Upright: lies on the steering axis"), std::string::npos) << m;
}

TEST(SingleWishbone, ShockWithoutLawIsRefused) {
  std::string text = inline_config();
  text = test::replaced(text, "\"Spring Coefficient\": 300000.0, \"Damping Coefficient\": 20000.0, ", "");
  const std::string m = test::refusal("bad_sw.json", text);
  EXPECT_NE(m.find("/Shock: expected a spring or damping law"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
