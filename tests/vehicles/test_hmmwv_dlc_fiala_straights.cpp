// The HMMWV double lane change on Fiala tires (configs/scenarios/
// hmmwv_dlc_fiala.yaml, issue 14): on the straights before the lane change
// (x in [-100, -80] m) and after it (x in [20, 50] m) the path is straight,
// so a path follower on a tire without spurious dynamics holds the wheel
// still: |steering| < 0.01 (the TMeasy and Pac02 runs stay below 0.003).
// With the former 2 m slip relaxation the vehicle wove there (steering up
// to 0.12 before and 0.38 after, about 1.1 Hz); Chrono's steady-state
// ChFialaTire, which the file was written for, has no such lag.
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

TEST(HmmwvDlcFiala, SteeringIsStillOnBothStraights) {
  const fs::path configs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
  const fs::path scenario = configs / "scenarios" / "hmmwv_dlc_fiala.yaml";
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "hmmwv_dlc_fiala_straights";
  fs::create_directories(dir);
  ASSERT_EQ(test::run_scenario(scenario, dir, "out.csv", "--data-root " + configs.string()), 0)
      << test::slurp(dir / "out.csv.log");
  const test::Csv c = test::read_csv(dir / "out.csv");
  const int X = c.column("x"), S = c.column("steering");
  double before = 0, after = 0;
  int n_before = 0, n_after = 0;
  for (const auto& r : c.rows) {
    if (r[X] >= -100 && r[X] <= -80) before = std::max(before, std::abs(r[S])), ++n_before;
    if (r[X] >= 20 && r[X] <= 50) after = std::max(after, std::abs(r[S])), ++n_after;
  }
  // both straights driven (at 12 m/s, 50 Hz: some 80 and 125 rows)
  EXPECT_GT(n_before, 40);
  EXPECT_GT(n_after, 60);
  EXPECT_LT(before, 0.01);
  EXPECT_LT(after, 0.01);
}

}  // namespace
