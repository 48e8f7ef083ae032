// TrackDriveline TrackDrivelineBDS on two sprocket axle shafts of a fixed
// chassis.  References (Chrono's ChTrackDrivelineBDS, release 9/10, worked
// by hand): driveshaft -> conical gear of ratio g (box at -g times the
// driveshaft) -> open differential (box at the mean of the axles), so
//   - kinematics: w_ds = -(w_L + w_R) / (2 g);
//   - statics (axles held): each axle carries T / (2 g);
//   - dynamics (free axles, coordinates w_L, w_R): the mass matrix is
//     diag(J_L, J_R) + c [[1, 1], [1, 1]], c = J_box / 4 + J_ds / (4 g^2), the
//     generalized forces -T / (2 g) on each plus any axle's own torque;
//   - locked differential (limit L), left held, right free: the right axle
//     stays while T / (2 g) <= L, else accelerates at
//     (L - T / (2 g)) / (J_R + c);
//   - steering by braking (CombineDriverInputs): left brake b + max(s, 0),
//     right brake b + max(-s, 0), each kept in [0, 1].
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "tracks/track_drive_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;
using test::LoadedConfig;
using test::TrackDrivelineRig;

const std::string kInline = R"json({
  "Name": "BDS",
  "Type": "TrackDriveline",
  "Template": "TrackDrivelineBDS",
  "Driveshaft Inertia": 0.5,
  "Differential Box Inertia": 0.6,
  "Conical Gear Ratio": RATIO EXTRA
})json";

std::string config(const std::string& ratio = "0.4", const std::string& extra = "") {
  return test::with(test::with(kInline, "RATIO", ratio), "EXTRA", extra);
}

constexpr double kJds = 0.5, kJbox = 0.6;

std::array<double, 2> held(const LoadedConfig& cfg, double T) {
  TrackDrivelineRig rig;
  rig.build(cfg, {2.0, 2.0});
  if (::testing::Test::HasFatalFailure()) return {};
  const ConstraintId hl = rig.hold(rig.axle[0]), hr = rig.hold(rig.axle[1]);
  rig.run(20, 1e-3, {{rig.driveshaft(), T}});
  EXPECT_NEAR(rig.speed(rig.driveshaft()), 0, 1e-12);
  return {rig.multiplier(hl), rig.multiplier(hr)};  // the driveline's torques on the axles
}

TEST(TrackDrivelineBDS, HeldAxlesEachCarryTOverTwoG) {
  for (double g : {0.4, 0.5, 0.2}) {
    SCOPED_TRACE(g);
    InlineConfig in(config(std::to_string(g)));
    const double T = 300;
    const auto t = held(*in.config, T);
    EXPECT_NEAR(t[0], -T / (2 * g), 1e-9 * T);  // driving forward
    EXPECT_NEAR(t[1], -T / (2 * g), 1e-9 * T);
  }
}

TEST(TrackDrivelineBDS, FreeAxlesFollowTheConicalGearAndOpenDifferential) {
  const double g = 0.4, T = 60, tau = 8, J_L = 15, J_R = 25;
  InlineConfig in(config("0.4"));
  TrackDrivelineRig rig;
  rig.build(*in.config, {J_L, J_R});
  if (HasFatalFailure()) return;
  const double h = 1e-3;
  const std::vector<std::pair<ShaftId, double>> loads = {{rig.driveshaft(), T}, {rig.axle[0], tau}};
  rig.run(100, h, loads);
  const double wl = rig.speed(rig.axle[0]), wr = rig.speed(rig.axle[1]);
  rig.run(100, h, loads);
  const double c = kJbox / 4 + kJds / (4 * g * g);
  Eigen::Matrix2d M;
  M << J_L + c, c, c, J_R + c;
  const Eigen::Vector2d acc = M.inverse() * Eigen::Vector2d(-T / (2 * g) + tau, -T / (2 * g));
  EXPECT_NEAR((rig.speed(rig.axle[0]) - wl) / (100 * h), acc[0], 1e-9);
  EXPECT_NEAR((rig.speed(rig.axle[1]) - wr) / (100 * h), acc[1], 1e-9);
  EXPECT_NEAR(rig.speed(rig.driveshaft()), -(rig.speed(rig.axle[0]) + rig.speed(rig.axle[1])) / (2 * g), 1e-12);
  EXPECT_GT(rig.speed(rig.driveshaft()), 0);
}

// One sprocket held (braked to a stop), the other free: open, it turns at
// twice the box speed with the full T / (2 g); locked, the lock holds it up
// to its limit and slips beyond.
TEST(TrackDrivelineBDS, LockedDifferentialHoldsUpToItsLimit) {
  const double g = 0.5, J_R = 10, L = 100;
  const double c = kJbox / 4 + kJds / (4 * g * g);
  struct Case {
    bool locked;
    double T;
    double acc;
  };
  const Case cases[] = {
      {false, 80, -80 / (J_R + c)},
      {true, 80, 0.0},
      {true, 300, (L - 300) / (J_R + c)},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(std::string(k.locked ? "locked " : "open ") + std::to_string(k.T));
    InlineConfig in(config("0.5", k.locked ? ", \"Differential Locked\": true" : ""));
    TrackDrivelineRig rig;
    rig.build(*in.config, {5.0, J_R});
    if (HasFatalFailure()) return;
    rig.hold(rig.axle[0]);
    const double h = 1e-3;
    rig.run(50, h, {{rig.driveshaft(), k.T}});
    const double w = rig.speed(rig.axle[1]);
    rig.run(100, h, {{rig.driveshaft(), k.T}});
    EXPECT_NEAR((rig.speed(rig.axle[1]) - w) / (100 * h), k.acc, 1e-9);
  }
}

TEST(TrackDrivelineBDS, SteersByBrakingTheInnerSide) {
  InlineConfig in(config());
  const SubsystemPtr s = test::instantiate(*in.config, "TrackDriveline");
  ASSERT_TRUE(s);
  const auto& d = static_cast<const TrackDrivelineSubsystem&>(*s);
  struct Case {
    double braking, steering, left, right;
  };
  const Case cases[] = {
      {0, 0, 0, 0},        {0, 0.3, 0.3, 0},     {0, -0.3, 0, 0.3},   {0.2, 0.5, 0.7, 0.2},
      {0.2, -1, 0.2, 1},   {0.6, 0.7, 1, 0.6},   {1, -1, 1, 1},       {0.5, 0, 0.5, 0.5},
  };
  for (const Case& c : cases) {
    DriverInputs in;
    in.braking = c.braking;
    in.steering = c.steering;
    const auto out = d.brake_inputs(in);
    EXPECT_NEAR(out[0], c.left, 1e-15) << c.braking << " " << c.steering;
    EXPECT_NEAR(out[1], c.right, 1e-15) << c.braking << " " << c.steering;
  }
}

TEST(TrackDrivelineBDSCorpus, EveryFileLoadsAndCarriesTOverTwoG) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int built = 0;
  for (const std::string& rel : test::corpus_files("TrackDrivelineBDS")) {
    const LoadedConfig cfg(test::corpus_dir(), rel);
    SCOPED_TRACE(rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(cfg.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    const double g = cfg.value().find("Conical Gear Ratio")->number;
    const auto t = held(cfg, 1000);
    EXPECT_NEAR(t[0], -1000 / (2 * g), 1e-6);
    EXPECT_NEAR(t[1], -1000 / (2 * g), 1e-6);
    ++built;
  }
  EXPECT_GE(built, 2);  // M113, M113_RS
}

TEST(TrackDrivelineBDS, BadValuesAreRefusedNamingFileAndKey) {
  std::string m = test::refusal("bad_bds.json", config("0"));
  EXPECT_EQ(m.rfind("bad_bds.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Conical Gear Ratio: expected a number > 0 -, got 0"), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackDriveline TrackDrivelineBDS]"), std::string::npos) << m;
  m = test::refusal("bad_bds.json", config("0.5", ", \"Differential Locking Limit\": -1"));
  EXPECT_NE(m.find("/Differential Locking Limit: expected a number >= 0 N m, got -1"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
