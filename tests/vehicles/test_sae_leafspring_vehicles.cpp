// Chrono's UAZBUS on SAE three-link leaf springs (UAZBUS_SAEVehicle: an
// SAEToeBarLeafspringAxle in front, an SAELeafspringAxle at the rear) and
// its replica (UAZBUS_SAEVehicle_replica: the same but the front axle a
// GenericWheeledSuspension listing the bodies, joints and rotational springs
// Chrono's SAE front axle builds) through `motive run`, on the UAZ's TMeasy
// tires and simple-map powertrain, parked 4 s then driven at 40 % throttle.
// Parked, the tires' normal loads sum to the weight the files' masses give by
// hand within 0.5 % (the SAE files give "Half Clamp" once for the two clamp
// halves of each side, so it counts four times); driving, both speed up and
// hold a steady heading; and the two vehicles agree wheel load for wheel
// load (0.5 %), in speed (1 %) and in heading (5 %).
//
// The heading: the files' hardpoints are the unloaded design, so as the body
// settles (some 30 mm at the front, the leaves' rate about 95 kN/m per side
// plus the auxiliary springs') the front leaf's arc moves the axle aft by
// about a millimetre and a half, and the fore-and-aft draglink turns that
// into a steady steer of about 10 mrad (the knuckle's draglink arm is
// 0.13 m): a curve of some 300 m radius, within 5 mrad of heading per metre
// travelled.  Chrono's replica does the same, which the agreement checks.
#include "corpus_vehicle_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace motive {
namespace {

using test::kCorpus;

std::set<std::string> centre_bodies(const ConfigNode& n) {
  if (n.template_name == "SAELeafspringAxle") return {"Axle Tube"};
  if (n.template_name == "SAEToeBarLeafspringAxle") return {"Axle Tube", "Tierod", "Draglink"};
  return {};
}

// what the file gives once for more bodies than the counting above sees
double extra_masses(const ConfigNode& n) {
  const ConfigValue& v = n.value();
  if (n.template_name == "SAELeafspringAxle" || n.template_name == "SAEToeBarLeafspringAxle")
    return 2 * v.find("Leafspring")->find("Half Clamp")->find("Mass")->number;  // two halves a side
  double m = 0;
  if (n.template_name == "GenericWheeledSuspension")  // its mirrored bodies, once more
    for (const ConfigValue& b : v.find("Bodies")->elements())
      if (b.find("Mirrored")->boolean) m += b.find("Mass")->number;
  return m;
}

struct VehicleRun {
  std::optional<::test::Csv> csv;
  int wheels = 0;
  double weight = 0, load = 0;
  ::test::Straightness s;
};

VehicleRun park_then_drive(const char* vehicle) {
  test::ParkThenDrive run{vehicle, "uaz/tire/UAZBUS_TMeasyTireFront.json", "uaz/powertrain/UAZBUS_EngineSimpleMap.json",
                          "uaz/powertrain/UAZBUS_AutomaticTransmissionSimpleMap.json"};
  run.initial_height_m = 0.5;
  // the body bounces on its lightly damped leaves for a few seconds after the
  // drop: parked 4 s, the loads averaged over the last second of it
  run.park_s = 4;
  run.duration_s = 8;
  const fs::path dir = fs::temp_directory_path() / ("motive-sae-vehicle-" + fs::path(vehicle).stem().string());
  VehicleRun r;
  r.csv = test::run_park_then_drive(run, dir);
  fs::remove_all(dir);
  if (!r.csv) return r;
  const double tire_mass = test::tire_file_mass(run.tire);
  EXPECT_GT(tire_mass, 0);
  r.weight = test::vehicle_mass_by_hand(vehicle, tire_mass, centre_bodies, r.wheels, extra_masses) * 9.81;
  r.load = test::mean_total_load(*r.csv, r.wheels, 3.0, 4.0);
  r.s = test::straightness_after(*r.csv, 4.0);
  return r;
}

double mean_load(const ::test::Csv& csv, const std::string& column, double t0, double t1) {
  const int t = csv.column("t"), c = csv.column(column);
  double sum = 0;
  int n = 0;
  for (const auto& row : csv.rows)
    if (row[t] >= t0 && row[t] <= t1) sum += row[c], ++n;
  return n ? sum / n : 0.0;
}

TEST(SaeLeafspringVehicles, ParkedTheyWeighWhatTheirFilesSayAndTheyDriveLikeChronosReplica) {
  if (!fs::exists(kCorpus / "uaz/vehicle/UAZBUS_SAEVehicle.json")) GTEST_SKIP() << "no Chrono corpus";
  VehicleRun runs[2];
  const char* vehicles[] = {"uaz/vehicle/UAZBUS_SAEVehicle.json", "uaz/vehicle/UAZBUS_SAEVehicle_replica.json"};
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(vehicles[i]);
    VehicleRun& r = runs[i];
    r = park_then_drive(vehicles[i]);
    ASSERT_TRUE(r.csv);
    ASSERT_GT(r.csv->rows.size(), 250u);
    EXPECT_EQ(r.wheels, 4);
    EXPECT_NEAR(r.load, r.weight, 5e-3 * r.weight);
    EXPECT_GT(r.s.end_speed, 2.0);
    EXPECT_GT(r.s.distance, 2.0);
    EXPECT_LT(std::abs(r.s.yaw_change), 5e-3 * r.s.distance);
    EXPECT_LT(std::abs(r.s.sideways), 0.04 * r.s.distance);
    std::printf("%s: weight %.1f N, parked load %.1f N; %.2f m, yaw change %.2e rad, sideways %.3f m, %.3f m/s\n",
                vehicles[i], r.weight, r.load, r.s.distance, r.s.yaw_change, r.s.sideways, r.s.end_speed);
  }
  const VehicleRun &sae = runs[0], &replica = runs[1];
  EXPECT_NEAR(sae.weight, replica.weight, 1e-9 * replica.weight) << "the replica's masses are the SAE files'";
  for (const char* w : {"Fz_0L", "Fz_0R", "Fz_1L", "Fz_1R"}) {
    const double a = mean_load(*sae.csv, w, 3.0, 4.0), b = mean_load(*replica.csv, w, 3.0, 4.0);
    EXPECT_NEAR(a, b, 5e-3 * b) << w;
  }
  EXPECT_NEAR(sae.s.end_speed, replica.s.end_speed, 1e-2 * replica.s.end_speed);
  EXPECT_NEAR(sae.s.yaw_change, replica.s.yaw_change, 0.05 * std::abs(replica.s.yaw_change) + 1e-4);
}

}  // namespace
}  // namespace motive
