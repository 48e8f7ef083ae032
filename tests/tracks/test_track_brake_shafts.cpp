// TrackBrake TrackBrakeShafts: a sprocket gear on a revolute to a chassis, a
// torque about its spin axis.  References (by hand, Newton's law for
// rotating bodies):
//   - on a fixed chassis: holds below braking x "Maximum Torque" for 10 s,
//     slips above with (torque - braking x max) / J_gear, stops a gear
//     spinning at w0 in w0 J / max;
//   - on a chassis free to pitch (a revolute to the ground), a torque on the
//     gear from outside: locked, gear and chassis turn together at
//     T / (J_chassis + J_gear + "Shaft Inertia") (the brake shaft turns with
//     the chassis); open, the gear alone at T / J_gear and the chassis stays;
//     the gear-chassis brake keeps the relative spin zero while pitching.
// Chrono's files load and build; bad values are refused naming file and key.
#include <gtest/gtest.h>

#include <cmath>

#include "tracks/track_drive_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;
using test::kChassisPitch;
using test::kGearSpin;
using test::LoadedConfig;
using test::SprocketBrakeRig;

const std::string kInline = R"json({
  "Name": "B",
  "Type": "TrackBrake",
  "Template": "TrackBrakeShafts",
  "Maximum Torque": MAX,
  "Shaft Inertia": INERTIA
})json";

std::string config(const std::string& max = "4000", const std::string& inertia = "0.4") {
  return test::with(test::with(kInline, "MAX", max), "INERTIA", inertia);
}

TEST(TrackBrakeShafts, HoldsBelowItsTorqueForTenSecondsWithoutCreep) {
  InlineConfig in(config());
  SprocketBrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  EXPECT_LT(rig.run(10.0, 1e-2, 0.5, 1999.0), 1e-9);
  EXPECT_NEAR(rig.brake().torque(), 1999.0, 1e-6);
}

TEST(TrackBrakeShafts, SlipsAboveAtExactlyItsTorque) {
  InlineConfig in(config());
  SprocketBrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  const double t = 0.5;
  rig.run(t, 1e-3, 0.5, 2500.0);
  EXPECT_NEAR(rig.spin(), (2500.0 - 2000.0) / kGearSpin * t, 1e-6);
  EXPECT_NEAR(rig.brake().torque(), 2000.0, 1e-6);
}

TEST(TrackBrakeShafts, StopsASpinningGearInW0JOverTmax) {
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

// The brake shaft's inertia turns with the chassis: locked, the outside
// torque turns chassis, gear and brake shaft together.
TEST(TrackBrakeShafts, OnAPitchingChassisTheShaftInertiaTurnsWithTheChassis) {
  const double J_shaft = 7.0;
  InlineConfig in(config("4000", "7.0"));
  SprocketBrakeRig rig;
  rig.build(*in.config, true);
  if (HasFatalFailure()) return;
  const double T = 120, t = 0.5;
  const double relative = rig.run(t, 1e-3, 1.0, T, false);
  EXPECT_LT(relative, 1e-9);
  EXPECT_NEAR(rig.chassis_spin(), T / (kChassisPitch + kGearSpin + J_shaft) * t, 1e-9);
  EXPECT_NEAR(rig.brake().torque(), T * (kChassisPitch + J_shaft) / (kChassisPitch + kGearSpin + J_shaft), 1e-6);
}

TEST(TrackBrakeShafts, OpenTheGearTurnsAloneOnAPitchingChassis) {
  InlineConfig in(config("4000", "7.0"));
  SprocketBrakeRig rig;
  rig.build(*in.config, true);
  if (HasFatalFailure()) return;
  const double T = 120, t = 0.5;
  rig.run(t, 1e-3, 0.0, T, false);
  EXPECT_NEAR(rig.chassis_spin(), 0, 1e-9);
  EXPECT_NEAR(rig.spin(), T / kGearSpin * t, 1e-9);
}

TEST(TrackBrakeShaftsCorpus, EveryFileLoadsAndHoldsJustBelowItsMaximum) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int built = 0;
  for (const std::string& rel : test::corpus_files("TrackBrakeShafts")) {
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
    rig.run(0.05, 1e-3, 1.0, 1.01 * max);  // slipping after a step or two
    const double w = rig.spin();
    rig.run(0.05, 1e-3, 1.0, 1.01 * max);
    EXPECT_NEAR((rig.spin() - w) / 0.05, 0.01 * max / kGearSpin, 1e-9 * max);
    ++built;
  }
  EXPECT_GE(built, 3);  // M113, M113_RS, Marder
}

TEST(TrackBrakeShafts, BadValuesAreRefusedNamingFileAndKey) {
  std::string m = test::refusal("bad_brake.json", config("4000", "0"));
  EXPECT_EQ(m.rfind("bad_brake.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Shaft Inertia: expected a number > 0 kg m^2, got 0"), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackBrake TrackBrakeShafts]"), std::string::npos) << m;
  m = test::refusal("bad_brake.json", config("\"lots\""));
  EXPECT_NE(m.find("/Maximum Torque: expected a number > 0 N m"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
