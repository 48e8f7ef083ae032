// Chrono's generic Vehicle_HendricksonPRIMAXX (a PRIMAXX axle front,
// steered by the generic Pitman arm, and rear, driven) through `motive run`
// on the generic folder's Fiala tires and shafts powertrain, parked 2 s then
// driven straight at 40 % throttle.  Parked, the tires' normal loads sum to
// the weight that the files' masses give by hand (every "Mass" of every
// file, a suspension's mirrored bodies twice, its axle housing and
// transverse beam once, one tire per wheel) within 0.5 %: the transverse
// beam, which Chrono leaves unjointed, is carried by the lower beams, so its
// weight is on the wheels too.  Driving, the vehicle speeds up and keeps its
// heading.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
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

}  // namespace
}  // namespace motive
