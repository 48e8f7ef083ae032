// "Driver Input Rate Limits" (issue 17): the driver's inputs reach the
// vehicle through rate limits, as a real steering system and pedals do.  A
// DataDriver steps the steering from 0 to 1 at t = 1 s and the braking from
// 0 to 1 at t = 3 s; with limits of 2/s and 4/s the CSV's inputs (what the
// vehicle received) ramp at exactly those rates (reference: the ramp
// min(1, rate (t - t0 + h))); without the key they pass as they are.
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";

// The steering steps to 1 at 1 s, the braking to 1 at 3 s (1 ms ramps).
constexpr const char* kSteps = "0 0 0 0\n0.999 0 0 0\n1.0 1 0 0\n2.999 1 0 0\n3.0 1 0 1\n10 1 0 1\n";

test::Csv run(const fs::path& dir, const std::string& limits, int expected_exit = 0, const char* data = kSteps) {
  fs::create_directories(dir);
  std::ofstream(dir / "steps.txt") << data;
  std::ofstream(dir / "steps.json")
      << R"({"Name": "steps", "Type": "Driver", "Template": "DataDriver", "Data File": "steps.txt"})";
  std::ofstream(dir / "scenario.yaml") << "Name: input steps\n"
                                       << "Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml\n"
                                       << "Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n"
                                       << "Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml\n"
                                       << "Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml\n"
                                       << "Terrain Input File: terrain/flat_300x20.yaml\n"
                                       << "Driver Input File: " << (dir / "steps.json").string() << "\n"
                                       << "Initial Location [m]: [-100, 0, 0.57]\n"
                                       << "Initial Forward Speed [m/s]: 5\n"
                                       << "Duration [s]: 4\n"
                                       << "Output:\n  Rate [Hz]: 100\n"
                                       << limits;
  EXPECT_EQ(test::run_scenario(dir / "scenario.yaml", dir, "out.csv", "--data-root " + kConfigs.string()),
            expected_exit)
      << test::slurp(dir / "out.csv.log");
  return expected_exit == 0 ? test::read_csv(dir / "out.csv") : test::Csv{};
}

double at(const test::Csv& c, const char* column, double time) {
  const int t = c.column("t"), k = c.column(column);
  for (const auto& row : c.rows)
    if (row[t] >= time - 1e-9) return row[k];
  return c.rows.back()[k];
}

TEST(DriverInputRateLimits, StepsBecomeRampsAtTheGivenRates) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "rate_limits";
  const test::Csv c = run(dir, "Driver Input Rate Limits:\n  Steering [1/s]: 2\n  Braking [1/s]: 4\n");
  // steering: 0 up to 1 s; the step seen at the 1 s sample moves it by one
  // 2 ms step's worth, then 2/s: rate (t - 1 s + h); 1 from 1.5 s
  const double h = 2e-3;
  EXPECT_NEAR(at(c, "steering", 0.99), 0.0, 1e-12);
  for (double t : {1.1, 1.25, 1.4}) EXPECT_NEAR(at(c, "steering", t), 2 * (t - 1.0 + h), 1e-9) << t;
  EXPECT_NEAR(at(c, "steering", 1.6), 1.0, 1e-12);
  for (double t : {3.1, 3.2}) EXPECT_NEAR(at(c, "braking", t), 4 * (t - 3.0 + h), 1e-9) << t;
  EXPECT_NEAR(at(c, "braking", 3.3), 1.0, 1e-12);
}

// Without the key the driver's inputs reach the vehicle as they are (here
// ramps of 5/s and 10/s: the run's CSV gives the data's own values).  (Steps
// without limits: test_step_inputs.cpp.)
TEST(DriverInputRateLimits, WithoutTheKeyTheInputsPassAsTheyAre) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "no_rate_limits";
  const test::Csv c = run(dir, "", 0, "0 0 0 0\n1 0 0 0\n1.2 1 0 0\n3 1 0 0\n3.1 1 0 1\n10 1 0 1\n");
  EXPECT_NEAR(at(c, "steering", 1.1), 0.5, 1e-9);
  EXPECT_NEAR(at(c, "braking", 3.05), 0.5, 1e-9);
}

TEST(DriverInputRateLimits, ARateThatIsNotPositiveIsRefused) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "bad_rate_limits";
  run(dir, "Driver Input Rate Limits:\n  Steering [1/s]: 0\n", 1);
  const std::string log = test::slurp(dir / "out.csv.log");
  EXPECT_NE(log.find("/Driver Input Rate Limits/Steering [1~1s]"), std::string::npos) << log;
  EXPECT_NE(log.find("\"Steering [1/s]\" must be > 0"), std::string::npos) << log;
}

}  // namespace
