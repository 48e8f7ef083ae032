// Suspension DoubleWishbone: Chrono's HMMWV files build and finalize; wheel
// travel follows the arms' geometry (an independent solution from the
// hardpoints, wishbone_test_util.h), camber and toe included; the wheel
// load balances the spring through the motion ratio; the right side mirrors
// the left; bad hardpoints are config errors naming file and key.
#include <gtest/gtest.h>

#include <numbers>

#include "wishbone_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

// HMMWV front hardpoints (Chrono's HMMWV_DoubleWishboneFront.json) with a
// linear spring, and camber and toe to be filled in.
const std::string kInline = R"json({
  "Name": "DW",
  "Type": "Suspension",
  "Template": "DoubleWishbone",
  "Camber Angle (deg)": CAMBER,
  "Toe Angle (deg)": TOE,
  "Spindle": { "Mass": 14.705, "COM": [-0.040, 0.910, -0.026], "Inertia": [0.04117, 0.07352, 0.04117],
               "Radius": 0.15, "Width": 0.06 },
  "Upright": { "Mass": 19.450, "COM": [-0.040, 0.751, -0.026], "Moments of Inertia": [0.1656, 0.1934, 0.04367],
               "Products of Inertia": [0, 0, 0], "Radius": 0.04 },
  "Upper Control Arm": { "Mass": 5.813, "COM": [-0.106, 0.589, 0.218], "Moments of Inertia": [0.03, 0.03, 0.06],
                         "Location Chassis Front": [-0.048, 0.446, 0.245],
                         "Location Chassis Back": [-0.268, 0.478, 0.196],
                         "Location Upright": UCA_UPRIGHT },
  "Lower Control Arm": { "Mass": LCA_MASS, "COM": [0.000, 0.547, -0.059], "Moments of Inertia": [0.4, 0.4, 0.8],
                         "Location Chassis Front": [0.223, 0.307, 0.000],
                         "Location Chassis Back": [-0.223, 0.307, 0.000],
                         "Location Upright": [-0.036, 0.787, -0.118] },
  "Tierod": { "Location Chassis": [-0.250, 0.448, 0.054], "Location Upright": [-0.176, 0.821, -0.016] },
  "Spring": { "Location Chassis": [0.104, 0.510, 0.197], "Location Arm": [0.097, 0.543, -0.047],
              "Spring Coefficient": 167062.0, "Free Length": 0.339, "Minimum Length": 0.15, "Maximum Length": 0.3 },
  "Shock": { "Location Chassis": [0.104, 0.498, 0.323], "Location Arm": [0.097, 0.543, -0.047],
             "Damping Coefficient": 19015.5692 },
  "Axle": { "Inertia": 0.4 }
})json";

std::string inline_config(const std::string& camber = "0", const std::string& toe = "0",
                          const std::string& uca_upright = "[-0.053, 0.716, 0.215]",
                          const std::string& lca_mass = "23.965") {
  std::string s = kInline;
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"CAMBER", camber},
                                   {"TOE", toe},
                                   {"UCA_UPRIGHT", uca_upright},
                                   {"LCA_MASS", lca_mass}})
    s.replace(s.find(key), key.size(), value);
  return s;
}

constexpr double kDeg = std::numbers::pi / 180;

// The design spin axis of a left wheel with camber c and toe t: the wheel
// axis y turned by -c about x, then by -t about z.
Vec3 spin_axis(double camber_deg, double toe_deg) {
  const double c = camber_deg * kDeg, t = toe_deg * kDeg;
  return {std::sin(t) * std::cos(c), std::cos(t) * std::cos(c), -std::sin(c)};
}

class DoubleWishboneCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

TEST_F(DoubleWishboneCorpus, HmmwvFrontAndRearBuildAndFinalize) {
  for (const char* file :
       {"hmmwv/suspension/HMMWV_DoubleWishboneFront.json", "hmmwv/suspension/HMMWV_DoubleWishboneRear.json"}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    test::Rig rig;
    rig.build(config, TimeFunction::constant(0));
    if (HasFatalFailure()) return;
    const BuildSummary b = rig.subsystem->built();
    EXPECT_EQ(b.bodies, 8);   // spindle, upright, two arms, per side
    EXPECT_EQ(b.shafts, 2);   // axles
    EXPECT_EQ(b.joints, 14);  // revolute, axle coupling, 2 pivots, 2 ball joints, tierod
    EXPECT_EQ(b.forces, 4);   // spring, shock
    EXPECT_LT(rig.system.position_violation(), 1e-12);
    const ShaftId axle = rig.suspension().axle(Side::Right);
    EXPECT_GE(axle.index, 0);
    EXPECT_DOUBLE_EQ(rig.system.shaft(axle).speed, 0);
    for (int i = 0; i < 20; ++i) rig.system.step(1e-3);
    EXPECT_LT(rig.system.position_violation(), 1e-8);
  }
}

// Every DoubleWishbone file of the corpus, including those with tierod
// bodies, bushings, curves and 2-D shock maps, builds and runs.
TEST_F(DoubleWishboneCorpus, EveryDoubleWishboneFileBuildsAndSteps) {
  int built = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::corpus_dir())) {
    if (e.path().extension() != ".json") continue;
    const std::string rel = std::filesystem::relative(e.path(), test::corpus_dir()).generic_string();
    const LoadedConfig config(test::corpus_dir(), rel);
    if (config.diagnostics().has_errors() || !config.has_node() || config.value().find("Template") == nullptr ||
        config.value().find("Template")->string() != "DoubleWishbone")
      continue;
    SCOPED_TRACE(rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();  // no unknown keys either
    test::Rig rig;
    rig.build(config, TimeFunction::sine(0.03, 2));
    if (HasFatalFailure()) return;
    rig.system.set_gravity(Vec3(0, 0, -9.81));
    for (int i = 0; i < 40; ++i) rig.system.step(2.5e-3);
    EXPECT_LT(rig.system.position_violation(), 1e-8);
    ++built;
  }
  EXPECT_GE(built, 15);
}

// The front and rear files, and one with tierod bodies (universal joint to
// the chassis, spherical to the upright) instead of distance constraints.
TEST_F(DoubleWishboneCorpus, HmmwvWheelTravelFollowsTheArmGeometry) {
  for (const char* file :
       {"hmmwv/suspension/HMMWV_DoubleWishboneFront.json", "hmmwv/suspension/HMMWV_DoubleWishboneRear.json",
        "hmmwv/suspension/HMMWV_DoubleWishboneFront_mapShock.json"}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    test::check_wheel_travel(config, *config.value().find("Spring"), spin_axis(0, 0));
  }
}

TEST_F(DoubleWishboneCorpus, HmmwvRightSideMirrorsLeft) {
  const LoadedConfig config(test::corpus_dir(), "hmmwv/suspension/HMMWV_DoubleWishboneFront_mapShock.json");
  test::check_mirror_symmetry(config);
}

TEST(DoubleWishbone, WheelTravelFollowsTheArmGeometry) {
  TempFolder dir;
  dir.write("dw.json", inline_config());
  const LoadedConfig config(dir.path(), "dw.json");
  test::check_wheel_travel(config, *config.value().find("Spring"), spin_axis(0, 0));
}

// A constant upward load on the free wheel centre (no rig): the wheel
// settles where the spring's force times the motion ratio, both from the
// reference geometry, balances the load.
TEST(DoubleWishbone, WheelLoadSettlesWhereTheSpringBalancesIt) {
  TempFolder dir;
  dir.write("dw.json", inline_config());
  const LoadedConfig config(dir.path(), "dw.json");
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  ASSERT_TRUE(s) << d.to_string();
  auto& suspension = static_cast<SuspensionSubsystem&>(*s);
  System system;
  system.set_gravity(Vec3::Zero());
  BodySpec c;
  c.name = "chassis";
  c.fixed = true;
  BuildContext ctx{system};
  ctx.attach_to = system.add_body(c);
  ASSERT_TRUE(s->initialize(ctx).ok);
  const BodyId spindle = suspension.spindle(Side::Left);
  const double load = 9000;  // N; 6991 N holds the design position
  const auto apply = [&] {
    system.clear_external_loads();
    system.add_external_force(spindle, Vec3(0, 0, load), system.body(spindle).p_W);
  };
  apply();
  system.finalize();
  for (int i = 0; i < 600; ++i) {
    system.step(2.5e-3);
    apply();
  }
  const test::Hardpoints h = test::Hardpoints::read(config.value());
  const test::WishboneGeometry geometry(h, Vec3::UnitY());
  const double travel = system.body(spindle).p_W.z() - h.wheel_centre.z();
  EXPECT_GT(travel, 0.005);  // the extra 2 kN lifts the wheel visibly
  EXPECT_LT(system.body(spindle).v_W.norm(), 1e-5);
  const double balance = test::spring_tension(*config.value().find("Spring"), geometry.spring_length(travel)) *
                         geometry.motion_ratio(travel);
  EXPECT_NEAR(balance, load, 1e-3 * load) << "settled at travel " << travel << " m";
  EXPECT_LT((system.body(spindle).p_W - geometry.solve(travel).wheel_centre).norm(), 1e-6);
}

// The vehicle places the suspension: X_WV (vehicle in world) and X_VR (the
// suspension in the vehicle) move every hardpoint; the joints stay consistent.
TEST(DoubleWishbone, PlacedWhereTheVehicleFrameSaysAndConsistent) {
  TempFolder dir;
  dir.write("dw.json", inline_config("1", "0.5"));
  const LoadedConfig config(dir.path(), "dw.json");
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  ASSERT_TRUE(s) << d.to_string();
  System system;
  BuildContext ctx{system};
  ctx.X_WV = Eigen::Translation3d(10, -3, 0.5) * Eigen::AngleAxisd(0.6, Vec3(0.1, 0.2, 1).normalized());
  ctx.X_VR = Eigen::Isometry3d(Eigen::Translation3d(1.6, 0, 0.1));
  BodySpec c;
  c.name = "chassis";
  c.mass = 2000;
  c.inertia_B = Vec3(1000, 3000, 3500).asDiagonal();
  c.position_W = ctx.X_WV.translation();
  c.orientation_WB = Quat(ctx.X_WV.rotation());
  ctx.attach_to = system.add_body(c);
  ASSERT_TRUE(s->initialize(ctx).ok);
  EXPECT_NO_THROW(system.finalize());
  EXPECT_LT(system.position_violation(), 1e-12);
  auto& suspension = static_cast<SuspensionSubsystem&>(*s);
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Vec3 com(-0.040, 0.910, -0.026);
  const BodyKinematics& left = system.body(suspension.spindle(Side::Left));
  const BodyKinematics& right = system.body(suspension.spindle(Side::Right));
  EXPECT_LT((left.p_W - X_WR * com).norm(), 1e-12);
  EXPECT_LT((right.p_W - X_WR * Vec3(com.x(), -com.y(), com.z())).norm(), 1e-12);
  EXPECT_LT((left.R_WB.col(1) - X_WR.rotation() * spin_axis(1, 0.5)).norm(), 1e-12);
  // the whole thing falls freely with its chassis, joints holding
  for (int i = 0; i < 50; ++i) system.step(2e-3);
  EXPECT_LT(system.position_violation(), 1e-8);
}

TEST(DoubleWishbone, CamberAndToeTurnTheSpindle) {
  TempFolder dir;
  dir.write("dw.json", inline_config("1.5", "0.4"));
  const LoadedConfig config(dir.path(), "dw.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  const Vec3 left = rig.spindle(Side::Left).R_WB.col(1);
  const Vec3 right = rig.spindle(Side::Right).R_WB.col(1);
  EXPECT_NEAR(test::camber_left(left), 1.5 * kDeg, 1e-12);
  EXPECT_NEAR(test::toe_left(left), 0.4 * kDeg, 1e-12);
  // the right wheel's axis, mirrored and turned outward, is the left's
  EXPECT_LT((Vec3(right.x(), -right.y(), right.z()) * -1 - left).norm(), 1e-12);
  test::check_wheel_travel(config, *config.value().find("Spring"), spin_axis(1.5, 0.4));
}

// Arm inertias: in the arm's axes by default (Chrono's), in the suspension's
// axes with "Vehicle-Frame Inertia"; moments below the triangle inequality
// (Chrono's 0.4, 0.4, 0.8938) are used as given.
TEST(DoubleWishbone, ArmInertiasFollowTheirFrameAndAreUsedAsGiven) {
  for (const bool vehicle_frame : {false, true}) {
    SCOPED_TRACE(vehicle_frame ? "vehicle frame" : "arm frame");
    std::string text = inline_config();
    text.replace(text.find("[0.4, 0.4, 0.8]"), 15, "[0.4, 0.5, 0.7], \"Products of Inertia\": [0.01, 0.02, 0.03]");
    text.replace(text.find("\"Camber"), 0,
                 std::string("\"Vehicle-Frame Inertia\": ") + (vehicle_frame ? "true" : "false") + ",\n  ");
    TempFolder dir;
    dir.write("dw.json", text);
    const LoadedConfig config(dir.path(), "dw.json");
    test::Rig rig;
    rig.build(config, TimeFunction::constant(0));
    if (HasFatalFailure()) return;
    Mat3 J;
    J << 0.4, 0.01, 0.02, 0.01, 0.5, 0.03, 0.02, 0.03, 0.7;
    const Mat3 M = Vec3(1, -1, 1).asDiagonal();
    Mat3 J_W_left = Mat3::Zero();
    for (Side s : {Side::Left, Side::Right}) {
      const BodyId lca = *rig.system.find_body(std::string("DW_LCA") + (s == Side::Left ? "_L" : "_R"));
      const Mat3& R = rig.system.body(lca).R_WB;
      const Mat3 J_W = R * rig.system.body_inertia(lca) * R.transpose();
      if (vehicle_frame) {
        EXPECT_LT((J_W - (s == Side::Left ? J : Mat3(M * J * M))).norm(), 1e-12);
      } else if (s == Side::Left) {
        EXPECT_LT((rig.system.body_inertia(lca) - J).norm(), 1e-12);
      }
      // the right arm is the left one's mirror image, inertia included
      if (s == Side::Left)
        J_W_left = J_W;
      else
        EXPECT_LT((J_W - M * J_W_left * M).norm(), 1e-12);
      // the arm's axes: x from the back pivot to the front one
      EXPECT_LT((R.col(0) - Vec3(1, 0, 0)).norm(), 1e-12);
    }
  }
  // Chrono's rounded moments, used as given
  std::string text = inline_config();
  text.replace(text.find("[0.4, 0.4, 0.8]"), 15, "[0.4, 0.4, 0.8938]");
  TempFolder dir;
  dir.write("dw.json", text);
  const LoadedConfig config(dir.path(), "dw.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  const Mat3& J = rig.system.body_inertia(*rig.system.find_body("DW_LCA_L"));
  EXPECT_NEAR(J(0, 0), 0.4, 1e-15);
  EXPECT_NEAR(J(1, 1), 0.4, 1e-15);
  EXPECT_NEAR(J(2, 2), 0.8938, 1e-15);
}

// The axle shaft turns with the spindle about minus its y axis (Chrono's
// convention): a positive axle torque spins the wheel backward, and the axle
// and spindle inertias add.
TEST(DoubleWishbone, AxleTorqueTurnsTheSpindle) {
  TempFolder dir;
  dir.write("dw.json", inline_config("2", "1"));
  const LoadedConfig config(dir.path(), "dw.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  const double torque = 10, h = 1e-3;
  for (int i = 0; i < 100; ++i) {
    rig.system.clear_external_loads();
    for (Side s : {Side::Left, Side::Right}) rig.system.add_shaft_torque(rig.suspension().axle(s), torque);
    rig.system.step(h);
  }
  for (Side s : {Side::Left, Side::Right}) {
    const BodyKinematics& b = rig.spindle(s);
    const double spin = b.w_B.y();  // about the spindle's own y axis
    const double axle = rig.system.shaft(rig.suspension().axle(s)).speed;
    EXPECT_NEAR(axle, -spin, 1e-9);
    // free spin of axle + spindle (inertia 0.4 + 0.07352 kg m^2) for 0.1 s;
    // the torque, absent at finalize(), ramps in over the first step
    EXPECT_NEAR(axle, torque * (0.1 - h / 2) / (0.4 + 0.07352), 1e-9);
  }
}

TEST(DoubleWishbone, RightSideMirrorsLeft) {
  TempFolder dir;
  dir.write("dw.json", inline_config("-1", "0.3"));
  test::check_mirror_symmetry(LoadedConfig(dir.path(), "dw.json"));
}

// The registry's message for a config: instantiation must fail.
std::string refusal(const std::string& text) {
  TempFolder dir;
  dir.write("bad_dw.json", text);
  const LoadedConfig config(dir.path(), "bad_dw.json");
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  EXPECT_TRUE(d.has_errors());
  return d.to_string();
}

TEST(DoubleWishbone, CoincidentHardpointsNameFileAndKey) {
  const std::string m = refusal(inline_config("0", "0", "[-0.048, 0.446, 0.245]"));
  EXPECT_EQ(m.rfind("bad_dw.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Upper Control Arm/Location Upright: coincides with /Upper Control Arm/Location Chassis Front"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension DoubleWishbone]"), std::string::npos) << m;
}

TEST(DoubleWishbone, CollinearArmPointsAreRefused) {
  // the ball joint on the line through the two chassis points
  const std::string m = refusal(inline_config("0", "0", "[0.172, 0.414, 0.294]"));
  EXPECT_NE(m.find("/Upper Control Arm/Location Upright: lies on the line"), std::string::npos) << m;
}

TEST(DoubleWishbone, NegativeMassIsRefusedWithItsPointer) {
  const std::string m = refusal(inline_config("0", "0", "[-0.053, 0.716, 0.215]", "-5.8"));
  EXPECT_EQ(m.rfind("bad_dw.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Lower Control Arm/Mass: expected a number > 0 kg, got -5.8"), std::string::npos) << m;
}

TEST(DoubleWishbone, IndefiniteArmInertiaIsRefused) {
  std::string text = inline_config();
  text.replace(text.find("[0.03, 0.03, 0.06]"), 18, "[0.03, 0.03, 0.06], \"Products of Inertia\": [0.5, 0, 0]");
  const std::string m = refusal(text);
  EXPECT_NE(m.find("/Upper Control Arm/Products of Inertia: the inertia is not positive definite"), std::string::npos)
      << m;
}

TEST(DoubleWishbone, SpringWithoutLawIsRefused) {
  std::string text = inline_config();
  const std::string k = "\"Spring Coefficient\": 167062.0, ";
  text.erase(text.find(k), k.size());
  const std::string m = refusal(text);
  EXPECT_NE(m.find("/Spring: expected \"Spring Coefficient\" or \"Spring Curve Data\""), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
