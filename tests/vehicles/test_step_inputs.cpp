// Runs that survive abrupt inputs (issue 17): the HMMWV at 12 m/s gets a
// full steering step to the right in one step, then from full right to full
// left in one step, or full braking in one step, in both integrator modes.
// Before the kernel's step control (System::step takes a step whose Newton
// iteration fails again as two halves; fast mode first retries with Newton's
// iterations), such a step diverged: kinetic energy 1.3e12 J within 90 ms.
// References: conservation of energy (coasting or braking, nothing may speed
// the vehicle up: the forward speed stays below its speed before the step),
// and a vehicle that stays on its wheels on flat ground (roll far below the
// HMMWV's rollover angle, the chassis never lifted off its ride height).
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";

struct Case {
  const char* name;
  const char* mode;
  const char* data;  // DataDriver rows: time, steering, throttle, braking
};

// steps at 0.5 s (and 1.5 s) within 0.1 ms, inside one 2 ms step
constexpr const char* kSteering = "0 0 0 0\n0.5 0 0 0\n0.5001 -1 0 0\n1.5 -1 0 0\n1.5001 1 0 0\n10 1 0 0\n";
constexpr const char* kBraking = "0 0 0 0\n0.5 0 0 0\n0.5001 0 0 1\n10 0 0 1\n";

class StepInputs : public testing::TestWithParam<Case> {};

TEST_P(StepInputs, TheRunSurvivesWithoutGainingEnergyOrLeavingItsWheels) {
  const Case& k = GetParam();
  const fs::path dir = fs::path(test_support::process_temp_dir()) / (std::string("step_") + k.name + "_" + k.mode);
  fs::create_directories(dir);
  std::ofstream(dir / "inputs.txt") << k.data;
  std::ofstream(dir / "inputs.json")
      << R"({"Name": "steps", "Type": "Driver", "Template": "DataDriver", "Data File": "inputs.txt"})";
  std::ofstream(dir / "scenario.yaml") << "Name: step inputs\n"
                                       << "Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml\n"
                                       << "Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n"
                                       << "Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml\n"
                                       << "Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml\n"
                                       << "Terrain Input File: terrain/flat_1km.yaml\n"
                                       << "Driver Input File: " << (dir / "inputs.json").string() << "\n"
                                       << "Initial Location [m]: [-100, 0, 0.57]\n"
                                       << "Initial Forward Speed [m/s]: 12\n"
                                       << "Duration [s]: 3\n"
                                       << "Output:\n  Rate [Hz]: 500\n"
                                       << "Integrator:\n  Mode: " << k.mode << "\n";
  ASSERT_EQ(test::run_scenario(dir / "scenario.yaml", dir, "out.csv", "--data-root " + kConfigs.string()), 0)
      << test::slurp(dir / "out.csv.log");
  const test::Csv c = test::read_csv(dir / "out.csv");
  const int t = c.column("t"), v = c.column("forward_speed"), roll = c.column("roll"), z = c.column("z");
  double v_before = 0, z_ride = 0, v_after = 0, roll_max = 0, z_max = 0;
  for (const auto& r : c.rows) {
    if (r[t] < 0.5) v_before = r[v], z_ride = r[z];
    // the step's own row may carry the impulse of the snap; from 20 ms on
    // nothing may have sped the vehicle up
    if (r[t] > 0.52) v_after = std::max(v_after, r[v]);
    roll_max = std::max(roll_max, std::abs(r[roll]));
    z_max = std::max(z_max, r[z]);
  }
  ASSERT_GT(c.rows.back()[t], 2.99);
  EXPECT_LT(v_after, v_before) << k.name;
  EXPECT_LT(roll_max, 0.15);          // rad; rollover needs about 0.6
  EXPECT_LT(z_max, z_ride + 0.05);    // m: never thrown off the ground
  if (std::string(k.name) == "braking") {
    EXPECT_LT(std::abs(c.rows.back()[v]), 0.1);  // stopped
  }
}

INSTANTIATE_TEST_SUITE_P(Hmmwv12ms, StepInputs,
                         testing::Values(Case{"steering", "newton", kSteering}, Case{"steering", "fast", kSteering},
                                         Case{"braking", "newton", kBraking}, Case{"braking", "fast", kBraking}),
                         [](const testing::TestParamInfo<Case>& i) {
                           return std::string(i.param.name) + "_" + i.param.mode;
                         });

}  // namespace
