// Suspension GenericWheeledSuspension: both corpus files (the HMMWV front
// double wishbone "replica" and the UAZ front leaf-spring axle "replica")
// validate, assemble with the joint equations within 1e-9 and step 1 s on
// the rig; the HMMWV replica's wheel travel kinematics (wheel centre,
// camber, toe) equal those of DoubleWishbone built from the HMMWV's own
// DoubleWishbone file (the same mechanism, described by bodies and joints
// instead of hardpoints: the two templates share no geometry code); the
// spring, the tierod and the spindle's body are where the file says; bad
// input (unknown body, unknown joint type, coinciding points) is a config
// error naming the file and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "independent_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

constexpr const char* kReplica = "hmmwv/suspension/HMMWV_DoubleWishboneFront_replica.json";
constexpr const char* kUaz = "uaz/suspension/UAZBUS_FrontSAELeafspringAxle_replica.json";

class GenericCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

TEST_F(GenericCorpus, HmmwvReplicaBuildsAssemblesAndSteps) {
  const LoadedConfig config(test::corpus_dir(), kReplica);
  const BuildSummary b = test::check_builds_and_steps(config);
  EXPECT_EQ(b.bodies, 8);   // upright, UCA, LCA, spindle per side
  EXPECT_EQ(b.shafts, 2);   // axles
  EXPECT_EQ(b.joints, 14);  // 4 joints, tierod, spindle revolute, axle coupling per side
  EXPECT_EQ(b.forces, 4);   // spring and shock per side
}

TEST_F(GenericCorpus, UazReplicaBuildsAssemblesAndSteps) {
  const LoadedConfig config(test::corpus_dir(), kUaz);
  const BuildSummary b = test::check_builds_and_steps(config);
  // 6 mirrored bodies x 2 + axle tube, tierod, draglink + 2 spindles
  EXPECT_EQ(b.bodies, 17);
  EXPECT_EQ(b.forces, 4 + 8);  // 2 TSDAs and 4 RSDAs per side
}

// The replica against DoubleWishbone from HMMWV_DoubleWishboneFront.json:
// at every level of the staircase, each wheel's centre to 1e-6 m and its
// camber and toe to 1e-6 rad.
TEST_F(GenericCorpus, HmmwvReplicaKinematicsEqualDoubleWishbone) {
  const LoadedConfig replica(test::corpus_dir(), kReplica);
  const LoadedConfig dw(test::corpus_dir(), "hmmwv/suspension/HMMWV_DoubleWishboneFront.json");
  test::Rig a, b;
  a.build(replica, test::staircase());
  b.build(dw, test::staircase());
  if (HasFatalFailure()) return;
  std::vector<Vec3> centres, axes;
  test::run_staircase(b, [&](double) {
    for (Side s : {Side::Left, Side::Right}) {
      centres.push_back(b.spindle(s).p_W);
      axes.push_back(b.spindle(s).R_WB.col(1));
    }
  });
  std::size_t k = 0;
  double max_dp = 0, max_da = 0;
  test::run_staircase(a, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    for (Side s : {Side::Left, Side::Right}) {
      const Vec3 axis = a.spindle(s).R_WB.col(1);
      EXPECT_LT((a.spindle(s).p_W - centres[k]).norm(), 1e-6);
      const Vec3 u = s == Side::Left ? axis : test::as_left(axis);
      const Vec3 v = s == Side::Left ? axes[k] : test::as_left(axes[k]);
      EXPECT_NEAR(test::camber_left(u), test::camber_left(v), 1e-6);
      EXPECT_NEAR(test::toe_left(u), test::toe_left(v), 1e-6);
      max_dp = std::max(max_dp, (a.spindle(s).p_W - centres[k]).norm());
      max_da = std::max({max_da, std::abs(test::camber_left(u) - test::camber_left(v)),
                         std::abs(test::toe_left(u) - test::toe_left(v))});
      ++k;
    }
  });
  std::printf("replica vs DoubleWishbone: wheel centres within %.2e m, camber and toe within %.2e rad\n", max_dp,
              max_da);
  // the staircase moved the wheel: the comparison is not of two rest poses
  EXPECT_GT(std::abs(centres[2].z() - centres[0].z()), 0.05);
}

TEST_F(GenericCorpus, HmmwvReplicaSidesMirror) { test::check_left_right_agree(LoadedConfig(test::corpus_dir(), kReplica)); }

// ---- inline files --------------------------------------------------------------

// A single-arm suspension: an upright on a trailing arm pinned to the
// chassis, a spring between chassis and arm, a tierod to the steering.
constexpr const char* kSmall = R"({
  "Name": "small", "Type": "Suspension", "Template": "GenericWheeledSuspension",
  "Independent": true, "Steerable": false,
  "Spindle": {"Attachment Body": "Arm", "Mass": 10, "COM": [0, 0.8, 0], "Inertia": [0.1, 0.2, 0.1]},
  "Bodies": [
    {"Name": "Arm", "Mirrored": true, "Position": [-0.2, 0.7, 0], "Rotation": [1, 0, 0, 0], "Mass": 5,
     "Moments of Inertia": [0.1, 0.1, 0.1], "Products of Inertia": [0, 0, 0]}
  ],
  "Joints": [
    {"Name": "Pivot", "Type": "Revolute", "Mirrored": true, "Body1": "Chassis", "Body2": "Arm",
     "Position": [-0.4, 0.7, 0], "Rotation": [0.7071068, 0.7071068, 0, 0]}
  ],
  "Distance Constraints": [],
  "TSDAs": [
    {"Name": "Spring", "Mirrored": true, "Body1": "Chassis", "Body2": "Arm",
     "Point1": [0, 0.7, 0.3], "Point2": [0, 0.7, 0], "Spring Coefficient": 30000, "Free Length": 0.35}
  ],
  "Antiroll Body": "Arm",
  "Axle": {"Inertia": 0.4}
})";

// Hand calculation: the arm pivots about y at x = -0.4; a vertical wheel
// load F at the spindle (x = 0) balances the spring's push at x = 0 with
// compression 0.05 m: k 0.05 = F (both 0.4 m from the pivot), so the
// spring carries 1500 N with the wheel held at design.
TEST(GenericWheeledSuspension, SpringSitsWhereTheFileSaysAndCarriesItsLoad) {
  TempFolder dir;
  dir.write("small.json", kSmall);
  const LoadedConfig config(dir.path(), "small.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  EXPECT_LT(rig.system.position_violation(), 1e-12);
  for (int i = 0; i < 200; ++i) rig.system.step(test::kRigStep);
  // the slider's plane holds the wheel centre: its reaction is the spring's
  // force moved to the spindle through the equal lever arms
  for (Side s : {Side::Left, Side::Right}) {
    const Reaction r = rig.system.reaction(rig.plane[static_cast<int>(s)]);
    EXPECT_NEAR(std::abs(r.force_W.z()), 30000 * 0.05, 1.0) << (s == Side::Left ? "left" : "right");
    std::printf("wheel load %.3f N (hand calculation 1500 N)\n", std::abs(r.force_W.z()));
  }
  EXPECT_NEAR(rig.spindle(Side::Right).p_W.y(), -0.8, 1e-9);
  EXPECT_EQ(rig.suspension().antiroll_body(Side::Left).index, rig.suspension().upright(Side::Left).index);
}

TEST(GenericWheeledSuspension, UnknownBodyIsRefusedNamingFileAndKey) {
  const std::string msg =
      test::refusal("bad.json", test::replaced(kSmall, R"("Body2": "Arm",
     "Position")", R"("Body2": "Harm",
     "Position")"));
  EXPECT_NE(msg.find("bad.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/Joints/0/Body2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown body \"Harm\""), std::string::npos) << msg;
}

TEST(GenericWheeledSuspension, UnknownJointTypeIsRefused) {
  const std::string msg = test::refusal("bad.json", test::replaced(kSmall, R"("Type": "Revolute")", R"("Type": "Hinge")"));
  EXPECT_NE(msg.find("bad.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/Joints/0/Type"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Hinge"), std::string::npos) << msg;
}

TEST(GenericWheeledSuspension, CoincidingSpringEndsAreRefused) {
  const std::string msg =
      test::refusal("bad.json", test::replaced(kSmall, R"("Point1": [0, 0.7, 0.3])", R"("Point1": [0, 0.7, 0])"));
  EXPECT_NE(msg.find("/TSDAs/0/Point2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("coincides"), std::string::npos) << msg;
}

TEST(GenericWheeledSuspension, CoincidingDistancePointsAreRefused) {
  const std::string msg = test::refusal(
      "bad.json", test::replaced(kSmall, R"("Distance Constraints": [])",
                                 R"("Distance Constraints": [{"Name": "Rod", "Mirrored": true, "Body1": "Chassis",
                                    "Body2": "Arm", "Point1": [0, 0.7, 0], "Point2": [0, 0.7, 0]}])"));
  EXPECT_NE(msg.find("/Distance Constraints/0/Point2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs a length"), std::string::npos) << msg;
}

TEST(GenericWheeledSuspension, UnmirroredElementMustNameTheSideOfAMirroredBody) {
  const std::string msg = test::refusal("bad.json", test::replaced(kSmall, R"("Name": "Pivot", "Type": "Revolute", "Mirrored": true)",
                                                                   R"("Name": "Pivot", "Type": "Revolute", "Mirrored": false)"));
  EXPECT_NE(msg.find("must name its side"), std::string::npos) << msg;
}

// A mirrored RSDA with a preload turns a swing arm to where the preload
// balances the spring, theta = P / k (Chrono's torque P - k (theta - theta0)
// turns Body2 positively about the axis), and the right arm, whose axis is
// the mirror image, swings as the left's mirror image: both wheels rise by
// r sin(theta), r the wheel's distance from the pivot axis.
constexpr const char* kSwingArm = R"({
  "Name": "swing", "Type": "Suspension", "Template": "GenericWheeledSuspension",
  "Independent": true, "Steerable": false,
  "Spindle": {"Attachment Body": "Arm", "Mass": 10, "COM": [0, 0.8, 0], "Inertia": [0.1, 0.2, 0.1]},
  "Bodies": [
    {"Name": "Arm", "Mirrored": true, "Position": [0, 0.5, 0], "Rotation": [1, 0, 0, 0], "Mass": 5,
     "Moments of Inertia": [0.1, 0.1, 0.1], "Products of Inertia": [0, 0, 0]}
  ],
  "Joints": [
    {"Name": "Pivot", "Type": "Revolute", "Mirrored": true, "Body1": "Chassis", "Body2": "Arm",
     "Position": [0, 0.3, 0], "Rotation": [0.7071068, 0, 0.7071068, 0]}
  ],
  "RSDAs": [
    {"Name": "Torsion", "Mirrored": true, "Body1": "Chassis", "Body2": "Arm", "Position": [0, 0.3, 0],
     "Axis": [1, 0, 0], "Spring Coefficient": 1000, "Damping Coefficient": 50, "Preload": 10, "Free Angle": 0}
  ],
  "Antiroll Body": "",
  "Axle": {"Inertia": 0.4}
})";

TEST(GenericWheeledSuspension, RsdaPreloadTurnsBothArmsByPreloadOverStiffness) {
  TempFolder dir;
  dir.write("swing.json", kSwingArm);
  const LoadedConfig config(dir.path(), "swing.json");
  Diagnostics d;
  SubsystemPtr sub = test::registry().instantiate(config.node(), {}, config.data(), d);
  ASSERT_TRUE(sub) << d.to_string();
  System system;
  system.set_gravity(Vec3::Zero());
  BodySpec c;
  c.name = "chassis";
  c.fixed = true;
  BuildContext ctx{system};
  ctx.attach_to = system.add_body(c);
  ASSERT_TRUE(sub->initialize(ctx).ok);
  system.finalize();
  for (int i = 0; i < 1600; ++i) system.step(2.5e-3);
  const auto& susp = static_cast<SuspensionSubsystem&>(*sub);
  const double theta = 10.0 / 1000.0, r = 0.8 - 0.3;
  for (Side s : {Side::Left, Side::Right}) {
    const Vec3 p = system.body(susp.spindle(s)).p_W;
    EXPECT_NEAR(p.z(), r * std::sin(theta), 1e-7) << (s == Side::Left ? "left" : "right");
    EXPECT_NEAR(std::abs(p.y()), 0.3 + r * std::cos(theta), 1e-7);
  }
  EXPECT_EQ(susp.antiroll_body(Side::Right).index, susp.upright(Side::Right).index);
}

}  // namespace
}  // namespace motive
