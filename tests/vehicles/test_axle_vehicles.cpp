// Chrono's generic vehicles on solid and rigid axles (Vehicle_SolidAxles,
// the multi-steer Vehicle_DualFront_Independent / _Shared,
// Vehicle_RigidSuspension, Vehicle_RigidPinnedAxle) through `motive run`:
// on the generic folder's Fiala tires and shafts powertrain, parked 2 s then
// driven straight at 40 % throttle.  Parked, the tires' normal loads sum to
// the weight that the files' masses give by hand (every "Mass" of every
// file the vehicle uses, a suspension's mirrored bodies twice, plus one tire
// per wheel) within 0.5 %; driving, the vehicle speeds up and keeps its
// heading.  Chrono's UAZBUS and UAZ469 (RotaryArm, ToeBarLeafspringAxle,
// LeafspringAxle) on their TMeasy tires and simple-map powertrain, too.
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

// the bodies each axle template builds once, on the centre line
std::set<std::string> centre_bodies(const ConfigNode& n) {
  if (n.template_name == "SolidAxle") return {"Axle Tube", "Trackbar", "Tierod", "Draglink", "Bell Crank"};
  if (n.template_name == "RigidPinnedAxle") return {"Tube"};
  if (n.template_name == "LeafspringAxle") return {"Axle Tube"};
  if (n.template_name == "ToeBarLeafspringAxle") return {"Axle Tube", "Tierod", "Draglink"};
  return {};
}

TEST(AxleVehicles, ParkedTheyWeighWhatTheirFilesSayAndTheyDriveStraight) {
  if (!fs::exists(kCorpus / "generic/vehicle/Vehicle_SolidAxles.json")) GTEST_SKIP() << "no Chrono corpus";
  const char* generic_tire = "generic/tire/FialaTire.json";
  const char* generic_engine = "generic/powertrain/EngineShafts.json";
  const char* generic_transmission = "generic/powertrain/AutomaticTransmissionShafts.json";
  const char* uaz_tire = "uaz/tire/UAZBUS_TMeasyTireFront.json";
  const char* uaz_engine = "uaz/powertrain/UAZBUS_EngineSimpleMap.json";
  const char* uaz_transmission = "uaz/powertrain/UAZBUS_AutomaticTransmissionSimpleMap.json";
  for (const char* vehicle :
       {"generic/vehicle/Vehicle_SolidAxles.json", "generic/vehicle_multisteer/Vehicle_DualFront_Independent.json",
        "generic/vehicle_multisteer/Vehicle_DualFront_Shared.json", "generic/vehicle/Vehicle_RigidSuspension.json",
        "generic/vehicle/Vehicle_RigidPinnedAxle.json", "uaz/vehicle/UAZBUS_Vehicle.json",
        "uaz/vehicle/UAZ469_Vehicle.json"}) {
    SCOPED_TRACE(vehicle);
    const bool uaz = std::string(vehicle).rfind("uaz/", 0) == 0;
    test::ParkThenDrive run{vehicle, uaz ? uaz_tire : generic_tire, uaz ? uaz_engine : generic_engine,
                            uaz ? uaz_transmission : generic_transmission};
    run.initial_height_m = 0.5;
    const fs::path dir = fs::temp_directory_path() / ("motive-axle-vehicle-" + fs::path(vehicle).stem().string());
    const auto csv = test::run_park_then_drive(run, dir);
    ASSERT_TRUE(csv);
    ASSERT_GT(csv->rows.size(), 250u);

    const double tire_mass = test::tire_file_mass(run.tire);
    EXPECT_GT(tire_mass, 0);
    int wheels = 0;
    const double weight = test::vehicle_mass_by_hand(vehicle, tire_mass, centre_bodies, wheels) * 9.81;
    // parked: the mean load over [1.5, 2] s (the Fiala tire's undamped
    // bounce averages out)
    const double load = test::mean_total_load(*csv, wheels, 1.5, 2.0);
    EXPECT_NEAR(load, weight, 5e-3 * weight) << wheels << " wheels";

    // driving: faster, and straight within what open-loop driving allows:
    // the settled generic solid axles roll the body (their single motion),
    // cambering the wheels, and the one-sided draglinks steer both wheels a
    // little as the body squats (bump steer): the heading within 2 mrad per
    // metre travelled, sideways within 3 % of the distance
    const test::Straightness s = test::straightness_after(*csv, 2.0);
    EXPECT_GT(s.end_speed, 2.0);
    EXPECT_GT(s.distance, 2.0);
    EXPECT_LT(std::abs(s.yaw_change), 2e-3 * s.distance);
    EXPECT_LT(std::abs(s.sideways), 0.03 * s.distance);
    std::printf("%s: weight %.1f N, parked load %.1f N; %.2f m straight, yaw change %.2e rad, sideways %.3f m\n",
                vehicle, weight, load, s.distance, s.yaw_change, s.sideways);
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace motive
