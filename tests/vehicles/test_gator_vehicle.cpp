// Chrono's Gator utility vehicle (gator/json/Gator_Vehicle.json:
// SingleWishbone front, RigidSuspension rear, RackPinion, BrakeShafts,
// ShaftsDriveline2WD, EngineSimple and a simple-map automatic transmission)
// through `motive run`, on its front TMeasy tire at all four corners (a
// scenario names one tire file), parked 4 s (its light body
// bounces on the TMeasy tires for about 3 s) then driven straight at 40 %
// throttle.  Parked, the tires' normal loads sum to the weight the files'
// masses give by hand within 0.5 %; driving, it speeds up and travels
// nearly straight.  It does not keep its heading as well as Chrono's generic
// vehicles (test_axle_vehicles: 2 mrad per metre): its front wheels toe by
// about 0.033 rad each under throttle and the driveshaft's reaction rolls
// the body (left-right load split 1660 / 1840 N front), and it yawed 2.9
// mrad per metre in Motive at the time of writing; bounded here at 5 mrad
// per metre until the cause is known (Chrono's own run is the reference to
// compare with).
#include "support/chrono_data.h"
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_run.h"

namespace fs = std::filesystem;

namespace motive {
namespace {

const fs::path kCorpus = motive_test::chrono_data_dir();

TEST(GatorVehicle, ParkedItWeighsWhatItsFilesSayAndItDrivesStraight) {
  if (!fs::exists(kCorpus / "gator/json/Gator_Vehicle.json")) GTEST_SKIP() << "no Chrono corpus";
  const fs::path dir = fs::temp_directory_path() / "motive-gator-vehicle";
  fs::create_directories(dir);
  std::ofstream(dir / "drive.txt") << "0 0 0 0\n4 0 0 0\n5 0 0.4 0\n8 0 0.4 0\n";
  std::ofstream(dir / "drive.json")
      << R"({"Name": "park, then straight", "Type": "Driver", "Template": "DataDriver", "Data File": "drive.txt"})";
  std::ofstream(dir / "scenario.yaml") << "Name: straight\n"
                                       << "Vehicle Input File: gator/json/Gator_Vehicle.json\n"
                                       << "Tire Input File: gator/json/Gator_TMeasyTireFront.json\n"
                                       << "Engine Input File: gator/json/Gator_EngineSimple.json\n"
                                       << "Transmission Input File: gator/json/Gator_AutomaticTransmissionSimpleMap.json\n"
                                       << "Terrain Input File: terrain/flat_300x20.yaml\n"
                                       << "Driver Input File: " << (dir / "drive.json").string() << "\n"
                                       << "Initial Location [m]: [-100, 0, 0.3]\n"
                                       << "Duration [s]: 8\n"
                                       << "Vehicle Step [s]: 2.0e-3\n";
  const std::string roots =
      "--data-root " + kCorpus.string() + " --data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string();
  ASSERT_EQ(test::run_scenario(dir / "scenario.yaml", dir, "out.csv", roots), 0) << test::slurp(dir / "out.csv.log");
  const std::string log = test::slurp(dir / "out.csv.log");
  EXPECT_EQ(log.find("warning"), std::string::npos) << log;
  const test::Csv csv = test::read_csv(dir / "out.csv");
  ASSERT_GT(csv.rows.size(), 250u);

  // by hand from the files (kg): chassis 800; front SingleWishbone spindle
  // 3, upright 1.5, control arm 4, each side; rear RigidSuspension spindle 3
  // each side; RackPinion link 2; Gator_Wheel 11 and the tire's 9.3 at each
  // of the four corners
  const double mass = 800 + 2 * (3 + 1.5 + 4) + 2 * 3 + 2 + 4 * (11 + 9.3);
  const double weight = mass * 9.81;
  std::vector<int> fz;
  for (const char* c : {"Fz_0L", "Fz_0R", "Fz_1L", "Fz_1R"}) fz.push_back(csv.column(c));
  double load = 0;
  int n = 0;
  for (const auto& row : csv.rows)
    if (row[0] >= 3.5 && row[0] <= 4.0) {
      for (int c : fz) load += row[c];
      ++n;
    }
  ASSERT_GT(n, 0);
  load /= n;
  EXPECT_NEAR(load, weight, 5e-3 * weight);

  const int t = csv.column("t"), x = csv.column("x"), y = csv.column("y"), yaw = csv.column("yaw"),
            v = csv.column("forward_speed");
  const auto at = [&](double time) {
    for (const auto& row : csv.rows)
      if (row[t] >= time - 1e-9) return row;
    return csv.rows.back();
  };
  const auto start = at(4.0), end = csv.rows.back();
  EXPECT_GT(end[v], 2.0);
  const double distance = end[x] - start[x];
  EXPECT_GT(distance, 2.0);
  EXPECT_LT(std::abs(end[yaw] - start[yaw]), 5e-3 * distance);
  EXPECT_LT(std::abs(end[y] - start[y]), 0.03 * distance);
  std::printf("Gator: weight %.1f N, parked load %.1f N; %.2f m straight at %.2f m/s, yaw change %.2e rad\n", weight,
              load, distance, end[v], end[yaw] - start[yaw]);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace motive
