// Calm straights in the HMMWV double lane change (issue 14, items 1 and 4):
// on the straight before the lane change (x in [-100, -80] m) and after it
// (x in [20, 50] m) the path is straight, so a path follower on a tire
// without spurious dynamics holds the wheel still.
// - Fiala: |steering| < 0.01 (TMeasy and Pac02 stay below 0.003).  With the
//   former 2 m slip relaxation the vehicle wove there (up to 0.12 before and
//   0.38 after, about 1.1 Hz); Chrono's steady-state ChFialaTire, which the
//   file was written for, has no such lag.
// - rigid cylinder, rigid mesh, LuGre: |steering| < 0.02 (Chrono's rigid tire
//   on this path: within 0.025 before and 0.01 after).  Before the fix these
//   tires' lateral force saturated at the slightest slip (the front wheels'
//   static toe then scrubs them at full friction and steering has a dead
//   band), and the controller hunted at up to 0.05-0.07.
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Straights {
  std::string tire;  // the scenario is hmmwv_dlc_<tire>.yaml
  double max_steering;
};

class HmmwvDlcCalmStraights : public ::testing::TestWithParam<Straights> {};

TEST_P(HmmwvDlcCalmStraights, SteeringStaysSmallOnBothStraights) {
  const fs::path configs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
  const fs::path scenario = configs / "scenarios" / ("hmmwv_dlc_" + GetParam().tire + ".yaml");
  if (!fs::exists(scenario)) GTEST_SKIP() << "no " << scenario;
  const fs::path dir = fs::path(test_support::process_temp_dir()) / ("calm_" + GetParam().tire);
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
  // both straights are driven through (50 Hz output, 12 m/s: about 4 rows a metre)
  ASSERT_GT(n_before, 40);
  ASSERT_GT(n_after, 60);
  EXPECT_LT(before, GetParam().max_steering) << "before the lane change";
  EXPECT_LT(after, GetParam().max_steering) << "after the lane change";
}

INSTANTIATE_TEST_SUITE_P(EveryTire, HmmwvDlcCalmStraights,
                         ::testing::Values(Straights{"fiala", 0.01}, Straights{"rigid", 0.02},
                                           Straights{"rigidmesh", 0.02}, Straights{"lugre", 0.02}),
                         [](const auto& info) { return info.param.tire; });

}  // namespace
