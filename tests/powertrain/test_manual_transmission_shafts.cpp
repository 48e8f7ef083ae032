// Transmission ManualTransmissionShafts (Chrono's ChManualTransmissionShafts)
// against hand calculations from the file's numbers: with the clutch
// engaged a crankshaft torque T below the clutch limit reaches the held
// driveshaft as T / ratio in every gear the driver selects (reverse
// included, with its sign); with the pedal down it transmits nothing and the
// crankshaft runs up as T / (I_crank + I_motorshaft); a half-pressed pedal
// slips at half the limit; neutral transmits nothing; the driver's gear
// command selects gears and ignores gears the box lacks; ratios of the
// wrong sign are refused naming file and key; both corpus files build and
// drive a load.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "powertrain_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;

// Chrono's Sedan_ManualTransmissionShafts.json, comments and all.
const std::string kManual = R"json({
  "Name": "MT", "Type": "Transmission", "Template": "ManualTransmissionShafts",
  "Transmission Block Inertia": 10.5, // connection to chassis
  "Input Shaft Inertia": 0.05,
  "Motorshaft Inertia": 0.05, // connection to engine
  "Driveshaft Inertia": 0.05, // connection to driveline
  "Clutch Torque Limit": 500,
  "Gear Box": {
    "Forward Gear Ratios": [ 0.265, 0.489, 0.784, 1.063, 1.276, 1.499 ],
    "Reverse Gear Ratio": -0.333
  }
})json";

std::string with(std::string text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
  return text;
}

// The gearbox on a fixed chassis between a crankshaft stand-in (0.5 kg m^2,
// torque T) and a driveshaft that a speed motor holds at `w_out`.
struct Bench {
  InlineConfig config;
  SubsystemPtr subsystem;
  test::Rig rig;
  ShaftId crank, load;
  ConstraintId hold;
  static constexpr double kCrankInertia = 0.5;

  explicit Bench(const std::string& text, double w_out = 0) : config(text) {
    subsystem = config.config->instantiate();
    EXPECT_TRUE(subsystem) << config.config->diagnostics().to_string();
    if (!subsystem) return;
    crank = rig.shaft("crank", kCrankInertia);
    load = rig.shaft("load", 1.0, false, w_out);
    BuildContext ctx = rig.context();
    ctx.input_shaft = crank;
    ctx.output_shaft = load;
    test::expect_ok(subsystem->initialize(ctx));
    hold = rig.system.add_shaft_speed_motor("hold", load, std::nullopt, TimeFunction::constant(w_out));
    rig.system.finalize();
  }
  TransmissionSubsystem& transmission() { return static_cast<TransmissionSubsystem&>(*subsystem); }
  void run(int n, double T, DriverInputs in) {
    for (int i = 0; i < n; ++i) {
      rig.system.clear_external_loads();
      rig.system.add_shaft_torque(crank, T);
      test::expect_ok(subsystem->synchronize(rig.system.time(), in));
      rig.system.step(1e-3);
    }
  }
  // the torque on the driveshaft from the gearbox: what the motor holds
  // against (its force on the shaft is -lambda)
  double driveshaft_torque() const { return rig.system.multipliers(hold).at(0); }
};

TEST(ManualTransmissionShafts, EngagedClutchPassesTOverRatioInEveryGear) {
  const double T = 200;  // below the 500 N m limit
  const double ratios[] = {-0.333, 0, 0.265, 0.489, 0.784, 1.063, 1.276, 1.499};
  for (int gear = -1; gear <= 6; ++gear) {
    if (gear == 0) continue;
    SCOPED_TRACE("gear " + std::to_string(gear));
    Bench b(kManual, 20);
    if (!b.subsystem) return;
    DriverInputs in;
    in.throttle = 1;
    in.gear = gear;
    b.run(300, T, in);
    const double r = ratios[gear + 1];
    EXPECT_EQ(b.transmission().current_gear(), gear);
    EXPECT_NEAR(b.transmission().current_ratio(), r, 1e-15);
    // locked clutch: the crankshaft turns at the driveshaft speed over the ratio
    EXPECT_NEAR(b.rig.system.shaft(b.crank).speed, 20 / r, 1e-6 * std::abs(20 / r));
    EXPECT_NEAR(std::abs(b.rig.system.multipliers(b.hold).at(0)), T / std::abs(r), 1e-6 * T / std::abs(r));
    // the torque drives the driveshaft the way the gear turns it
    EXPECT_EQ(std::signbit(b.driveshaft_torque()), gear < 0) << b.driveshaft_torque();
  }
}

TEST(ManualTransmissionShafts, PedalDownTransmitsNoTorque) {
  Bench b(kManual, 20);
  if (!b.subsystem) return;
  DriverInputs in;
  in.throttle = 1;
  in.clutch = 1;  // pedal down
  in.gear = 2;
  b.run(100, 200, in);
  const double w0 = b.rig.system.shaft(b.crank).speed;
  b.run(100, 200, in);
  EXPECT_NEAR(b.rig.system.multipliers(b.hold).at(0), 0, 1e-9);
  // the crankshaft carries the motorshaft alone: T / (0.5 + 0.05)
  EXPECT_NEAR((b.rig.system.shaft(b.crank).speed - w0) / 0.1, 200 / 0.55, 1e-6 * 200 / 0.55);
  auto& mt = static_cast<TransmissionSubsystem&>(*b.subsystem);
  EXPECT_EQ(mt.current_gear(), 2);
}

TEST(ManualTransmissionShafts, HalfPedalSlipsAtHalfTheLimit) {
  Bench b(kManual, 20);
  if (!b.subsystem) return;
  DriverInputs in;
  in.clutch = 0.5;
  in.gear = 1;
  const double T = 400;  // more than 0.5 x 500 N m: the clutch slips
  b.run(300, T, in);
  EXPECT_NEAR(std::abs(b.rig.system.multipliers(b.hold).at(0)), 250 / 0.265, 1e-6 * 250 / 0.265);
  // the crankshaft runs away from the gear on the rest of the torque
  EXPECT_GT(b.rig.system.shaft(b.crank).speed, 20 / 0.265 + 1);
}

TEST(ManualTransmissionShafts, NeutralTransmitsNothingAndLeavesTheDriveshaftFree) {
  Bench b(kManual, 20);
  if (!b.subsystem) return;
  DriverInputs in;
  in.gear = 0;
  b.run(200, 200, in);
  EXPECT_EQ(b.transmission().current_gear(), 0);
  EXPECT_NEAR(b.rig.system.multipliers(b.hold).at(0), 0, 1e-9);
}

TEST(ManualTransmissionShafts, DriverGearCommandSelectsOnlyGearsTheBoxHas) {
  Bench b(kManual, 0);
  if (!b.subsystem) return;
  DriverInputs in;
  b.run(2, 0, in);
  EXPECT_EQ(b.transmission().current_gear(), 1);  // starts in first, as Chrono's
  in.gear = 4;
  b.run(2, 0, in);
  EXPECT_EQ(b.transmission().current_gear(), 4);
  EXPECT_NEAR(b.transmission().current_ratio(), 1.063, 1e-15);
  in.gear = DriverInputs::kKeepGear;
  b.run(2, 0, in);
  EXPECT_EQ(b.transmission().current_gear(), 4);
  for (int bad : {7, -2}) {
    in.gear = bad;
    b.run(2, 0, in);
    EXPECT_EQ(b.transmission().current_gear(), 4) << bad;
  }
  double state = 0;
  b.subsystem->save_state(&state);
  EXPECT_EQ(state, 4);
}

TEST(ManualTransmissionShafts, RatiosOfTheWrongSignAreRefusedNamingFileAndKey) {
  InlineConfig fwd(with(kManual, "0.784", "-0.784"));
  EXPECT_FALSE(fwd.config->instantiate());
  EXPECT_TRUE(fwd.config->diagnostics().contains("powertrain.json:")) << fwd.config->diagnostics().to_string();
  EXPECT_TRUE(fwd.config->diagnostics().contains("/Gear Box/Forward Gear Ratios/2"))
      << fwd.config->diagnostics().to_string();

  InlineConfig rev(with(kManual, "-0.333", "0.333"));
  EXPECT_FALSE(rev.config->instantiate());
  EXPECT_TRUE(rev.config->diagnostics().contains("/Gear Box/Reverse Gear Ratio")) << rev.config->diagnostics().to_string();

  InlineConfig clutch(with(kManual, "\"Clutch Torque Limit\": 500", "\"Clutch Torque Limit\": 0"));
  EXPECT_FALSE(clutch.config->instantiate());
  EXPECT_TRUE(clutch.config->diagnostics().contains("/Clutch Torque Limit")) << clutch.config->diagnostics().to_string();
}

// Both corpus files with Chrono's HMMWV simple engine on a fixed chassis,
// driving a 10 kg m^2 load in second gear: they validate without a
// diagnostic, build, and the load turns at the crankshaft speed times the
// file's second-gear ratio once the clutch has locked.
TEST(ManualTransmissionShafts, EveryCorpusFileBuildsAndDrivesALoad) {
  if (!std::filesystem::is_directory(test::corpus_dir())) GTEST_SKIP() << "no Chrono vehicle data";
  int built = 0;
  for (const char* file : {"sedan/powertrain/Sedan_ManualTransmissionShafts.json",
                           "audi/json/audi_ManualTransmissionShafts.json"}) {
    SCOPED_TRACE(file);
    test::LoadedConfig tc(test::corpus_dir(), file);
    test::LoadedConfig ec(test::corpus_dir(), "hmmwv/powertrain/HMMWV_EngineSimple.json");
    SubsystemPtr t = tc.instantiate(), e = ec.instantiate();
    ASSERT_TRUE(t) << tc.diagnostics().to_string();
    ASSERT_TRUE(e) << ec.diagnostics().to_string();
    EXPECT_TRUE(tc.diagnostics().empty()) << tc.diagnostics().to_string();
    auto& engine = static_cast<EngineSubsystem&>(*e);
    test::Rig rig;
    test::expect_ok(engine.initialize(rig.context()));
    const ShaftId load = rig.shaft("load", 10);
    BuildContext ctx = rig.context();
    ctx.input_shaft = engine.crankshaft();
    ctx.output_shaft = load;
    test::expect_ok(t->initialize(ctx));
    rig.system.finalize();
    DriverInputs in;
    in.throttle = 0.3;
    in.gear = 2;
    for (int i = 0; i < 2000; ++i) {
      rig.system.clear_external_loads();
      test::expect_ok(engine.synchronize(rig.system.time(), in));
      test::expect_ok(t->synchronize(rig.system.time(), in));
      rig.system.step(1e-3);
    }
    const double r2 = test::at(test::at(tc.value(), "Gear Box"), "Forward Gear Ratios").elements().at(1).number;
    EXPECT_GT(rig.system.shaft(load).speed, 1);
    EXPECT_NEAR(rig.system.shaft(load).speed, r2 * rig.system.shaft(engine.crankshaft()).speed,
                1e-6 * rig.system.shaft(load).speed);
    ++built;
  }
  EXPECT_EQ(built, 2);
}

}  // namespace
}  // namespace motive
