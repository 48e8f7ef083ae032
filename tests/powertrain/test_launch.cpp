// Launch of Motive's HMMWV powertrain (configs/vehicles/hmmwv: EngineShafts
// and AutomaticTransmissionShafts, Chrono's numbers): at full throttle from
// rest the crankshaft's speed over the first 0.05 s follows a hand
// calculation from the files,
//   J dw/dt = T_map(w) + T_loss(w) - (w / K(0))^2,
// J the transmission file's "Motorshaft Inertia" (the crankshaft as
// Chrono's co-simulated powertrain integrates it: its engine shaft takes
// the transmission motorshaft's speed each step), T_map and T_loss the
// engine file's "Torque Map" and "Losses Map" read here from the file as
// written (rpm -> N m), K(0) the converter's capacity factor at stall (the
// turbine held by a heavy load barely turns in 0.05 s).  The block sits on
// a fixed chassis: mounted on a vehicle it turns with 1100 kg m^2 of
// chassis roll inertia, which changes the relative speed by < 0.1 %.
// The reference is integrated here with RK4 at 1e-5 s.
#include <gtest/gtest.h>

#include <cmath>

#include "powertrain_test_util.h"

namespace motive {
namespace {

using test::kRpm;

const std::filesystem::path kConfigs = std::filesystem::path(MOTIVE_SOURCE_DIR) / "configs";

TEST(HmmwvLaunch, CrankshaftRunsUpAsTheHandCalculation) {
  test::LoadedConfig ec(kConfigs, "vehicles/hmmwv/HMMWV_EngineShafts.yaml");
  test::LoadedConfig tc(kConfigs, "vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml");
  SubsystemPtr e = ec.instantiate(), t = tc.instantiate();
  ASSERT_TRUE(e) << ec.diagnostics().to_string();
  ASSERT_TRUE(t) << tc.diagnostics().to_string();
  auto& engine = static_cast<EngineSubsystem&>(*e);
  auto& transmission = static_cast<TransmissionSubsystem&>(*t);

  test::Rig rig(true);
  test::expect_ok(engine.initialize(rig.context()));
  const ShaftId load = rig.shaft("vehicle", 1e4);
  BuildContext ctx = rig.context();
  ctx.input_shaft = engine.crankshaft();
  ctx.output_shaft = load;
  test::expect_ok(transmission.initialize(ctx));
  rig.system.finalize();

  const double h = 1e-3, duration = 0.05;
  for (int i = 0; i < static_cast<int>(std::lround(duration / h)); ++i) {
    rig.system.clear_external_loads();
    test::expect_ok(engine.synchronize(rig.system.time(), {0, 1, 0, 0}));
    test::expect_ok(transmission.synchronize(rig.system.time(), {0, 1, 0, 0}));
    rig.system.step(h);
  }
  const double w_motive = rig.system.shaft(engine.crankshaft()).speed;

  // the hand calculation, from the files' numbers
  const auto torque = test::table_of(test::at(ec.value(), "Torque Map"));
  const auto losses = test::table_of(test::at(ec.value(), "Losses Map"));
  const ConfigValue& converter = test::at(tc.value(), "Torque Converter");
  const double K0 = test::interpolate(test::table_of(test::at(converter, "Capacity Factor Map")), 0.0);
  const double J = test::at(tc.value(), "Motorshaft Inertia").number;
  auto dwdt = [&](double w) {
    const double rpm = w / kRpm;
    return (test::interpolate(torque, rpm) + test::interpolate(losses, rpm) - (w / K0) * (w / K0)) / J;
  };
  double w = 0;
  const double dt = 1e-5;
  for (int i = 0; i < static_cast<int>(std::lround(duration / dt)); ++i) {
    const double k1 = dwdt(w), k2 = dwdt(w + 0.5 * dt * k1), k3 = dwdt(w + 0.5 * dt * k2), k4 = dwdt(w + dt * k3);
    w += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  // the mean acceleration over the 0.05 s, within 5 %
  EXPECT_NEAR(w_motive / duration, w / duration, 0.05 * w / duration)
      << "Motive " << w_motive / kRpm << " rpm, hand calculation " << w / kRpm << " rpm at 0.05 s";
}

}  // namespace
}  // namespace motive
