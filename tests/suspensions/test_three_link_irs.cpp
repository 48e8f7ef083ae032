// Suspension ThreeLinkIRS: Chrono's generic, HMMWV and Polaris files build,
// assemble and step; wheel travel follows an independent solution of the
// arm's rotation about its chassis joint with the two links at their
// lengths, camber and toe included; the wheel load balances the spring
// through the motion ratio; the right side mirrors the left; bad input is a
// config error naming file and key.
#include <gtest/gtest.h>

#include <cmath>

#include "independent_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

struct ThreeLinkGeometry {
  Vec3 arm_chassis, upper_chassis, upper_arm, lower_chassis, lower_arm, wheel_centre, spring_chassis, spring_arm;
  static ThreeLinkGeometry read(const ConfigValue& n) {
    using test::vec3;
    return {vec3(n, "Trailing Arm", "Location Chassis"), vec3(n, "Upper Link", "Location Chassis"),
            vec3(n, "Upper Link", "Location Arm"),       vec3(n, "Lower Link", "Location Chassis"),
            vec3(n, "Lower Link", "Location Arm"),       vec3(n, "Spindle", "COM"),
            vec3(n, "Spring", "Location Chassis"),       vec3(n, "Spring", "Location Arm")};
  }
  // the arm turns about its chassis joint (no translation), each link keeps
  // its length, the wheel centre is at the requested height
  test::Displacement arm(double travel) const {
    const double lu = (upper_arm - upper_chassis).norm(), ll = (lower_arm - lower_chassis).norm();
    return test::solve_pose(
        arm_chassis,
        [&](const test::Displacement& d) {
          Eigen::Matrix<double, 6, 1> r;
          r.head<3>() = d.t;
          r[3] = (d.point(upper_arm) - upper_chassis).norm() - lu;
          r[4] = (d.point(lower_arm) - lower_chassis).norm() - ll;
          r[5] = d.point(wheel_centre).z() - wheel_centre.z() - travel;
          return r;
        },
        "three-link arm at travel " + std::to_string(travel));
  }
  double spring_length(double travel) const { return (arm(travel).point(spring_arm) - spring_chassis).norm(); }
  double motion_ratio(double travel) const {
    const double e = 1e-5;
    return (spring_length(travel + e) - spring_length(travel - e)) / (2 * e);
  }
};

void check_wheel_travel(const LoadedConfig& config, const Vec3& spin_axis0) {
  test::Rig rig;
  rig.build(config, test::staircase());
  if (::testing::Test::HasFatalFailure()) return;
  const ThreeLinkGeometry g = ThreeLinkGeometry::read(config.value());
  const System& sys = rig.system;
  const BodyId arm = rig.suspension().upright(Side::Left);
  const test::BodyPoint upper(sys, arm, g.upper_arm), joint(sys, arm, g.arm_chassis);
  const ConfigValue& spring = *config.value().find("Spring");
  std::vector<double> camber, toe;
  test::run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const BodyKinematics& s = rig.spindle(Side::Left);
    const double travel = s.p_W.z() - g.wheel_centre.z();
    EXPECT_NEAR(travel, level, 1e-9);
    const test::Displacement ref = g.arm(travel);
    EXPECT_LT((s.p_W - ref.point(g.wheel_centre)).norm(), 1e-6) << s.p_W.transpose();
    EXPECT_LT((joint.now(sys) - g.arm_chassis).norm(), 1e-8);
    EXPECT_LT((upper.now(sys) - ref.point(g.upper_arm)).norm(), 1e-6);
    const Vec3 axis = s.R_WB.col(1), axis_ref = ref.vector(spin_axis0);
    EXPECT_NEAR(test::camber_left(axis), test::camber_left(axis_ref), 1e-6);
    EXPECT_NEAR(test::toe_left(axis), test::toe_left(axis_ref), 1e-6);
    camber.push_back(test::camber_left(axis));
    toe.push_back(test::toe_left(axis));
    const double expected = test::spring_tension(spring, g.spring_length(travel)) * g.motion_ratio(travel);
    EXPECT_NEAR(sys.reaction(rig.plane[0]).force_W.z(), expected, 1e-3 * std::abs(expected) + 1.0);
  });
  ASSERT_EQ(camber.size(), test::travel_levels().size());
  EXPECT_GT(std::abs(camber[1] - camber[4]) + std::abs(toe[1] - toe[4]), 1e-3);
}

class ThreeLinkIRSCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

constexpr const char* kFiles[] = {"generic/suspension/ThreeLinkIRS.json", "hmmwv/suspension/HMMWV_ThreeLinkIRS.json",
                                  "Polaris/Polaris_Rear_TrailingArm.json"};

TEST_F(ThreeLinkIRSCorpus, EveryFileBuildsAssemblesAndSteps) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    const BuildSummary b = test::check_builds_and_steps(config);
    if (HasFatalFailure()) return;
    EXPECT_EQ(b.bodies, 8);   // spindle, arm, upper link, lower link, per side
    EXPECT_EQ(b.shafts, 2);
    EXPECT_EQ(b.joints, 14);  // arm spherical, spindle revolute, axle coupling, 2 x (universal, spherical)
    EXPECT_EQ(b.forces, 4);
  }
}

TEST_F(ThreeLinkIRSCorpus, WheelTravelFollowsTheLinkGeometry) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    check_wheel_travel(LoadedConfig(test::corpus_dir(), file), Vec3::UnitY());
  }
}

TEST_F(ThreeLinkIRSCorpus, RightSideMirrorsLeft) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    test::check_left_right_agree(LoadedConfig(test::corpus_dir(), file));
  }
}

// Chrono's generic file with camber, toe and a keyed hole for the refusals.
const std::string kInline = R"json({
  "Name": "TL",
  "Type": "Suspension",
  "Template": "ThreeLinkIRS",
  "Camber Angle (deg)": -1.0,
  "Toe Angle (deg)": 0.25,
  "Spindle": { "Mass": 1.0, "COM": [0.0, 1.1, 0.0], "Inertia": [0.0005, 0.0005, 0.0005], "Radius": 0.15, "Width": 0.06 },
  "Trailing Arm": { "Mass": 3.0, "COM": [0.35, 0.9, 0.0], "Inertia": [0.002, 0.02, 0.02], "Radius": 0.02,
                    "Location Chassis": [0.7, 0.9, 0.0], "Location Spindle": [0.0, 0.9, 0.0] BUSHING },
  "Upper Link": { "Mass": 1.0, "COM": [-0.1, 0.55, 0.25], "Inertia": [0.002, 0.02, 0.02], "Radius": 0.01,
                  "Location Chassis": [-0.1, 0.2, 0.4], "Location Arm": UPPER_ARM,
                  "Universal Joint Axis": UPPER_AXIS },
  "Lower Link": { "Mass": 1.0, "COM": [-0.1, 0.55, 0.15], "Inertia": [0.002, 0.02, 0.02], "Radius": 0.01,
                  "Location Chassis": [-0.1, 0.2, 0.3], "Location Arm": [-0.1, 0.9, 0.0],
                  "Universal Joint Axis": [1, 0, 0] },
  "Spring": { "Location Chassis": [0.3, 0.9, 0.4], "Location Arm": [0.3, 0.9, 0.0],
              "Spring Coefficient": 100000.0, "Free Length": 0.4 },
  "Shock": { "Location Chassis": [0.3, 0.9, 0.5], "Location Arm": [0.3, 0.9, 0.0], "Damping Coefficient": 5000.0 },
  "Axle": { "Inertia": 0.4 }
})json";

std::string inline_config(const std::string& upper_arm = "[-0.1, 0.9, 0.1]", const std::string& upper_axis = "[1, 0, 0]",
                          const std::string& bushing = "") {
  return test::replaced(
      test::replaced(test::replaced(kInline, "UPPER_ARM", upper_arm), "UPPER_AXIS", upper_axis), " BUSHING", bushing);
}

TEST(ThreeLinkIRS, CamberAndToeTurnTheSpindleAndFollowTheLinks) {
  TempFolder dir;
  dir.write("tl.json", inline_config());
  const LoadedConfig config(dir.path(), "tl.json");
  check_wheel_travel(config, test::design_spin_axis(-1.0, 0.25));
  test::check_left_right_agree(config);
}

// A bushing at the arm's chassis joint instead of the spherical joint: the
// rig still runs, the joint's centre stays within the bushing's give (the
// wheel load over the linear stiffness), and the arm carries the spindle.
TEST(ThreeLinkIRS, ArmBushingReplacesTheSphericalJoint) {
  TempFolder dir;
  dir.write("tl.json", inline_config("[-0.1, 0.9, 0.1]", "[1, 0, 0]",
                                     ", \"Bushing Data Chassis\": { \"Stiffness Linear\": 7e6, \"Damping Linear\": 4e4, "
                                     "\"Stiffness Rotational\": 1e5, \"Damping Rotational\": 1e3 }"));
  const LoadedConfig config(dir.path(), "tl.json");
  test::Rig rig;
  rig.build(config, test::staircase());
  if (HasFatalFailure()) return;
  const BuildSummary b = rig.subsystem->built();
  EXPECT_EQ(b.joints, 12);  // the two spherical arm joints became bushings
  EXPECT_EQ(b.forces, 6);
  const BodyId arm = rig.suspension().upright(Side::Left);
  const test::BodyPoint joint(rig.system, arm, Vec3(0.7, 0.9, 0.0));
  test::run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const double load = std::abs(rig.system.reaction(rig.plane[0]).force_W.z());
    EXPECT_LT((joint.now(rig.system) - Vec3(0.7, 0.9, 0.0)).norm(), 3 * load / 7e6 + 1e-6);
  });
}

TEST(ThreeLinkIRS, CollinearArmJointsAreRefused) {
  // the upper link's arm end on the line through the arm's chassis joint
  // [0.7, 0.9, 0] and the lower link's end [-0.1, 0.9, 0]
  const std::string m = test::refusal("bad_tl.json", inline_config("[0.3, 0.9, 0.0]"));
  EXPECT_EQ(m.rfind("bad_tl.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Lower Link/Location Arm: lies on the line"), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension ThreeLinkIRS]"), std::string::npos) << m;
}

TEST(ThreeLinkIRS, CoincidentLinkEndsAreRefused) {
  const std::string m = test::refusal("bad_tl.json", inline_config("[-0.1, 0.9, 0.0]"));
  EXPECT_NE(m.find("/Lower Link/Location Arm: coincides with /Upper Link/Location Arm"), std::string::npos) << m;
}

TEST(ThreeLinkIRS, VerticalUniversalAxisIsRefused) {
  const std::string m = test::refusal("bad_tl.json", inline_config("[-0.1, 0.9, 0.1]", "[0, 0, 2]"));
  EXPECT_NE(m.find("/Upper Link/Universal Joint Axis: the universal joint axis must not be vertical"),
            std::string::npos)
      << m;
}

}  // namespace
}  // namespace motive
