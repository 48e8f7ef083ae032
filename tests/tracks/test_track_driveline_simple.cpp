// TrackDriveline SimpleTrackDriveline on two sprocket axle shafts.  The
// references are Chrono's equations worked by hand (ChSimpleTrackDriveline,
// release 9/10): for a transmission torque T and axle speeds w_L, w_R,
//   - the driveshaft turns at -(w_L + w_R) / 2 (positive driving forward);
//   - the slower sprocket takes B / (1 + B) T, the faster T / (1 + B), the
//     bias B = 1 for |w_L - w_R| <= 0.25 rad/s, "Differential Max Bias" above
//     0.5 rad/s, 4 (B_max - 1) d + 2 - B_max between;
//   - steering s > 0 scales the left torque by 1 - s (1 - 2 s in gyration
//     mode), s < 0 the right one by 1 + s (1 + 2 s);
//   - both brakes get the driver's braking.
// With both axles held at constant speeds the driveshaft does not
// accelerate, so the torque it passes on is T and each hold's torque is
// that side's share.  With free axles (inertias J_L, J_R, driveshaft J_ds)
// the accelerations are, for shares a_L, a_R:
//   lambda (1 + J_ds (a_L / J_L + a_R / J_R) / 2) = T,
//   dw_L/dt = -a_L lambda / J_L,  dw_R/dt = -a_R lambda / J_R.
#include <gtest/gtest.h>

#include <cmath>

#include "tracks/track_drive_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;
using test::LoadedConfig;
using test::TrackDrivelineRig;

const std::string kInline = R"json({
  "Name": "D",
  "Type": "TrackDriveline",
  "Template": "SimpleTrackDriveline",
  "Differential Max Bias": BIAS GYRATION
})json";

std::string config(const std::string& bias = "1.0", bool gyration = false) {
  return test::with(test::with(kInline, "BIAS", bias), "GYRATION", gyration ? ", \"Gyration Mode\": true" : "");
}

constexpr double kDriveshaftInertia = 0.5;  // kg m^2, the plugin's (its header comment)

// Both axles held at the given speeds, T on the driveshaft, the driver's
// steering s: the two hold torques (left, right), driving forward negative.
std::array<double, 2> held(const LoadedConfig& cfg, double T, double s, std::array<double, 2> w = {0, 0}) {
  TrackDrivelineRig rig;
  rig.build(cfg, {2.0, 2.0}, w);
  if (::testing::Test::HasFatalFailure()) return {};
  const ConstraintId hl = rig.hold(rig.axle[0], w[0]), hr = rig.hold(rig.axle[1], w[1]);
  rig.inputs.steering = s;
  rig.run(20, 1e-3, {{rig.driveshaft(), T}});
  EXPECT_NEAR(rig.speed(rig.driveshaft()), -(w[0] + w[1]) / 2, 1e-12);
  // a hold's multiplier is the driveline's torque on its shaft
  return {rig.multiplier(hl), rig.multiplier(hr)};
}

TEST(SimpleTrackDriveline, EvenSplitStraightAhead) {
  InlineConfig in(config());
  const double T = 800;
  const auto t = held(*in.config, T, 0);
  // -T/2 on each, driving forward
  EXPECT_NEAR(t[0], -T / 2, 1e-9 * T);
  EXPECT_NEAR(t[1], -T / 2, 1e-9 * T);
}

TEST(SimpleTrackDriveline, SteeringScalesTheInnerSprocketsTorque) {
  const double T = 800;
  struct Case {
    double s;
    bool gyration;
    double left, right;  // shares of T
  };
  const Case cases[] = {
      {0.5, false, 0.25, 0.5},   {-0.5, false, 0.5, 0.25}, {1.0, false, 0.0, 0.5}, {-0.2, false, 0.5, 0.4},
      {0.75, true, -0.25, 0.5},  {-1.0, true, 0.5, -0.5},  {0.25, true, 0.25, 0.5},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE("steering " + std::to_string(c.s) + (c.gyration ? " gyration" : ""));
    InlineConfig in(config("1.0", c.gyration));
    const auto t = held(*in.config, T, c.s);
    EXPECT_NEAR(t[0], -c.left * T, 1e-9 * T);
    EXPECT_NEAR(t[1], -c.right * T, 1e-9 * T);
  }
}

// Held at different speeds: the slower (smaller |w|) sprocket takes
// B / (1 + B) of T, B from the speed difference as Chrono ramps it.
TEST(SimpleTrackDriveline, BiasFollowsChronosRampOfTheSpeedDifference) {
  const double T = 600, B_max = 3;
  InlineConfig in(config("3.0"));
  struct Case {
    std::array<double, 2> w;
    double bias;
  };
  const Case cases[] = {
      {{-1.0, -1.2}, 1.0},                                // d = 0.2: open
      {{-1.0, -1.375}, 4 * (B_max - 1) * 0.375 + 2 - B_max},  // d = 0.375: 2
      {{-2.0, -1.3}, B_max},                              // d = 0.7, right slower
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::to_string(c.w[0]) + " " + std::to_string(c.w[1]));
    const auto t = held(*in.config, T, 0, c.w);
    const bool left_slow = std::abs(c.w[0]) < std::abs(c.w[1]);
    const double slow = c.bias / (1 + c.bias) * T, fast = T / (1 + c.bias);
    EXPECT_NEAR(t[0], -(left_slow ? slow : fast), 1e-9 * T);
    EXPECT_NEAR(t[1], -(left_slow ? fast : slow), 1e-9 * T);
  }
  EXPECT_NEAR(4 * (B_max - 1) * 0.375 + 2 - B_max, 2.0, 1e-15);
}

struct FreeResult {
  double acc_left, acc_right;  // rad/s^2 over the last window
  double driveshaft_speed, mean_speed;
};

FreeResult run_free(const LoadedConfig& cfg, double T, double s, double J_L, double J_R) {
  TrackDrivelineRig rig;
  rig.build(cfg, {J_L, J_R});
  if (::testing::Test::HasFatalFailure()) return {};
  rig.inputs.steering = s;
  const double h = 1e-3;
  rig.run(200, h, {{rig.driveshaft(), T}});
  const double wl = rig.speed(rig.axle[0]), wr = rig.speed(rig.axle[1]);
  rig.run(100, h, {{rig.driveshaft(), T}});
  FreeResult r;
  r.acc_left = (rig.speed(rig.axle[0]) - wl) / (100 * h);
  r.acc_right = (rig.speed(rig.axle[1]) - wr) / (100 * h);
  r.driveshaft_speed = rig.speed(rig.driveshaft());
  r.mean_speed = -(rig.speed(rig.axle[0]) + rig.speed(rig.axle[1])) / 2;
  return r;
}

// Free axles straight ahead (open, their speeds stay within 0.25 rad/s of
// each other for equal inertias) and while steering (the correction's lag
// has died out after 200 steps): the accelerations of the header's closed
// form, and the driveshaft at the mean speed.
TEST(SimpleTrackDriveline, FreeAxlesAccelerateAsTheClosedForm) {
  InlineConfig in(config());
  const double T = 50, J = 20;
  for (double s : {0.0, 0.4, -0.7}) {
    SCOPED_TRACE("steering " + std::to_string(s));
    const double aL = 0.5 * (s > 0 ? 1 - s : 1), aR = 0.5 * (s < 0 ? 1 + s : 1);
    const double lambda = T / (1 + kDriveshaftInertia * (aL / J + aR / J) / 2);
    const FreeResult r = run_free(*in.config, T, s, J, J);
    EXPECT_NEAR(r.acc_left, -aL * lambda / J, 1e-9);
    EXPECT_NEAR(r.acc_right, -aR * lambda / J, 1e-9);
    EXPECT_NEAR(r.driveshaft_speed, r.mean_speed, 1e-12);
    EXPECT_GT(r.driveshaft_speed, 0);
  }
}

TEST(SimpleTrackDriveline, BothBrakesGetTheDriversBraking) {
  InlineConfig in(config());
  const SubsystemPtr s = test::instantiate(*in.config, "TrackDriveline");
  ASSERT_TRUE(s);
  const auto& d = static_cast<const TrackDrivelineSubsystem&>(*s);
  for (double b : {0.0, 0.3, 1.0})
    for (double st : {-1.0, -0.4, 0.0, 0.6, 1.0}) {
      DriverInputs in;
      in.braking = b;
      in.steering = st;
      const auto out = d.brake_inputs(in);
      EXPECT_EQ(out[0], b);
      EXPECT_EQ(out[1], b);
    }
}

TEST(SimpleTrackDrivelineCorpus, EveryFileLoadsAndSplitsEvenly) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int built = 0;
  for (const std::string& rel : test::corpus_files("SimpleTrackDriveline")) {
    const LoadedConfig cfg(test::corpus_dir(), rel);
    SCOPED_TRACE(rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(cfg.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    const auto t = held(cfg, 1000, 0);
    EXPECT_NEAR(t[0], -500, 1e-6);
    EXPECT_NEAR(t[1], -500, 1e-6);
    ++built;
  }
  EXPECT_GE(built, 3);  // M113, M113_RS, Marder
}

TEST(SimpleTrackDriveline, BiasBelowOneIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_driveline.json", config("0.5"));
  EXPECT_EQ(m.rfind("bad_driveline.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Differential Max Bias: expected a number >= 1 -, got 0.5"), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackDriveline SimpleTrackDriveline]"), std::string::npos) << m;
}

TEST(SimpleTrackDriveline, NeedsTheTwoSprocketAxles) {
  InlineConfig in(config());
  const SubsystemPtr s = test::instantiate(*in.config, "TrackDriveline");
  ASSERT_TRUE(s);
  System sys;
  const Status st = s->initialize(BuildContext{sys});
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("needs the two sprocket axles"), std::string::npos) << st.message;
}

}  // namespace
}  // namespace motive
