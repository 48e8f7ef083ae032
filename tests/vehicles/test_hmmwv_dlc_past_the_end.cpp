// The HMMWV lane change run on past the end of its path (issue 17): the
// path ends at x = 103 m; the scenario's 20 s are raised to 24 s (at 25.1 s
// the vehicle leaves the 300 m patch).  The path follower keeps to the
// path's last tangent, so the vehicle drives on straight and calm.  Before,
// the look-ahead point's target stayed at the end point: the steering jumped
// from 0.54 to -0.74 within 0.02 s and the run diverged (the chassis rolled
// to -1.2 rad, the energy check stopped it).
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace fs = std::filesystem;

namespace {

TEST(HmmwvDlcPastTheEnd, DrivesOnAlongThePathsLastTangent) {
  const fs::path configs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "hmmwv_dlc_past_the_end";
  fs::create_directories(dir);
  const std::string text = test::slurp(configs / "scenarios" / "hmmwv_dlc.yaml");
  const std::string longer = std::regex_replace(text, std::regex(R"(Duration \[s\]: 20\b)"), "Duration [s]: 24");
  ASSERT_NE(longer, text) << "the scenario's duration line changed";
  std::ofstream(dir / "scenario.yaml") << longer;
  ASSERT_EQ(test::run_scenario(dir / "scenario.yaml", dir, "out.csv", "--data-root " + configs.string()), 0)
      << test::slurp(dir / "out.csv.log");
  const test::Csv c = test::read_csv(dir / "out.csv");
  const int T = c.column("t"), X = c.column("x"), Y = c.column("y"), S = c.column("steering"),
            R = c.column("roll");
  ASSERT_GT(c.rows.back()[T], 23.9);
  ASSERT_GT(c.rows.back()[X], 130.0);  // some 30 m past the path's end
  double jump = 0, roll = 0;
  for (std::size_t i = 1; i < c.rows.size(); ++i) {
    if (c.rows[i][X] < 95) continue;
    jump = std::max(jump, std::abs(c.rows[i][S] - c.rows[i - 1][S]));
    roll = std::max(roll, std::abs(c.rows[i][R]));
  }
  EXPECT_LT(jump, 0.02);  // from one 50 Hz row to the next
  EXPECT_LT(roll, 0.02);  // rad
  EXPECT_LT(std::abs(c.rows.back()[Y]), 0.1);  // on the path's last (straight) tangent, y = 0
}

}  // namespace
