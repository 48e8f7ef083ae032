// Suspension SemiTrailingArm: Chrono's generic and VW microbus files build,
// assemble and step; the wheel turns about the arm's pivot axis, so its
// centre, camber and toe over travel follow from that axis by hand
// (Rodrigues' rotation; for the microbus's horizontal axis in closed form);
// the wheel load balances the spring through the motion ratio; the right
// side mirrors the left; bad hardpoints are config errors naming file and
// key.
#include <gtest/gtest.h>

#include <cmath>

#include "independent_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

// The wheel on an arm turning about the axis inner -> outer.
struct PivotAxis {
  Vec3 outer, inner, wheel_centre, spring_chassis, spring_arm;
  static PivotAxis read(const ConfigValue& n) {
    using test::vec3;
    return {vec3(n, "Trailing Arm", "Location Chassis Outer"), vec3(n, "Trailing Arm", "Location Chassis Inner"),
            vec3(n, "Spindle", "COM"), vec3(n, "Spring", "Location Chassis"), vec3(n, "Spring", "Location Arm")};
  }
  Vec3 axis() const { return (outer - inner).normalized(); }
  Mat3 R(double angle) const { return Mat3(Eigen::AngleAxisd(angle, axis())); }
  Vec3 turned(const Vec3& p, double angle) const { return inner + R(angle) * (p - inner); }
  // the arm angle that lifts the wheel centre by `travel`: z(phi) = z0 +
  // a sin(phi) + b (1 - cos(phi)) with a = (n x v)_z, b = -(v - n (n.v))_z,
  // solved by Newton from 0
  double angle(double travel) const {
    const Vec3 n = axis(), v = wheel_centre - inner;
    const double a = n.cross(v).z(), b = -(v - n * n.dot(v)).z();
    double phi = 0;
    for (int i = 0; i < 50; ++i) {
      const double f = a * std::sin(phi) + b * (1 - std::cos(phi)) - travel;
      if (std::abs(f) < 1e-15) break;
      phi -= f / (a * std::cos(phi) + b * std::sin(phi));
    }
    return phi;
  }
  double spring_length(double travel) const { return (turned(spring_arm, angle(travel)) - spring_chassis).norm(); }
  double motion_ratio(double travel) const {
    const double e = 1e-5;
    return (spring_length(travel + e) - spring_length(travel - e)) / (2 * e);
  }
};

void check_wheel_travel(const LoadedConfig& config, const Vec3& spin_axis0) {
  test::Rig rig;
  rig.build(config, test::staircase());
  if (::testing::Test::HasFatalFailure()) return;
  const PivotAxis ref = PivotAxis::read(config.value());
  const ConfigValue& spring = *config.value().find("Spring");
  std::vector<double> camber, toe;
  test::run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const BodyKinematics& s = rig.spindle(Side::Left);
    const double travel = s.p_W.z() - ref.wheel_centre.z();
    EXPECT_NEAR(travel, level, 1e-9);
    const double phi = ref.angle(travel);
    EXPECT_LT((s.p_W - ref.turned(ref.wheel_centre, phi)).norm(), 1e-7) << s.p_W.transpose();
    const Vec3 axis = s.R_WB.col(1), axis_ref = ref.R(phi) * spin_axis0;
    EXPECT_NEAR(test::camber_left(axis), test::camber_left(axis_ref), 1e-7);
    EXPECT_NEAR(test::toe_left(axis), test::toe_left(axis_ref), 1e-7);
    camber.push_back(test::camber_left(axis));
    toe.push_back(test::toe_left(axis));
    const double expected = test::spring_tension(spring, ref.spring_length(travel)) * ref.motion_ratio(travel);
    EXPECT_NEAR(rig.system.reaction(rig.plane[0]).force_W.z(), expected, 1e-3 * std::abs(expected) + 1.0);
  });
  ASSERT_EQ(camber.size(), test::travel_levels().size());
  EXPECT_GT(std::abs(camber[1] - camber[4]), 1e-3);
}

class SemiTrailingArmCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

constexpr const char* kFiles[] = {"generic/suspension/SemiTrailingArm.json", "VW_microbus/json/van_SemiTrailingArm.json"};

TEST_F(SemiTrailingArmCorpus, EveryFileBuildsAssemblesAndSteps) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    const BuildSummary b = test::check_builds_and_steps(config);
    if (HasFatalFailure()) return;
    EXPECT_EQ(b.bodies, 4);  // spindle, arm, per side
    EXPECT_EQ(b.shafts, 2);
    EXPECT_EQ(b.joints, 6);  // arm pivot, spindle revolute, axle coupling
    EXPECT_EQ(b.forces, 4);  // spring, shock
  }
}

TEST_F(SemiTrailingArmCorpus, CamberAndToeFollowThePivotAxis) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    check_wheel_travel(LoadedConfig(test::corpus_dir(), file), Vec3::UnitY());
  }
}

// Chrono's generic file folds under a car's corner load (issue 16,
// docs/corpus_drive.md): its spring (free length 0.356 m, 0.4 m at design,
// so in tension there: unloaded, the wheel rises 0.13 m) acts at about 0.35
// of the wheel's lever, and by hand (the spring's tension times the motion
// ratio along the arm's turn) the upward wheel load that holds the arm rises
// with travel to a peak of 3.79 kN (0.34 m up) and then falls: a corner carrying
// more, as Vehicle_SemiTrailingArm's rear (4.9 kN of its chassis alone) does,
// has no equilibrium near design.  The rig's post load (positive pushing the
// wheel up, as the ground does) follows the hand curve through and past the
// peak.
TEST_F(SemiTrailingArmCorpus, TheGenericArmCarriesAtMost3790NThenFolds) {
  const LoadedConfig config(test::corpus_dir(), "generic/suspension/SemiTrailingArm.json");
  const PivotAxis ref = PivotAxis::read(config.value());
  const ConfigValue& spring = *config.value().find("Spring");
  const auto hand = [&](double travel) {
    return test::spring_tension(spring, ref.spring_length(travel)) * ref.motion_ratio(travel);
  };
  // the peak by hand, on a fine grid of upward travel
  double peak = 0, at = 0;
  for (double z = 0; z <= 0.4; z += 1e-4)
    if (hand(z) > peak) peak = hand(z), at = z;
  EXPECT_NEAR(peak, 3790, 10);
  EXPECT_NEAR(hand(0), -4824, 5);  // 15.4 kN of tension through the lever: the post holds the wheel down
  EXPECT_GT(at, 0.2);
  // holds at rising travel up to and past the peak (the shock is still at
  // each hold's end)
  const std::vector<double> levels = {0.1, 0.2, at, at + 0.04, at + 0.08};
  std::vector<std::pair<double, double>> pts = {{0, 0}};
  double t = 0;
  for (double z : levels) pts.push_back({t += 0.3, z}), pts.push_back({t += 0.3, z});
  test::Rig rig;
  rig.build(config, TimeFunction::table(Table1D(pts)));
  if (HasFatalFailure()) return;
  std::vector<double> load;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    while (rig.system.time() < 0.6 * (k + 1) - 1e-9) rig.system.step(test::kRigStep);
    const double travel = rig.spindle(Side::Left).p_W.z() - ref.wheel_centre.z();
    EXPECT_NEAR(travel, levels[k], 1e-9);
    const double measured = rig.system.reaction(rig.plane[0]).force_W.z(), expected = hand(travel);
    EXPECT_NEAR(measured, expected, 1e-3 * std::abs(expected) + 1.0) << "travel " << travel;
    load.push_back(measured);
    std::printf("generic semi-trailing arm, wheel %.3f m up: post load %.0f N (by hand %.0f N)\n", travel, measured,
                expected);
  }
  // rising to the peak, falling past it
  EXPECT_LT(load[0], load[1]);
  EXPECT_LT(load[1], load[2]);
  EXPECT_LT(load[4], load[3]);
  EXPECT_LT(load[3], load[2]);
  EXPECT_NEAR(load[2], peak, 1e-3 * peak);
}

// The microbus's pivot axis n lies in the ground plane (both pivots at
// z = 0), so a turn phi about it lifts the wheel centre by d sin(phi), d =
// (n x (c - inner))_z, and tilts the spin axis y to
// (1 - cos phi) n_y n + cos phi y + sin phi n_x z: the camber is
// -asin(n_x travel / d) and the toe atan2((1 - cos phi) n_x n_y,
// cos phi + (1 - cos phi) n_y^2).
TEST_F(SemiTrailingArmCorpus, MicrobusCamberAndToeInClosedForm) {
  const LoadedConfig config(test::corpus_dir(), "VW_microbus/json/van_SemiTrailingArm.json");
  test::Rig rig;
  rig.build(config, test::staircase());
  if (HasFatalFailure()) return;
  // from the file: outer [0.5, 0.4, 0], inner [0.4, 0.2, 0], wheel centre [0, 0.7275, 0]
  const double nx = 0.1 / std::sqrt(0.05), ny = 0.2 / std::sqrt(0.05);
  const double d = nx * 0.5275 - ny * -0.4;
  test::run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const Vec3 axis = rig.spindle(Side::Left).R_WB.col(1);
    const double travel = rig.spindle(Side::Left).p_W.z();
    const double phi = std::asin(travel / d), c = std::cos(phi);
    EXPECT_NEAR(test::camber_left(axis), -std::asin(nx * travel / d), 1e-7);
    EXPECT_NEAR(test::toe_left(axis), std::atan2((1 - c) * nx * ny, c + (1 - c) * ny * ny), 1e-7);
    if (level != 0) EXPECT_GT(std::abs(test::camber_left(axis)), 0.01);
  });
}

TEST_F(SemiTrailingArmCorpus, RightSideMirrorsLeft) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    test::check_left_right_agree(LoadedConfig(test::corpus_dir(), file));
  }
}

// Chrono's generic file with camber, toe and a skewed, tilted pivot axis.
const std::string kInline = R"json({
  "Name": "STA",
  "Type": "Suspension",
  "Template": "SemiTrailingArm",
  "Camber Angle (deg)": -1.2,
  "Toe Angle (deg)": 0.3,
  "Spindle": { "Mass": 1.0, "COM": WHEEL_CENTRE, "Inertia": [0.0005, 0.0005, 0.0005], "Radius": 0.15, "Width": 0.06 },
  "Trailing Arm": { "Mass": 2.0, "COM": [0.3, 0.8, 0.0], "Inertia": [0.006, 0.002, 0.007], "Radius": 0.02,
                    "Location Chassis Outer": [0.5, 0.9, 0.0],
                    "Location Chassis Inner": INNER,
                    "Location Spindle": [0.0, 0.9, 0.0] },
  "Spring": { "Location Chassis": [0.3, 0.8, 0.4], "Location Arm": [0.3, 0.8, 0.0],
              "Spring Coefficient": 350000.0, "Free Length": 0.356 },
  "Shock": { "Location Chassis": [0.3, 0.8, 0.5], "Location Arm": [0.3, 0.8, 0.0], "Damping Coefficient": 20000.0 },
  "Axle": { "Inertia": 0.4 }
})json";

std::string inline_config(const std::string& inner = "[0.42, 0.6, -0.05]",
                          const std::string& wheel_centre = "[0.0, 1.1, 0.0]") {
  return test::replaced(test::replaced(kInline, "INNER", inner), "WHEEL_CENTRE", wheel_centre);
}

TEST(SemiTrailingArm, CamberAndToeTurnTheSpindleAndFollowTheAxis) {
  TempFolder dir;
  dir.write("sta.json", inline_config());
  const LoadedConfig config(dir.path(), "sta.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  constexpr double kDeg = 3.14159265358979323846 / 180;
  const Vec3 left = rig.spindle(Side::Left).R_WB.col(1);
  EXPECT_NEAR(test::camber_left(left), -1.2 * kDeg, 1e-12);
  EXPECT_NEAR(test::toe_left(left), 0.3 * kDeg, 1e-12);
  check_wheel_travel(config, test::design_spin_axis(-1.2, 0.3));
  test::check_left_right_agree(config);
}

// The arm is the spindle's carrier (no upright) and the anti-roll bar's body.
TEST(SemiTrailingArm, TheArmCarriesTheSpindle) {
  TempFolder dir;
  dir.write("sta.json", inline_config());
  const LoadedConfig config(dir.path(), "sta.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  const BodyId arm = *rig.system.find_body("STA_arm_L");
  EXPECT_EQ(rig.suspension().upright(Side::Left), arm);
  EXPECT_EQ(rig.suspension().antiroll_body(Side::Left), arm);
  // the arm's axes: x from the inner to the outer pivot
  const Vec3 x = rig.system.body(arm).R_WB.col(0);
  EXPECT_LT((x - Vec3(0.08, 0.3, 0.05).normalized()).norm(), 1e-12);
  EXPECT_NEAR(rig.system.body_mass(arm), 2.0, 0);
}

TEST(SemiTrailingArm, CoincidentPivotsNameFileAndKey) {
  const std::string m = test::refusal("bad_sta.json", inline_config("[0.5, 0.9, 0.0]"));
  EXPECT_EQ(m.rfind("bad_sta.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Trailing Arm/Location Chassis Inner: coincides with /Trailing Arm/Location Chassis Outer"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension SemiTrailingArm]"), std::string::npos) << m;
}

TEST(SemiTrailingArm, WheelCentreOnThePivotAxisIsRefused) {
  // on the line through the outer pivot [0.5, 0.9, 0] and the inner [0.42, 0.6, -0.05]
  const std::string m = test::refusal("bad_sta.json", inline_config("[0.42, 0.6, -0.05]", "[0.58, 1.2, 0.05]"));
  EXPECT_NE(m.find("/Spindle/COM: lies on the line"), std::string::npos) << m;
}

TEST(SemiTrailingArm, CollinearArmPointsAreRefused) {
  // the spindle point [0, 0.9, 0] on the line through the two pivots
  const std::string m = test::refusal("bad_sta.json", inline_config("[0.25, 0.9, 0.0]"));
  EXPECT_NE(m.find("/Trailing Arm/Location Spindle: lies on the line"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
