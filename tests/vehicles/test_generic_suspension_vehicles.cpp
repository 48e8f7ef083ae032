// Chrono's HMMWV_Vehicle_replica (its front suspension a
// GenericWheeledSuspension that lists the bodies and joints of the HMMWV's
// front double wishbone) against HMMWV_Vehicle (the same front through
// DoubleWishbone; the files differ in that one line): through `motive run`,
// braked on flat ground, each wheel settles on the same load within 0.5 %,
// and under throttle the replica drives straight to the same speed (1 %).
#include "support/plugin_test_util.h"
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace motive {
namespace {

fs::path write_scenario(const std::string& name, const std::string& vehicle) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / name;
  fs::create_directories(dir);
  std::ofstream(dir / "inputs.txt") << "0.0 0 0 1\n4.0 0 0 1\n4.5 0 0.4 0\n20 0 0.4 0\n";
  std::ofstream(dir / "driver.json") << R"({ "Name": "straight", "Type": "Driver", "Template": "DataDriver",
  "Data File": "inputs.txt" })";
  std::ofstream(dir / "terrain.json") << R"({ "Name": "flat", "Type": "Terrain", "Template": "RigidTerrain",
  "Patches": [ { "Location": [0, 0, 0], "Orientation": [1, 0, 0, 0], "Geometry": { "Dimensions": [400, 40, 1] },
                 "Contact Material": { "Coefficient of Friction": 0.9, "Coefficient of Restitution": 0.01 } } ] })";
  std::ofstream(dir / "scenario.yaml") << "Name: " << name << "\nVehicle Input File: " << vehicle << R"(
Tire Input File: hmmwv/tire/HMMWV_TMeasyTire.json
Engine Input File: hmmwv/powertrain/HMMWV_EngineShafts.json
Transmission Input File: hmmwv/powertrain/HMMWV_AutomaticTransmissionShafts.json
Terrain Input File: terrain.json
Driver Input File: driver.json
Initial Location [m]: [0, 0, 0.7]
Duration [s]: 8
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3
Output:
  Rate [Hz]: 50
)";
  return dir;
}

::test::Csv run(const std::string& name, const std::string& vehicle) {
  const fs::path dir = write_scenario(name, vehicle);
  const int rc = ::test::run_scenario(dir / "scenario.yaml", dir, "run.csv", "--data-root " + test::corpus_dir().string());
  EXPECT_EQ(rc, 0) << ::test::slurp(dir / "run.csv.log");
  return ::test::read_csv(dir / "run.csv");
}

TEST(GenericSuspensionVehicle, HmmwvReplicaSettlesAndDrivesLikeTheHmmwv) {
  if (!fs::exists(test::corpus_dir() / "hmmwv/vehicle/HMMWV_Vehicle_replica.json")) GTEST_SKIP() << "no Chrono corpus";
  const ::test::Csv ref = run("hmmwv", "hmmwv/vehicle/HMMWV_Vehicle.json");
  const ::test::Csv rep = run("hmmwv_replica", "hmmwv/vehicle/HMMWV_Vehicle_replica.json");
  ASSERT_GT(ref.rows.size(), 300u);
  ASSERT_EQ(rep.rows.size(), ref.rows.size());
  const int t = ref.column("t");
  const char* wheels[] = {"Fz_0L", "Fz_0R", "Fz_1L", "Fz_1R"};
  // settled: the loads averaged over 3 .. 4 s, braked
  const auto settled = [&](const ::test::Csv& csv, const char* col) {
    const int c = csv.column(col);
    double sum = 0;
    int n = 0;
    for (const auto& row : csv.rows)
      if (row[t] >= 3.0 && row[t] <= 4.0) sum += row[c], ++n;
    return sum / n;
  };
  for (const char* w : wheels) {
    const double a = settled(ref, w), b = settled(rep, w);
    EXPECT_GT(a, 1000.0) << w;
    EXPECT_NEAR(b, a, 5e-3 * a) << w;
    std::printf("%s settled: HMMWV_Vehicle %.1f N, replica %.1f N (%+.3f %%)\n", w, a, b, 100 * (b - a) / a);
  }
  // under throttle: the same speed within 1 %, and straight
  const int v = ref.column("forward_speed"), yaw = ref.column("yaw"), y = ref.column("y");
  const auto& a = ref.rows.back();
  const auto& b = rep.rows.back();
  EXPECT_GT(a[v], 2.0);
  EXPECT_NEAR(b[v], a[v], 1e-2 * a[v]);
  EXPECT_LT(std::abs(b[yaw] - rep.rows[static_cast<std::size_t>(4 * 50)][yaw]), 5e-3);
  EXPECT_LT(std::abs(b[y] - rep.rows[static_cast<std::size_t>(4 * 50)][y]), 0.05);
  std::printf("final speed: HMMWV_Vehicle %.3f m/s, replica %.3f m/s\n", a[v], b[v]);
}

}  // namespace
}  // namespace motive
