// `motive run` on the 1 cm SCM scenario (configs/scenarios/hmmwv_scm_1cm.yaml,
// cut to 2.5 s: the HMMWV settles into the soil, then drives off under the
// throttle ramp) on one and on two threads: the run's CSV and the soil's grid
// file are byte for byte the same (the soil's tasks are split per body and
// summed in a fixed order, scm_soil.h), and the two-thread run did take the
// parallel path (the soil's own profile, MOTIVE_SCM_PROFILE=1, counts its
// parallel updates).
#include "support/temp_dir.h"
#include "vehicles/cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::string::size_type at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The scenario with its soil's field files under `dir`, run on `threads`.
fs::path run_on(int threads) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / ("scm_1cm_" + std::to_string(threads));
  fs::create_directories(dir);
  const std::string terrain = test::slurp(kConfigs / "terrain/scm_50x50_1cm.yaml");
  EXPECT_FALSE(terrain.empty());
  std::ofstream(dir / "soil.yaml") << replaced(terrain, "Prefix: out/hmmwv_scm_1cm", "Prefix: " + (dir / "soil").string());
  std::string scenario = test::slurp(kConfigs / "scenarios/hmmwv_scm_1cm.yaml");
  scenario = replaced(scenario, "Terrain Input File: terrain/scm_50x50_1cm.yaml", "Terrain Input File: soil.yaml");
  scenario = replaced(scenario, "Duration [s]: 10", "Duration [s]: 2.5");
  std::ofstream(dir / "scenario.yaml") << scenario;
  ::setenv("MOTIVE_SCM_PROFILE", "1", 1);
  const int code = test::run_scenario(dir / "scenario.yaml", dir, "out.csv",
                                      "--data-root " + kConfigs.string() + " --threads " + std::to_string(threads));
  EXPECT_EQ(code, 0) << test::slurp(dir / "out.csv.log");
  return dir;
}

// "N updates on T thread(s) (P parallel)" from the soil's profile line
std::pair<long, long> updates_and_parallel(const fs::path& dir) {
  const std::string log = test::slurp(dir / "out.csv.log");
  std::smatch m;
  if (!std::regex_search(log, m, std::regex(R"((\d+) updates on (\d+) thread\(s\) \((\d+) parallel\))"))) {
    ADD_FAILURE() << "no soil profile in\n" << log;
    return {0, 0};
  }
  return {std::stol(m[1]), std::stol(m[3])};
}

TEST(ScmScenario, OneCentimetreSoilGivesTheSameBitsOnOneAndTwoThreads) {
  const fs::path one = run_on(1), two = run_on(2);
  const std::string csv1 = test::slurp(one / "out.csv"), csv2 = test::slurp(two / "out.csv");
  const std::string grid1 = test::slurp(one / "soil_sinkage.csv"), grid2 = test::slurp(two / "soil_sinkage.csv");
  // the run and the soil did something: 2.5 s at 50 Hz, and a rut of
  // thousands of nodes under four wheels
  const test::Csv c = test::read_csv(one / "out.csv");
  ASSERT_GT(c.rows.size(), 120u);
  EXPECT_GT(std::count(grid1.begin(), grid1.end(), '\n'), 5000);
  EXPECT_GT(c.rows.back()[c.column("forward_speed")], 0.3);  // it drove off
  EXPECT_TRUE(csv1 == csv2) << "the run's CSV differs between 1 and 2 threads";
  EXPECT_TRUE(grid1 == grid2) << "the soil's grid file differs between 1 and 2 threads";
  const auto [updates1, parallel1] = updates_and_parallel(one);
  const auto [updates2, parallel2] = updates_and_parallel(two);
  EXPECT_EQ(updates1, 1250);
  EXPECT_EQ(parallel1, 0);
  EXPECT_EQ(updates2, 1250);
  EXPECT_GT(parallel2, updates2 / 2) << "the two-thread run should split most soil updates";
}

}  // namespace
