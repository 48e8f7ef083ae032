// `motive run` on configs/scenarios/hmmwv_accel.yaml (Motive's HMMWV, TMeasy
// tires, shafts engine, torque converter with "Shift Duration", flat
// ground, zero steering): braked 2 s while it settles, then full throttle
// to top gear.  Each check has a reference independent of the models:
//  - the shifts do not jolt the chassis: no lateral acceleration at the
//    driver above 1.5 m/s^2 (a straight run has no lateral load; issue 14
//    measured 8.4 m/s^2 at the 1-2 upshift), and the roll rate does not
//    jump at a shift by 0.01 rad/s or more; nor at the 3-2 and 2-1
//    downshifts when it then brakes;
//  - Newton's second law for the whole vehicle over the first 2 s of the
//    launch: the sum of the tires' longitudinal forces integrated over time
//    equals the mass times the change of speed within 2 %, the mass taken
//    from the same run's static equilibrium (sum of normal loads / g while
//    braked at rest), no model number in it.
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
constexpr double kThrottleAt = 2.0;  // s, drivers/DataDriver_FullThrottle.txt

const test::Csv& accel_run() {
  static const test::Csv csv = [] {
    const fs::path dir = fs::path(test_support::process_temp_dir()) / "hmmwv_accel";
    fs::create_directories(dir);
    const int code = test::run_scenario(kConfigs / "scenarios/hmmwv_accel.yaml", dir, "out.csv",
                                        "--data-root " + kConfigs.string());
    EXPECT_EQ(code, 0) << test::slurp(dir / "out.csv.log");
    return test::read_csv(dir / "out.csv");
  }();
  return csv;
}

TEST(HmmwvLaunch, ShiftsToTopGearWithoutJoltingTheChassis) {
  const test::Csv& c = accel_run();
  ASSERT_GT(c.rows.size(), 1000u);
  const int T = c.column("t"), G = c.column("gear"), AY = c.column("lateral_acceleration"),
            ROLL = c.column("roll");
  // shift times, and the largest lateral acceleration once under way (the
  // first second is the drop onto the ground)
  std::vector<double> shifts;
  double worst = 0, worst_t = 0;
  for (std::size_t i = 1; i < c.rows.size(); ++i) {
    const auto& r = c.rows[i];
    if (r[G] != c.rows[i - 1][G]) shifts.push_back(r[T]);
    if (r[T] > kThrottleAt && std::abs(r[AY]) > worst) worst = std::abs(r[AY]), worst_t = r[T];
  }
  ASSERT_EQ(shifts.size(), 2u) << "expected the 1-2 and 2-3 upshifts";
  EXPECT_EQ(c.rows.back()[G], 3);
  EXPECT_LT(worst, 1.5) << "at t = " << worst_t;

  // roll rate from the roll angle (small angles) as its mean over 10 ms
  // windows; from 10 ms before each shift decision to 0.5 s after (the
  // shift and the converter settling), no window's rate differs from the
  // one before it by 0.01 rad/s or more.  An instantaneous shift puts the
  // turbine's change of angular momentum into the chassis within one step
  // (about 0.03 rad/s at the 1-2 upshift).
  const double dt = c.rows[1][T] - c.rows[0][T];
  auto roll_rate = [&](double t0, double t1) {  // mean over [t0, t1]
    std::size_t a = 0, b = 0;
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
      if (c.rows[i][T] <= t0 + 1e-9) a = i;
      if (c.rows[i][T] <= t1 + 1e-9) b = i;
    }
    return (c.rows[b][ROLL] - c.rows[a][ROLL]) / std::max(c.rows[b][T] - c.rows[a][T], dt);
  };
  // Sample to sample (one step) the rate changes by at most 0.0011 rad/s
  // in the launch's first second, by 0.004-0.006 at an instantaneous
  // shift (measured on this run without "Shift Duration"): a shift must
  // stay below 0.002, twice the launch's.
  for (double ts : shifts) {
    double jump = 0, jump_t = 0, step_jump = 0;
    for (double s = -0.01; s < 0.5; s += dt) {
      const double d = std::abs(roll_rate(ts + s, ts + s + 0.01) - roll_rate(ts + s - 0.01, ts + s));
      if (d > jump) jump = d, jump_t = ts + s;
      step_jump = std::max(step_jump, std::abs(roll_rate(ts + s, ts + s + dt) - roll_rate(ts + s - dt, ts + s)));
    }
    EXPECT_LT(jump, 0.01) << "shift at t = " << ts << ", largest jump at t = " << jump_t;
    EXPECT_LT(step_jump, 0.002) << "shift at t = " << ts;
  }
}

TEST(HmmwvLaunch, DownshiftsUnderBrakingDoNotJoltTheChassis) {
  // the same scenario, its driver replaced: full throttle to 12 s (top gear),
  // then braking 0.4 to a stop through the 3-2 and 2-1 downshifts
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "hmmwv_accel_brake";
  fs::create_directories(dir);
  std::ofstream(dir / "inputs.txt") << "0 0 0 1\n2 0 0 1\n2.001 0 1 0\n12 0 1 0\n12.5 0 0 0.4\n100 0 0 0.4\n";
  std::ofstream(dir / "driver.json") << R"({ "Name": "throttle then brake", "Type": "Driver",
    "Template": "DataDriver", "Data File": "inputs.txt" })";
  std::string scenario = test::slurp(kConfigs / "scenarios/hmmwv_accel.yaml");
  const std::string key = "drivers/DataDriver_FullThrottle.json";
  scenario.replace(scenario.find(key), key.size(), (dir / "driver.json").string());
  std::ofstream(dir / "scenario.yaml") << scenario;
  ASSERT_EQ(test::run_scenario(dir / "scenario.yaml", dir, "out.csv", "--data-root " + kConfigs.string()), 0)
      << test::slurp(dir / "out.csv.log");
  const test::Csv c = test::read_csv(dir / "out.csv");
  const int T = c.column("t"), G = c.column("gear"), AY = c.column("lateral_acceleration");
  int downshifts = 0;
  double worst = 0, worst_t = 0;
  for (std::size_t i = 1; i < c.rows.size(); ++i) {
    const auto& r = c.rows[i];
    if (r[G] < c.rows[i - 1][G]) ++downshifts;
    if (r[T] > kThrottleAt && std::abs(r[AY]) > worst) worst = std::abs(r[AY]), worst_t = r[T];
  }
  EXPECT_EQ(downshifts, 2);
  EXPECT_LT(worst, 1.5) << "at t = " << worst_t;
}

TEST(HmmwvLaunch, MomentumBalanceOverTheFirstTwoSeconds) {
  const test::Csv& c = accel_run();
  const int T = c.column("t"), V = c.column("forward_speed");
  std::vector<int> fz, fx;
  for (std::size_t k = 0; k < c.names.size(); ++k) {
    if (c.names[k].rfind("Fz_", 0) == 0) fz.push_back(static_cast<int>(k));
    if (c.names[k].rfind("Fx_", 0) == 0) fx.push_back(static_cast<int>(k));
  }
  ASSERT_EQ(fz.size(), 4u);
  ASSERT_EQ(fx.size(), 4u);
  auto sum = [](const std::vector<double>& r, const std::vector<int>& cols) {
    double s = 0;
    for (int k : cols) s += r[k];
    return s;
  };
  // the mass: braked at rest over the last 0.5 s before the throttle
  double weight = 0;
  int n = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const double t = c.rows[i][T];
    if (t > kThrottleAt - 0.5 && t <= kThrottleAt) weight += sum(c.rows[i], fz), ++n;
    if (t <= kThrottleAt) start = i;
  }
  ASSERT_GT(n, 10);
  const double mass = weight / n / 9.81;  // the scenario's default gravity
  EXPECT_LT(std::abs(c.rows[start][V]), 0.01);
  // impulse of the tire forces (trapezoids) from the throttle on; flat
  // ground and no drag in the scenario, so they are the only external
  // horizontal forces
  double impulse = 0;
  std::size_t i = start;
  for (; i + 1 < c.rows.size() && c.rows[i + 1][T] <= kThrottleAt + 2 + 1e-9; ++i)
    impulse += 0.5 * (sum(c.rows[i], fx) + sum(c.rows[i + 1], fx)) * (c.rows[i + 1][T] - c.rows[i][T]);
  const double dv = c.rows[i][V] - c.rows[start][V];
  ASSERT_GT(dv, 1.0);
  EXPECT_NEAR(impulse / mass, dv, 0.02 * dv) << "mass " << mass << " kg, impulse " << impulse << " N s";
}

}  // namespace
