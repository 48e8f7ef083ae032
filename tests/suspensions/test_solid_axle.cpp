// Suspension SolidAxle: every corpus file that names the template validates
// with every key known, builds on a rig with its joint equations satisfied at
// assembly and runs 1 s of wheel travel; the wheel centres, camber and toe
// follow an independent solution of the linkage from the file's hardpoints;
// the right side mirrors the left where the file is symmetric; in opposite
// travel the camber is the axle's roll; the draglink steers the knuckles as
// the linkage geometry gives; bad hardpoints are config errors naming file
// and key.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "axle_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;
using test::TempFolder;

constexpr const char* kFiles[] = {"generic/suspension/SolidAxle.json", "citybus/suspension/CityBus_SolidAxleFront.json",
                                  "citybus/suspension/CityBus_SolidAxleRear.json"};

class SolidAxleCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

// A file with a trackbar leaves its axle one motion: only the left wheel is
// driven then; without, both.
bool one_motion(const LoadedConfig& c) { return c.value().find("Trackbar") != nullptr; }

// Wheel-centre travel: up to 0.06 m and down to -0.07 m and back over 1 s.
TimeFunction wave(double amplitude_up = 0.06, double amplitude_down = -0.07) {
  return TimeFunction::table(Table1D({{0, 0}, {0.1, 0}, {0.35, amplitude_up}, {0.7, amplitude_down}, {1.0, 0}}));
}

TEST_F(SolidAxleCorpus, EveryFileValidatesAssemblesAndRunsOneSecond) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();  // every key known
    AxleRig rig;
    const bool one = one_motion(config);
    rig.build(config, {wave(), one ? std::nullopt : std::optional<TimeFunction>(wave())});
    if (HasFatalFailure()) return;
    // axle tube, 2 x (spindle, knuckle, two links), tierod, draglink, bell
    // crank (and trackbar), plus the rig's sliders
    EXPECT_EQ(rig.subsystem->built().bodies, 12 + (one ? 1 : 0));
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    // at design every right-side body is its left twin's mirror image
    const Mat3 M = Vec3(1, -1, 1).asDiagonal();
    int pairs = 0;
    for (int b = 1; b < rig.system.num_bodies(); ++b) {
      const std::string& n = rig.system.body_name(BodyId{b});
      if (n.size() < 2 || n.substr(n.size() - 2) != "_L" || n.rfind("slider", 0) == 0) continue;
      const auto r = rig.system.find_body(n.substr(0, n.size() - 2) + "_R");
      ASSERT_TRUE(r) << n;
      EXPECT_LT((rig.system.body(*r).p_W - M * rig.system.body(BodyId{b}).p_W).norm(), 1e-12) << n;
      EXPECT_EQ(rig.system.body_mass(*r), rig.system.body_mass(BodyId{b})) << n;
      ++pairs;
    }
    EXPECT_EQ(pairs, 4);  // spindle, knuckle, upper and lower link
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      rig.system.step(2.5e-3);
      worst = std::max(worst, rig.system.position_violation());
    }
    EXPECT_NEAR(rig.system.time(), 1.0, 1e-12);
    EXPECT_LT(worst, 1e-8);
    EXPECT_NEAR(rig.spindle(Side::Left).p_W.z(), test::vec3(config.value(), "Spindle", "COM").z(), 1e-9);
  }
}

// Wheel travel (both wheels together, or the left alone when the axle has
// one motion): the plugin's wheel centres, camber and toe are the reference
// linkage's; both sides mirror each other where the file does.
TEST_F(SolidAxleCorpus, WheelTravelFollowsTheLinkageGeometry) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    AxleRig rig;
    const bool one = one_motion(config);
    rig.build(config, {test::staircase(), one ? std::nullopt : std::optional<TimeFunction>(test::staircase())});
    if (HasFatalFailure()) return;
    const test::SolidAxleGeometry geometry(test::SolidAxlePoints::read(config.value()), Vec3::UnitY());
    const double z0 = test::vec3(config.value(), "Spindle", "COM").z();
    int steps = 0;
    for (std::size_t k = 0; k < test::travel_levels().size(); ++k) {
      const int end = static_cast<int>(std::lround((0.12 + 0.25 * k) / test::kRigStep));
      for (; steps < end; ++steps) rig.system.step(test::kRigStep);
      const double level = test::travel_levels()[k];
      SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
      const double travel = rig.spindle(Side::Left).p_W.z() - z0;
      EXPECT_NEAR(travel, level, 1e-9);
      const test::SolidAxleState ref =
          geometry.solve({travel, one ? std::nullopt : std::optional<double>(rig.spindle(Side::Right).p_W.z() - z0)});
      for (Side s : {Side::Left, Side::Right}) {
        const int i = static_cast<int>(s);
        const BodyKinematics& sp = rig.spindle(s);
        EXPECT_LT((sp.p_W - ref.wheel_centre[i]).norm(), 1e-6)
            << i << ": " << sp.p_W.transpose() << " vs " << ref.wheel_centre[i].transpose();
        EXPECT_NEAR(test::camber(sp.R_WB.col(1), s), test::camber(ref.spin_axis[i], s), 1e-6) << i;
        EXPECT_NEAR(test::toe(sp.R_WB.col(1), s), test::toe(ref.spin_axis[i], s), 1e-6) << i;
      }
      EXPECT_LT((rig.body(rig.subsystem->name() + "_axleTube").R_WB - ref.R_tube).norm(), 1e-6);
      if (!one) {
        // a symmetric file: the wheel centres stay level with each other;
        // the knuckles do not mirror each other: the one-sided draglink
        // steers both the same way as the axle travels (bump steer), so the
        // left wheel's toe is about minus the right's (the tierod's
        // Ackermann error apart), and the inclined kingpins then tilt the
        // axle by up to 1e-6 rad (the reference above has all of it)
        const Vec3 l = rig.spindle(Side::Left).p_W, r = rig.spindle(Side::Right).p_W;
        EXPECT_NEAR(l.z(), r.z(), 1e-9);
        const Vec3 al = rig.spindle(Side::Left).R_WB.col(1), ar = rig.spindle(Side::Right).R_WB.col(1);
        std::printf("%s travel %+.3f m: camber L %+.6f R %+.6f, toe L %+.6f R %+.6f rad\n", file, level,
                    test::camber(al, Side::Left), test::camber(ar, Side::Right), test::toe(al, Side::Left),
                    test::toe(ar, Side::Right));
      }
    }
  }
}

// Opposite travel on a symmetric axle (the city bus's, no trackbar): the
// axle rolls by atan(dz / track) and each wheel's camber is that roll (left
// top inward as the left rises), less what the knuckle's small bump steer
// about its inclined kingpin adds; and the linkage reference agrees.
TEST_F(SolidAxleCorpus, OppositeTravelCambersTheWheelsByTheRoll) {
  const char* file = "citybus/suspension/CityBus_SolidAxleFront.json";
  const LoadedConfig config(test::corpus_dir(), file);
  AxleRig rig;
  const double h = 0.05;
  rig.build(config, {TimeFunction::table(Table1D({{0, 0}, {0.2, h}, {0.5, h}})),
                     TimeFunction::table(Table1D({{0, 0}, {0.2, -h}, {0.5, -h}}))});
  if (HasFatalFailure()) return;
  for (int i = 0; i < 160; ++i) rig.system.step(2.5e-3);
  const Vec3 wc = test::vec3(config.value(), "Spindle", "COM");
  const BodyKinematics &l = rig.spindle(Side::Left), &r = rig.spindle(Side::Right);
  EXPECT_NEAR(l.p_W.z() - wc.z(), h, 1e-9);
  EXPECT_NEAR(r.p_W.z() - wc.z(), -h, 1e-9);
  // the roll from the wheel centres' heights and their spacing
  const double roll = std::atan2(l.p_W.z() - r.p_W.z(), l.p_W.y() - r.p_W.y());
  EXPECT_NEAR(test::roll(rig.body(rig.subsystem->name() + "_axleTube").R_WB), roll, 2e-5);
  const double camber_l = test::camber(l.R_WB.col(1), Side::Left), camber_r = test::camber(r.R_WB.col(1), Side::Right);
  EXPECT_NEAR(camber_l, -roll, 3e-4);
  EXPECT_NEAR(camber_r, roll, 3e-4);
  EXPECT_GT(std::abs(roll), 0.03);
  std::printf("opposite travel +-%.2f m: roll %.6f rad, camber L %+.6f R %+.6f, tube roll %.6f\n", h, roll, camber_l,
              camber_r, test::roll(rig.body(rig.subsystem->name() + "_axleTube").R_WB));
  const test::SolidAxleGeometry geometry(test::SolidAxlePoints::read(config.value()), Vec3::UnitY());
  const test::SolidAxleState ref = geometry.solve({h, -h});
  EXPECT_NEAR(camber_l, test::camber(ref.spin_axis[0], Side::Left), 1e-6);
  EXPECT_NEAR(camber_r, test::camber(ref.spin_axis[1], Side::Right), 1e-6);
  EXPECT_NEAR(test::roll(rig.body(rig.subsystem->name() + "_axleTube").R_WB), test::roll(ref.R_tube), 1e-6);
}

// Steering through the draglink, bell crank and tierod: Chrono's generic
// vehicle (Vehicle_SolidAxles.json) puts its rack (RackPinion.json) at
// [1.1, 0, -0.4] and the front axle at [1.25, 0, -0.21]; the rack moves the
// draglink's end by minus the input times 30 deg times 0.1 m along y, and
// the knuckles turn as the linkage reference gives for that shift (left
// wheel height held; the axle's one other motion follows).  The draglink
// of that file runs fore and aft, so the rack's sideways travel turns the
// bell crank only through the draglink's swing: Chrono's data steer little
// and one-sidedly, and this test pins that the linkage is the file's.
TEST_F(SolidAxleCorpus, TheRackSteersTheKnucklesAsTheLinkageGives) {
  const LoadedConfig axle(test::corpus_dir(), "generic/suspension/SolidAxle.json");
  const LoadedConfig rack(test::corpus_dir(), "generic/steering/RackPinion.json");
  double largest = 0;
  for (double input : {1.0, -1.0, 0.5}) {
    SCOPED_TRACE("input " + std::to_string(input));
    AxleRig rig;
    rig.X_VS.translation() = Vec3(1.25, 0, -0.21);
    rig.X_VR.translation() = Vec3(1.1, 0, -0.4);
    rig.build(axle, {TimeFunction::constant(0), std::nullopt}, &rack);
    if (HasFatalFailure()) return;
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    rig.run(0.6, 1e-3, [&](double t) { return input * std::min(1.0, t / 0.4); });
    const double shift = -input * 30 * std::numbers::pi / 180 * 0.1;
    const test::SolidAxleGeometry geometry(test::SolidAxlePoints::read(axle.value()), Vec3::UnitY());
    const test::SolidAxleState ref = geometry.solve({0.0, std::nullopt}, Vec3(0, shift, 0));
    for (Side s : {Side::Left, Side::Right}) {
      const int i = static_cast<int>(s);
      const Vec3 a = rig.spindle(s).R_WB.col(1);
      EXPECT_NEAR(test::toe(a, s), test::toe(ref.spin_axis[i], s), 1e-6) << i;
      EXPECT_NEAR(test::camber(a, s), test::camber(ref.spin_axis[i], s), 1e-6) << i;
      EXPECT_LT((rig.spindle(s).p_W - (ref.wheel_centre[i] + rig.X_VS.translation())).norm(), 1e-6) << i;
    }
    // the tierod turns both wheels the same way
    EXPECT_GT(ref.steer[0] * ref.steer[1], 0);
    largest = std::max(largest, std::abs(ref.steer[0]));
    std::printf("input %+.1f: rack shift %+.4f m, knuckle angles L %+.5f R %+.5f rad (toe L %+.5f R %+.5f)\n", input,
                shift, ref.steer[0], ref.steer[1], test::toe(rig.spindle(Side::Left).R_WB.col(1), Side::Left),
                test::toe(rig.spindle(Side::Right).R_WB.col(1), Side::Right));
  }
  // Chrono's generic draglink runs along x, normal to the rack's travel: it
  // steers the knuckles only at second order in the input (0.0015 rad at +1,
  // 0.067 rad at -1, as the hand linkage gives), but visibly at one end
  EXPECT_GT(largest, 0.05);
}

// Chrono's generic SolidAxle.json, one hardpoint left to fill in.
std::string generic_with(const std::string& key, const std::string& replacement) {
  std::ifstream in(test::corpus_dir() / "generic/suspension/SolidAxle.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  text.replace(at, key.size(), replacement);
  return text;
}

std::string refusal(const std::string& text) {
  TempFolder dir;
  dir.write("bad_axle.json", text);
  const LoadedConfig config(dir.path(), "bad_axle.json");
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  EXPECT_TRUE(d.has_errors());
  return d.to_string();
}

TEST_F(SolidAxleCorpus, CoincidentLinkEndsNameFileAndKey) {
  const std::string m = refusal(generic_with("[0.355, 0.5, 0.15]", "[-0.055, 0.475, 0.15]"));
  EXPECT_EQ(m.rfind("bad_axle.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Upper Link/Location Chassis: coincides with /Upper Link/Location Axle"), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension SolidAxle]"), std::string::npos) << m;
}

TEST_F(SolidAxleCorpus, ACoincidentKingpinOrTrackbarIsRefused) {
  std::string m = refusal(generic_with("[0.005, 0.7, -0.05]", "[-0.015, 0.675, 0.075]"));
  EXPECT_NE(m.find("/Knuckle/Location Lower: coincides with /Knuckle/Location Upper"), std::string::npos) << m;
  m = refusal(generic_with("[-0.1, -0.610, 0.02]", "[-0.1, 0.610, -0.02]"));
  EXPECT_NE(m.find("/Trackbar/Location Chassis: coincides with /Trackbar/Location Axle"), std::string::npos) << m;
}

TEST_F(SolidAxleCorpus, AWheelOnTheCentrePlaneIsRefused) {
  const std::string m = refusal(generic_with("[0, 0.910, 0]", "[0, -0.910, 0]"));
  EXPECT_NE(m.find("/Spindle/COM: expected a left-side point (y > 0 m)"), std::string::npos) << m;
}

TEST_F(SolidAxleCorpus, AMissingLinkageBodyIsReportedBeforeBuilding) {
  std::string text = generic_with("\"Bell Crank\":", "\"Bell Crank Typo\":");
  TempFolder dir;
  dir.write("bad_axle.json", text);
  const LoadedConfig config(dir.path(), "bad_axle.json");
  Diagnostics d;
  EXPECT_FALSE(test::registry().validate(config.node(), {}, d));
  EXPECT_NE(d.to_string().find("missing required key \"Bell Crank\""), std::string::npos) << d.to_string();
}

}  // namespace
}  // namespace motive
