// `motive run` on configs/scenarios/hmmwv_dlc.yaml (Motive's HMMWV, TMeasy
// tires, shafts powertrain, flat terrain, DLC driver): the vehicle passes
// the lane change and returns to its lane, its tire slip angles stay in a
// physical range, it shifts up in order, two runs write identical CSVs, and
// the fast mode follows the Newton trajectory.
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using test::Csv;
using test::read_csv;
using test::slurp;

namespace {

TEST(HmmwvDlc, PassesTheLaneChangeAndIsDeterministic) {
  // the README's main job: Motive's own HMMWV (configs/), no shared data needed
  const fs::path configs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "hmmwv_dlc";
  fs::create_directories(dir);
  auto run = [&](const fs::path& scenario, const std::string& out) {
    return test::run_scenario(scenario, dir, out, "--data-root " + configs.string());
  };

  const fs::path scenario = configs / "scenarios/hmmwv_dlc.yaml";
  ASSERT_EQ(run(scenario, "a.csv"), 0) << slurp(dir / "a.csv.log");
  ASSERT_EQ(run(scenario, "b.csv"), 0) << slurp(dir / "b.csv.log");
  EXPECT_EQ(slurp(dir / "a.csv"), slurp(dir / "b.csv"));  // deterministic to the last digit
  // the scenario's fast mode against Newton iterations: the same trajectory within 5 cm
  std::string newton = slurp(scenario);
  newton.replace(newton.find("Mode: fast"), 10, "Mode: newton");
  std::ofstream(dir / "newton.yaml") << newton;
  ASSERT_EQ(run(dir / "newton.yaml", "n.csv"), 0) << slurp(dir / "n.csv.log");
  {
    const Csv fast = read_csv(dir / "a.csv"), full = read_csv(dir / "n.csv");
    ASSERT_EQ(fast.rows.size(), full.rows.size());
    const int X = fast.column("x"), Y = fast.column("y");
    double worst = 0;
    for (std::size_t i = 0; i < fast.rows.size(); ++i)
      worst = std::max(worst, std::hypot(fast.rows[i][X] - full.rows[i][X], fast.rows[i][Y] - full.rows[i][Y]));
    EXPECT_LT(worst, 0.05);
  }

  const Csv c = read_csv(dir / "a.csv");
  ASSERT_GT(c.rows.size(), 900u);
  const int X = c.column("x"), Y = c.column("y"), T = c.column("t"), G = c.column("gear");
  const int V = c.column("forward_speed");
  // the path (PathFollower_DLC.json): straight from x = -125 for 50 m, a 28.93 m
  // ramp to y = 3.6105, 25 m in that lane, a ramp back, straight on
  const double x0 = -125 + 50, width = 3.6105, ramp = 28.93, lane = 25;
  double y_max = -1e9, worst_in_lane = 0, worst_after = 0;
  int gear = 1;
  for (const auto& r : c.rows) {
    const double x = r[X], y = r[Y];
    y_max = std::max(y_max, y);
    if (x > x0 + ramp + 5 && x < x0 + ramp + lane - 5) worst_in_lane = std::max(worst_in_lane, std::abs(y - width));
    if (x > x0 + 2 * ramp + lane + 15) worst_after = std::max(worst_after, std::abs(y));
    EXPECT_GE(r[G], gear) << "downshift at t = " << r[T];  // no shift hunting on this run
    gear = static_cast<int>(r[G]);
    // slip angles, once moving (at rest atan(v_y / v_x) means nothing)
    if (r[V] > 2) {
      for (std::size_t k = 0; k < c.names.size(); ++k) {
        if (c.names[k].rfind("slip_angle_", 0) == 0) {
          EXPECT_LT(std::abs(r[k]), 0.15) << c.names[k] << " at t = " << r[T];
        }
      }
    }
  }
  EXPECT_GT(gear, 1);
  // the 1-2 and 2-3 upshifts fall on the straight run-in (x < x0): with the
  // main job's 0.3 s "Shift Duration" they do not jolt the chassis (an
  // instantaneous shift there gave 7.6 m/s^2 at the driver, docs/gear_shifts.md)
  double worst_ay = 0;
  const int AY = c.column("lateral_acceleration");
  for (const auto& r : c.rows)
    if (r[X] < x0 - 5 && r[V] > 0.5) worst_ay = std::max(worst_ay, std::abs(r[AY]));
  EXPECT_LT(worst_ay, 1.5);
  EXPECT_NEAR(y_max, width, width);         // reached the other lane without leaving the path by a lane width
  EXPECT_LT(worst_in_lane, 0.5);            // held the other lane
  EXPECT_LT(worst_after, 0.3);              // back in its own lane
  EXPECT_GT(c.rows.back()[X], x0 + 2 * ramp + lane + 15);  // and drove past it
}

TEST(HmmwvDlc, ChronosOwnFilesDriveTheSameTrajectory) {
  // the same scenario with the vehicle, tire, engine and transmission read
  // from Chrono's files instead of Motive's configs: the same numbers, so
  // the same CSV to the last digit.  The main job shifts over Motive's opt-in
  // "Shift Duration", which Chrono's file lacks, so both sides here use the
  // instantaneous shift.
  const fs::path corpus = motive_test::chrono_data_dir();
  if (!fs::exists(corpus / "hmmwv/vehicle/HMMWV_Vehicle_4WD.json")) GTEST_SKIP() << "no Chrono corpus";
  const fs::path configs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "hmmwv_dlc_chrono";
  fs::create_directories(dir);
  std::string scenario = slurp(configs / "scenarios/hmmwv_dlc.yaml");
  auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = scenario.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    scenario.replace(at, from.size(), to);
  };
  swap("vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml", "hmmwv/vehicle/HMMWV_Vehicle_4WD.json");
  swap("vehicles/hmmwv/HMMWV_TMeasyTire.yaml", "hmmwv/tire/HMMWV_TMeasyTire.json");
  swap("vehicles/hmmwv/HMMWV_EngineShafts.yaml", "hmmwv/powertrain/HMMWV_EngineShafts.json");
  const std::string powershift = "vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts_Powershift.yaml";
  swap(powershift, "hmmwv/powertrain/HMMWV_AutomaticTransmissionShafts.json");
  std::ofstream(dir / "chrono.yaml") << scenario;
  scenario = slurp(configs / "scenarios/hmmwv_dlc.yaml");
  swap(powershift, "vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml");
  std::ofstream(dir / "motive.yaml") << scenario;
  const std::string roots = "--data-root " + configs.string() + " --data-root " + corpus.string();
  ASSERT_EQ(test::run_scenario(dir / "chrono.yaml", dir, "chrono.csv", roots), 0) << slurp(dir / "chrono.csv.log");
  ASSERT_EQ(test::run_scenario(dir / "motive.yaml", dir, "motive.csv", roots), 0) << slurp(dir / "motive.csv.log");
  const std::string a = slurp(dir / "chrono.csv"), b = slurp(dir / "motive.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, b);
}

}  // namespace
