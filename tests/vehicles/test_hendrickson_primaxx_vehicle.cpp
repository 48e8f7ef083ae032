// Chrono's generic Vehicle_HendricksonPRIMAXX (a PRIMAXX axle front,
// steered by the generic Pitman arm, and rear, driven) through `motive run`
// on the generic folder's Fiala tires and shafts powertrain, parked 2 s then
// driven straight at 40 % throttle.  Parked, the tires' normal loads sum to
// the weight that the files' masses give by hand (every "Mass" of every
// file, a suspension's mirrored bodies twice, its axle housing and
// transverse beam once, one tire per wheel) within 0.5 %: the transverse
// beam, which Chrono leaves unjointed, is carried by the lower beams, so its
// weight is on the wheels too.  Driving, the vehicle speeds up and keeps its
// heading; steered, it turns left on a path of steady curvature.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "corpus_vehicle_run.h"

namespace fs = std::filesystem;

namespace motive {
namespace {

using test::kCorpus;

std::set<std::string> centre_bodies(const ConfigNode& n) {
  if (n.template_name == "HendricksonPRIMAXX") return {"Axle Housing", "Transverse Beam"};
  return {};
}

TEST(HendricksonPrimaxxVehicle, ParkedItWeighsWhatItsFilesSayAndItDrivesStraight) {
  const char* vehicle = "generic/vehicle/Vehicle_HendricksonPRIMAXX.json";
  if (!fs::exists(kCorpus / vehicle)) GTEST_SKIP() << "no Chrono corpus";
  test::ParkThenDrive run{vehicle, "generic/tire/FialaTire.json", "generic/powertrain/EngineShafts.json",
                          "generic/powertrain/AutomaticTransmissionShafts.json"};
  run.initial_height_m = 0.5;
  const fs::path dir = fs::temp_directory_path() / "motive-primaxx-vehicle";
  const auto csv = test::run_park_then_drive(run, dir);
  ASSERT_TRUE(csv);
  ASSERT_GT(csv->rows.size(), 250u);

  const double tire_mass = test::tire_file_mass(run.tire);
  EXPECT_GT(tire_mass, 0);
  int wheels = 0;
  const double weight = test::vehicle_mass_by_hand(vehicle, tire_mass, centre_bodies, wheels) * 9.81;
  EXPECT_EQ(wheels, 4);
  const double load = test::mean_total_load(*csv, wheels, 1.5, 2.0);
  EXPECT_NEAR(load, weight, 5e-3 * weight);

  // both axles heave only (the PRIMAXX cannot roll) and their bump steer is
  // symmetric: the heading within 1 mrad per metre, sideways within 1 %
  const test::Straightness s = test::straightness_after(*csv, 2.0);
  EXPECT_GT(s.end_speed, 2.0);
  EXPECT_GT(s.distance, 2.0);
  EXPECT_LT(std::abs(s.yaw_change), 1e-3 * s.distance);
  EXPECT_LT(std::abs(s.sideways), 0.01 * s.distance);
  std::printf("%s: weight %.1f N, parked load %.1f N; %.2f m straight, yaw change %.2e rad, sideways %.4f m\n", vehicle,
              weight, load, s.distance, s.yaw_change, s.sideways);
}

// The front PRIMAXX steers: parked 2 s, then steering 0.3 (Chrono's sign:
// positive turns left) at 30 % throttle; the vehicle turns left on a path
// of steady curvature (the yaw change per metre within 10 % from one second
// to the next as it speeds up), its radius bounded loosely (between 2 and 50
// wheelbases: the wheel angles are the Pitman arm's, not checked here).
TEST(HendricksonPrimaxxVehicle, ThePitmanArmSteersTheFrontAxleLeft) {
  const char* vehicle = "generic/vehicle/Vehicle_HendricksonPRIMAXX.json";
  if (!fs::exists(kCorpus / vehicle)) GTEST_SKIP() << "no Chrono corpus";
  const fs::path dir = fs::temp_directory_path() / "motive-primaxx-vehicle-turn";
  fs::create_directories(dir);
  std::ofstream(dir / "drive.txt") << "0 0 0 0\n2 0 0 0\n3 0.3 0.3 0\n6 0.3 0.3 0\n";
  std::ofstream(dir / "drive.json")
      << R"({"Name": "park, then turn", "Type": "Driver", "Template": "DataDriver", "Data File": "drive.txt"})";
  std::ofstream(dir / "scenario.yaml")
      << "Name: turn\n"
      << "Vehicle Input File: " << vehicle << "\n"
      << "Tire Input File: generic/tire/FialaTire.json\n"
      << "Engine Input File: generic/powertrain/EngineShafts.json\n"
      << "Transmission Input File: generic/powertrain/AutomaticTransmissionShafts.json\n"
      << "Terrain Input File: terrain/flat_300x20.yaml\n"
      << "Driver Input File: " << (dir / "drive.json").string() << "\n"
      << "Initial Location [m]: [-100, 0, 0.5]\n"
      << "Duration [s]: 6\n"
      << "Vehicle Step [s]: 2.0e-3\n";
  const std::string roots =
      "--data-root " + kCorpus.string() + " --data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string();
  ASSERT_EQ(test::run_scenario(dir / "scenario.yaml", dir, "out.csv", roots), 0) << test::slurp(dir / "out.csv.log");
  const test::Csv csv = test::read_csv(dir / "out.csv");
  const int t = csv.column("t"), yaw = csv.column("yaw"), x = csv.column("x"), y = csv.column("y");
  // the path's curvature (yaw change per metre of path) over [4, 5] and [5, 6] s
  double turned[2] = {0, 0}, path[2] = {0, 0};
  for (std::size_t i = 1; i < csv.rows.size(); ++i) {
    const auto &a = csv.rows[i - 1], &b = csv.rows[i];
    const int k = b[t] > 4.0 + 1e-9 && b[t] <= 5.0 + 1e-9 ? 0 : b[t] > 5.0 + 1e-9 ? 1 : -1;
    if (k < 0) continue;
    turned[k] += b[yaw] - a[yaw];
    path[k] += std::hypot(b[x] - a[x], b[y] - a[y]);
  }
  const double k1 = turned[0] / path[0], k2 = turned[1] / path[1];
  EXPECT_GT(k1, 0);
  EXPECT_NEAR(k2, k1, 0.1 * k1);
  EXPECT_GT(csv.rows.back()[y], 0);
  const double radius = 2 / (k1 + k2), wheelbase = 2.5;
  EXPECT_GT(radius, 2 * wheelbase);
  EXPECT_LT(radius, 50 * wheelbase);
  std::printf("steering 0.3: curvature %.5f then %.5f 1/m (%.2f and %.2f m of path), radius %.2f m\n", k1, k2, path[0],
              path[1], radius);
}

}  // namespace
}  // namespace motive
