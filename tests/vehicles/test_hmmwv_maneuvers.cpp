// `motive run` on Motive's HMMWV (configs/vehicles/hmmwv, TMeasy tires,
// shafts powertrain) in the open-loop manoeuvres of issue 4, each checked
// against a reference independent of the models:
//  - fully braked on flat ground it stays put (statics: the brakes hold and
//    the tires do not creep);
//  - at full throttle in a straight line the speed rises monotonically, the
//    gears shift up once each in order, and it keeps its line;
//  - at full steering and low speed it turns on the vehicle file's
//    "Minimum Turning Radius" (Chrono's definition: the front axle's centre
//    on a circle of radius wheelbase / sin(maximum steering angle)).
// And `--report` writes a self-contained HTML page.
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";

// A scenario on a 1 km square of flat ground driven by a DataDriver playing
// `inputs` ("time steering throttle braking" lines), in a fresh folder.
fs::path write_scenario(const std::string& name, const std::string& inputs, double duration,
                        const std::string& tire = "vehicles/hmmwv/HMMWV_TMeasyTire.yaml",
                        const std::string& terrain = "terrain.json") {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / ("hmmwv_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "inputs.txt") << inputs;
  std::ofstream(dir / "driver.json") << R"({ "Name": "open loop", "Type": "Driver", "Template": "DataDriver",
  "Data File": "inputs.txt" })";
  std::ofstream(dir / "terrain.json") << R"({ "Name": "flat", "Type": "Terrain", "Template": "RigidTerrain",
  "Patches": [ { "Location": [0, 0, 0], "Orientation": [1, 0, 0, 0], "Geometry": { "Dimensions": [1000, 1000, 1] },
                 "Contact Material": { "Coefficient of Friction": 0.9, "Coefficient of Restitution": 0.01 } } ] })";
  std::ofstream(dir / "scenario.yaml") << "Name: " << name << R"(
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: )" << tire << R"(
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml
Terrain Input File: )" << terrain << R"(
Driver Input File: driver.json
Initial Location [m]: [0, 0, 0.7]
Duration [s]: )" << duration << R"(
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3
Output:
  Rate [Hz]: 50
Integrator:
  Mode: fast
)";
  return dir;
}

test::Csv run(const fs::path& dir, const std::string& extra = "") {
  const int code = test::run_scenario(dir / "scenario.yaml", dir, "out.csv", "--data-root " + kConfigs.string() + " " + extra);
  EXPECT_EQ(code, 0) << test::slurp(dir / "out.csv.log");
  return test::read_csv(dir / "out.csv");
}

const std::vector<double>& at(const test::Csv& c, double t) {
  const int T = c.column("t");
  for (const auto& r : c.rows)
    if (r[T] >= t - 1e-9) return r;
  return c.rows.back();
}

TEST(HmmwvManeuvers, FullyBrakedItStaysPut) {
  // dropped from 0.7 m, settled by 2 s; then 10 s held by the brakes alone
  const test::Csv c = run(write_scenario("braked", "0 0 0 1\n100 0 0 1\n", 12));
  ASSERT_GT(c.rows.size(), 500u);
  const int X = c.column("x"), Y = c.column("y");
  const auto& a = at(c, 2), &b = at(c, 12);
  const double moved = std::hypot(b[X] - a[X], b[Y] - a[Y]);
  EXPECT_LT(moved, 1e-3) << "moved " << moved << " m in 10 s";
  std::printf("braked HMMWV: moved %.3g m in 10 s\n", moved);
}

// The tires' mass rides on the spindles (as Chrono adds a tire's to its
// spindle): 100 kg more in the tire file puts 4 x 100 kg x g more on the
// ground when parked (statics; the tire model and the rest of the vehicle
// are the same in both runs).
TEST(HmmwvManeuvers, TheTiresMassIsCarriedByTheVehicle) {
  const std::string tmeasy = test::slurp(kConfigs / "vehicles/hmmwv/HMMWV_TMeasyTire.yaml");
  const std::string::size_type at_mass = tmeasy.find("Mass [kg]: 37.6");
  ASSERT_NE(at_mass, std::string::npos);
  std::string heavy = tmeasy;
  heavy.replace(at_mass, 15, "Mass [kg]: 137.6");
  const fs::path heavy_file = fs::path(test_support::process_temp_dir()) / "HMMWV_TMeasyTire_heavy.yaml";
  std::ofstream(heavy_file) << heavy;
  auto ground_load = [](const test::Csv& c) {
    // mean over the last second of the four tires' normal loads
    const int T = c.column("t");
    double sum = 0;
    int n = 0;
    for (const auto& r : c.rows) {
      if (r[T] < 2 - 1e-9) continue;
      for (const char* w : {"Fz_0L", "Fz_0R", "Fz_1L", "Fz_1R"}) sum += r[c.column(w)];
      ++n;
    }
    return sum / std::max(n, 1);
  };
  const double standard = ground_load(run(write_scenario("tire_mass", "0 0 0 1\n100 0 0 1\n", 3)));
  const double heavier = ground_load(run(write_scenario("tire_mass_heavy", "0 0 0 1\n100 0 0 1\n", 3, heavy_file.string())));
  EXPECT_NEAR(heavier - standard, 4 * 100 * 9.81, 0.005 * 4 * 100 * 9.81)
      << "parked: " << standard << " N, with 100 kg heavier tires " << heavier << " N";
}

// Rigid tires report the load the ground puts on them, rigid ground through
// the kernel's contact, SCM soil through the terrain (TerrainSubsystem::load_on):
// parked, both carry the same weight (statics, 2 %), and on the soil each
// wheel's load stays within 10 % of its mean from step to step (the soil's
// stiffness is in the iteration matrix: no hopping at the 2 ms step).
TEST(HmmwvManeuvers, RigidTiresReportTheirLoadOnRigidGroundAndOnSoil) {
  const std::string rigid_tire = "vehicles/hmmwv/HMMWV_RigidTire.yaml";
  const test::Csv on_ground = run(write_scenario("rigid_ground", "0 0 0 1\n100 0 0 1\n", 3, rigid_tire));
  const test::Csv on_soil =
      run(write_scenario("rigid_soil", "0 0 0 1\n100 0 0 1\n", 3, rigid_tire, "terrain/scm_50x50.yaml"));
  auto loads = [](const test::Csv& c, double& total, double& worst_ripple) {
    const int T = c.column("t");
    std::vector<double> sum(4, 0);
    std::vector<std::vector<double>> per_wheel(4);
    for (const auto& r : c.rows) {
      if (r[T] < 1.5 - 1e-9) continue;
      int k = 0;
      for (const char* w : {"Fz_0L", "Fz_0R", "Fz_1L", "Fz_1R"}) per_wheel[k++].push_back(r[c.column(w)]);
    }
    total = 0, worst_ripple = 0;
    for (const auto& w : per_wheel) {
      double mean = 0;
      for (double f : w) mean += f;
      mean /= std::max<std::size_t>(w.size(), 1);
      total += mean;
      for (double f : w) worst_ripple = std::max(worst_ripple, std::abs(f - mean) / mean);
    }
  };
  double ground = 0, soil = 0, ripple_ground = 0, ripple_soil = 0;
  loads(on_ground, ground, ripple_ground);
  loads(on_soil, soil, ripple_soil);
  std::printf("parked on rigid tires: %.0f N on rigid ground, %.0f N on SCM soil (ripple %.3f)\n", ground, soil,
              ripple_soil);
  EXPECT_GT(ground, 20000);
  EXPECT_NEAR(soil, ground, 0.02 * ground);
  EXPECT_LT(ripple_soil, 0.10);
}

TEST(HmmwvManeuvers, FullThrottleSpeedRisesGearsShiftUpInOrderAndItKeepsItsLine) {
  // brakes released at 0.5 s, full throttle from 1 s, 15 s of acceleration
  const test::Csv c = run(write_scenario("throttle", "0 0 0 1\n0.5 0 0 1\n1 0 1 0\n100 0 1 0\n", 16));
  ASSERT_GT(c.rows.size(), 700u);
  const int T = c.column("t"), V = c.column("forward_speed"), G = c.column("gear"), Y = c.column("y"),
            PSI = c.column("yaw");
  std::vector<int> gears{static_cast<int>(c.rows[0][G])};
  double v_prev = 0, worst_y = 0, worst_yaw = 0;
  for (const auto& r : c.rows) {
    if (r[T] > 1.2) {  // once the drive has taken up the slack
      EXPECT_GE(r[V], v_prev - 1e-3) << "speed fell at t = " << r[T];
      v_prev = r[V];
    }
    if (static_cast<int>(r[G]) != gears.back()) gears.push_back(static_cast<int>(r[G]));
    worst_y = std::max(worst_y, std::abs(r[Y]));
    worst_yaw = std::max(worst_yaw, std::abs(r[PSI]));
  }
  // each gear once, in order: no hunting
  for (std::size_t i = 1; i < gears.size(); ++i) EXPECT_EQ(gears[i], gears[i - 1] + 1) << "gear sequence";
  EXPECT_GE(gears.size(), 3u);
  EXPECT_GT(c.rows.back()[V], 15.0);
  // the vehicle is symmetric and the steering at zero: it keeps its heading.
  // Since the crankshaft runs up as in Chrono (issue 14: 548 rpm 0.1 s after
  // the throttle, not 168), the converter's stall torque, some 15 kN m at
  // the wheels, meets the tires at once, and the front right wheel, lightened
  // by the engine's roll reaction and the pitch, spins through its open
  // differential for 0.8 s: the heading turns by 0.011 rad and stays, about
  // 1.4 m off the line after 16 s (issue 4's 0.05 m bound held with the slow
  // run-up).  A heading within 0.02 rad.
  EXPECT_LT(worst_yaw, 0.02) << "heading turned by " << worst_yaw << " rad";
  EXPECT_LT(worst_y, 0.02 * c.rows.back()[c.column("x")]) << "left its line by " << worst_y << " m";
  std::printf("full throttle: %zu gears, %.2f m/s at 16 s, worst lateral offset %.3f m\n", gears.size(),
              c.rows.back()[V], worst_y);
}

TEST(HmmwvManeuvers, FullSteeringAtLowSpeedTurnsOnTheMinimumTurningRadius) {
  // full left steering from 1 s, a little throttle: about 1 m/s (0.14: at
  // 0.15 the engine, running up as in Chrono since issue 14, passes the
  // torque map's steep rise near 900 rpm within the run and leaves 3 m/s)
  const test::Csv c = run(write_scenario("circle", "0 0 0 1\n0.5 0 0 1\n1 1 0 0\n3 1 0.14 0\n100 1 0.14 0\n", 25));
  const int T = c.column("t"), X = c.column("x"), Y = c.column("y"), PSI = c.column("yaw"),
            V = c.column("forward_speed");
  // HMMWV_Vehicle_4WD: front suspension 1.688965 m ahead of the reference
  // frame; "Minimum Turning Radius": 7.62 m
  const double front_x = 1.688965, turning_radius = 7.62;
  // algebraic (Kasa) circle fit of the front axle's centre over the last 10 s
  Eigen::MatrixXd A(0, 3);
  Eigen::VectorXd b(0);
  for (const auto& r : c.rows) {
    if (r[T] < 15) continue;
    EXPECT_GT(r[V], 0.5);
    EXPECT_LT(r[V], 3.0);
    const double x = r[X] + front_x * std::cos(r[PSI]), y = r[Y] + front_x * std::sin(r[PSI]);
    A.conservativeResize(A.rows() + 1, 3);
    b.conservativeResize(b.rows() + 1);
    A.row(A.rows() - 1) << x, y, 1;
    b(b.rows() - 1) = -(x * x + y * y);
  }
  ASSERT_GT(A.rows(), 100);
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  const double xc = -s(0) / 2, yc = -s(1) / 2, radius = std::sqrt(xc * xc + yc * yc - s(2));
  EXPECT_NEAR(radius, turning_radius, 0.1 * turning_radius);
  EXPECT_GT(yc, 0);  // positive steering turns left
  std::printf("full steering: front axle on a circle of %.3f m (vehicle file: %.2f m)\n", radius, turning_radius);
}

TEST(HmmwvManeuvers, ReportIsOneSelfContainedPage) {
  const fs::path dir = write_scenario("report", "0 0 0 1\n0.5 0 0 1\n1 0.5 0.5 0\n100 0.5 0.5 0\n", 3);
  run(dir, "--report " + (dir / "report.html").string());
  const std::string html = test::slurp(dir / "report.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* plot : {"Trajectory", "Forward speed", "Lateral acceleration", "Driver inputs", "Engine speed"})
    EXPECT_NE(html.find(plot), std::string::npos) << plot;
  EXPECT_NE(html.find("<polyline"), std::string::npos);
  // nothing to fetch: no scripts, no external references
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);
}

}  // namespace
