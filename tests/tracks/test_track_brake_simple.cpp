// TrackBrake TrackBrakeSimple: a sprocket gear on a revolute to a fixed
// chassis, a torque about its spin axis.  References (by hand, from
// Newton's law for one rotating body of inertia J):
//   - below braking x "Maximum Torque" the brake holds the gear for 10 s,
//     without creep or chatter, and transmits the applied torque;
//   - above, the gear slips with (torque - braking x max) / J of angular
//     acceleration, the brake transmitting exactly braking x max;
//   - a gear spinning at w0 stops under full braking in w0 J / max and stays
//     stopped.
// Chrono's files load and build; bad values are refused naming file and key.
#include <gtest/gtest.h>

#include <cmath>

#include "tracks/track_drive_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;
using test::kGearSpin;
using test::LoadedConfig;
using test::SprocketBrakeRig;

const std::string kInline = R"json({
  "Name": "B",
  "Type": "TrackBrake",
  "Template": "TrackBrakeSimple",
  "Maximum Torque": MAX
})json";

std::string config(const std::string& max = "4000") { return test::with(kInline, "MAX", max); }

TEST(TrackBrakeSimple, HoldsBelowItsTorqueForTenSecondsWithoutCreep) {
  InlineConfig in(config());
  SprocketBrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  EXPECT_LT(rig.run(10.0, 1e-2, 0.5, 1999.0), 1e-9);  // capacity 2000 N m
  EXPECT_NEAR(rig.brake().torque(), 1999.0, 1e-6);
}

TEST(TrackBrakeSimple, SlipsAboveAtExactlyItsTorque) {
  InlineConfig in(config());
  SprocketBrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  const double t = 0.5;
  rig.run(t, 1e-3, 0.5, 2500.0);
  EXPECT_NEAR(rig.spin(), (2500.0 - 2000.0) / kGearSpin * t, 1e-6);
  EXPECT_NEAR(rig.brake().torque(), 2000.0, 1e-6);
}

TEST(TrackBrakeSimple, NoTorqueAtZeroBrakingAndInputsOutsideZeroOneAreClamped) {
  InlineConfig in(config());
  SprocketBrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  rig.run(0.5, 1e-3, 0.0, 10.0);
  EXPECT_NEAR(rig.spin(), 10.0 / kGearSpin * 0.5, 1e-9);
  EXPECT_NEAR(rig.brake().torque(), 0.0, 1e-9);
  // braking 3 brakes as 1: slips at the maximum under 5000 N m
  rig.run(0.5, 1e-3, 3.0, 5000.0);
  EXPECT_NEAR(rig.brake().torque(), 4000.0, 1e-6);
}

// Braking a spinning gear: it slows at max / J, stops at w0 J / max, and
// stays stopped.
TEST(TrackBrakeSimple, StopsASpinningGearInW0JOverTmax) {
  InlineConfig in(config("600"));
  SprocketBrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  const double h = 1e-3, w0 = 10;
  rig.spin_up(w0);
  const double t_stop = w0 * kGearSpin / 600.0;  // 0.05 s
  rig.run(t_stop / 2, h, 1.0, 0.0);
  EXPECT_NEAR(rig.spin(), w0 / 2, 1e-6);
  rig.run(t_stop / 2 - 2 * h, h, 1.0, 0.0);
  EXPECT_NEAR(rig.spin(), 2 * h * 600.0 / kGearSpin, 1e-6);  // still turning 2 steps before
  rig.run(4 * h, h, 1.0, 0.0);
  EXPECT_LT(std::abs(rig.spin()), 1e-9);
  EXPECT_LT(rig.run(2.0, h, 1.0, 0.0), 1e-9);
}

TEST(TrackBrakeSimpleCorpus, EveryFileLoadsAndHoldsJustBelowItsMaximum) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int built = 0;
  for (const std::string& rel : test::corpus_files("TrackBrakeSimple")) {
    const LoadedConfig cfg(test::corpus_dir(), rel);
    SCOPED_TRACE(rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(cfg.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    SprocketBrakeRig rig;
    rig.build(cfg);
    if (HasFatalFailure()) return;
    const double max = cfg.value().find("Maximum Torque")->number;
    EXPECT_LT(rig.run(0.05, 1e-3, 1.0, 0.99 * max), 1e-9);
    const double t = 0.05;
    rig.run(t, 1e-3, 1.0, 1.01 * max);  // slipping after a step or two
    const double w = rig.spin();
    rig.run(t, 1e-3, 1.0, 1.01 * max);
    EXPECT_NEAR((rig.spin() - w) / t, 0.01 * max / kGearSpin, 1e-9 * max);
    ++built;
  }
  EXPECT_GE(built, 3);  // M113, M113_RS, Marder
}

TEST(TrackBrakeSimple, NonPositiveTorqueIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_brake.json", config("-10"));
  EXPECT_EQ(m.rfind("bad_brake.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Maximum Torque: expected a number > 0 N m, got -10"), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackBrake TrackBrakeSimple]"), std::string::npos) << m;
}

TEST(TrackBrakeSimple, NeedsASprocketGear) {
  InlineConfig in(config());
  const SubsystemPtr s = test::instantiate(*in.config, "TrackBrake");
  ASSERT_TRUE(s);
  System sys;
  const Status st = s->initialize(BuildContext{sys});
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("needs a sprocket gear"), std::string::npos) << st.message;
}

}  // namespace
}  // namespace motive
