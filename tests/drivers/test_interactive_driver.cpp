// Driver InteractiveDriver through the registry (configs/drivers/
// InteractiveDriver.json: steering 1.5 1/s, centring 3 1/s, throttle 2 1/s,
// braking 4 1/s): a held key's ramps against their hand integration,
// the self-centring of a released wheel, no operator holding full brake,
// the gear passed on, checkpoints, and bad rates refused at config read.
#include "support/subsystem_loader.h"
#include "support/temp_dir.h"
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "motive/plugin_api/driver_command.h"

namespace motive {
namespace {

namespace fs = std::filesystem;
using test_loader::Loaded;
using test_loader::load;

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs" / "drivers";
constexpr double kStep = 0.002;  // s, the DLC's vehicle step

DriverInputs command(double steering, double throttle, double braking) {
  DriverInputs c;
  c.steering = steering, c.throttle = throttle, c.braking = braking;
  return c;
}

// synchronizes at t = k h for k in [k0, k1), returning the last inputs
DriverInputs hold(DriverSubsystem& d, const DriverInputs& c, int k0, int k1) {
  for (int k = k0; k < k1; ++k) {
    const Status s = d.synchronize(k * kStep, c);
    EXPECT_TRUE(s.ok) << s.message;
  }
  return d.inputs();
}

TEST(InteractiveDriverPlugin, HeldKeysRampAtTheFileRates) {
  const Loaded l = load({kConfigs}, "InteractiveDriver.json");
  ASSERT_NE(l.driver(), nullptr) << l.messages;
  EXPECT_EQ(l.messages.find("warning"), std::string::npos) << l.messages;
  DriverSubsystem& d = *l.driver();
  // at rest: full brake, as a parked vehicle
  EXPECT_EQ(d.inputs().braking, 1.0);
  EXPECT_EQ(d.inputs().throttle, 0.0);
  // left held, 60 % throttle, brake released, from t = 0; by hand, each
  // input moves by rate * t until it reaches the command:
  //   steering min(1, 1.5 t), throttle min(0.6, 2 t), braking max(0, 1 - 4 t)
  const DriverInputs c = command(1, 0.6, 0);
  for (int k = 0; k <= 400; ++k) {
    ASSERT_TRUE(d.synchronize(k * kStep, c).ok);
    const double t = k * kStep;
    const DriverInputs in = d.inputs();
    ASSERT_NEAR(in.steering, std::min(1.0, 1.5 * t), 1e-12) << "t = " << t;
    ASSERT_NEAR(in.throttle, std::min(0.6, 2.0 * t), 1e-12) << "t = " << t;
    ASSERT_NEAR(in.braking, std::max(0.0, 1.0 - 4.0 * t), 1e-12) << "t = " << t;
  }
  // at t = 0.5 s: 0.75 of full lock; full lock from 2/3 s
  EXPECT_EQ(hold(d, c, 401, 402).steering, 1.0);
}

TEST(InteractiveDriverPlugin, AReleasedWheelCentresAtTheCentringRate) {
  const Loaded l = load({kConfigs}, "InteractiveDriver.json");
  ASSERT_NE(l.driver(), nullptr) << l.messages;
  DriverSubsystem& d = *l.driver();
  const DriverInputs left = command(1, 0, 0), released = command(0, 0, 0), right = command(-1, 0, 0);
  // full lock at 2/3 s; held to step 500 (t = 1 s)
  EXPECT_NEAR(hold(d, left, 0, 501).steering, 1.0, 1e-12);
  // released at t1 = 1 s: 1 - 3 (t - t1), at centre 1/3 s later, and stays
  for (int k = 501; k <= 800; ++k) {
    ASSERT_TRUE(d.synchronize(k * kStep, released).ok);
    ASSERT_NEAR(d.inputs().steering, std::max(0.0, 1.0 - 3.0 * (k * kStep - 1.0)), 1e-9) << "step " << k;
  }
  EXPECT_EQ(d.inputs().steering, 0.0);
  // turned left again, then right at once: back to centre at 3 1/s (the
  // step that would cross the centre stops on it), then on to the right
  // at the steering rate: 1/3 s + 2/3 s
  hold(d, left, 801, 1301);  // t = 1.6 .. 2.6 s: full lock again
  ASSERT_NEAR(d.inputs().steering, 1.0, 1e-12);
  const int k_turn = 1301;   // t = 2.602 s, the first step commanded right
  // centre: after ceil(1 / (3 h)) = 167 steps (166 leave 1 - 0.996 of lock)
  const int k_centre = k_turn + 166;
  EXPECT_NEAR(hold(d, right, k_turn, k_centre).steering, 1.0 - 3.0 * kStep * 166, 1e-9);
  EXPECT_EQ(hold(d, right, k_centre, k_centre + 1).steering, 0.0);
  // then 1.5 1/s to the right lock, reached after 2/3 s
  for (int k = k_centre + 1; k <= k_centre + 400; ++k) {
    ASSERT_TRUE(d.synchronize(k * kStep, right).ok);
    ASSERT_NEAR(d.inputs().steering, std::max(-1.0, -1.5 * kStep * (k - k_centre)), 1e-9) << "step " << k;
  }
}

TEST(InteractiveDriverPlugin, NoOperatorHoldsFullBrakeAndTheGearPassesOn) {
  const Loaded l = load({kConfigs}, "InteractiveDriver.json");
  ASSERT_NE(l.driver(), nullptr) << l.messages;
  DriverSubsystem& d = *l.driver();
  // driven off, then the operator leaves: the brake comes on at 4 1/s
  const DriverInputs go = command(0, 1, 0);
  EXPECT_EQ(hold(d, go, 0, 501).braking, 0.0);
  const DriverInputs nobody = driver_command::no_operator();
  EXPECT_EQ(nobody.throttle, 0.0);
  EXPECT_EQ(nobody.braking, 1.0);
  EXPECT_NEAR(hold(d, nobody, 501, 625).braking, 4.0 * kStep * 124, 1e-9);  // 124 steps after t = 1 s
  EXPECT_EQ(hold(d, nobody, 625, 800).braking, 1.0);
  EXPECT_EQ(d.inputs().throttle, 0.0);
  // a gear asked for is passed on and held; kKeepGear keeps it
  EXPECT_EQ(d.inputs().gear, DriverInputs::kKeepGear);
  DriverInputs second = go;
  second.gear = 2;
  EXPECT_EQ(hold(d, second, 800, 801).gear, 2);
  EXPECT_EQ(hold(d, go, 801, 802).gear, 2);
}

TEST(InteractiveDriverPlugin, ACheckpointResumesTheRamp) {
  const Loaded l = load({kConfigs}, "InteractiveDriver.json");
  ASSERT_NE(l.driver(), nullptr) << l.messages;
  DriverSubsystem& d = *l.driver();
  const DriverInputs c = command(1, 0.6, 0);
  hold(d, c, 0, 100);  // t = 0.198 s
  std::vector<double> saved(static_cast<std::size_t>(d.num_states()));
  d.save_state(saved.data());
  hold(d, command(-1, 0, 1), 100, 300);  // elsewhere
  d.restore_state(saved.data());
  // the ramp goes on from t = 0.198 s as if nothing happened: 1.5 t at t = 0.3 s
  EXPECT_NEAR(hold(d, c, 100, 151).steering, 1.5 * 0.3, 1e-12);
}

TEST(InteractiveDriverPlugin, BadRatesAreRefusedNamingTheKey) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "motive_interactive_driver";
  fs::create_directories(dir);
  std::ofstream(dir / "driver.json") << R"({"Type": "Driver", "Template": "InteractiveDriver",
    "Steering Rate [1/s]": -2, "Braking Rate [1/s]": "fast"})";
  const Loaded l = load({dir}, "driver.json");
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("driver.json"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("/Steering Rate [1~1s]"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("/Braking Rate [1~1s]"), std::string::npos) << l.messages;
}

}  // namespace
}  // namespace motive
