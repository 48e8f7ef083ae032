// Chrono's MAN 5t (4x4), 7t (6x6) and 10t (8x8) trucks and its 6x4 truck,
// on SolidThreeLinkAxle and SolidBellcrankThreeLinkAxle suspensions, and its
// G500 on RigidPanhardAxle and ToeBarRigidPanhardAxle, all with RotaryArm
// steering, through `motive run`: on their TMeasy tires, parked 2 s then
// driven straight.  The MAN 7t and 10t drive through Chrono's
// SimpleDrivelineXWD, which has no final drive: behind the MAN 7t map engine
// (1250 N m) and its 13:1 first gear they barely creep at 40 % throttle, so
// they run on the truck's EngineSimple (38 kN m, the final drive folded in)
// and gearbox, as the 6x4 truck does.  Parked, the tires' normal loads sum to the weight
// that the files' masses give by hand (every "Mass" of every file the vehicle
// uses, a suspension's mirrored bodies twice, plus the tire file's mass per
// wheel) within 0.5 %; driving, the vehicle speeds up and keeps its heading.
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

// the bodies on the centre line, built once
std::set<std::string> centre_bodies(const ConfigNode& n) {
  std::set<std::string> centre = {"Axle Tube", "Triangular Link", "Panhard Rod"};
  if (n.template_name == "SolidBellcrankThreeLinkAxle") centre.insert({"Bellcrank", "Draglink"});
  if (n.template_name == "ToeBarRigidPanhardAxle") centre.insert({"Tierod", "Draglink"});
  return centre;
}

TEST(ThreeLinkAxleVehicles, ParkedTheyWeighWhatTheirFilesSayAndTheyDriveStraight) {
  if (!fs::exists(kCorpus / "MAN_Kat1/vehicle/MAN_5t_Vehicle_4WD.json")) GTEST_SKIP() << "no Chrono corpus";
  const char* man_tire = "MAN_Kat1/tire/MAN_5t_TMeasyTire.json";
  const char* man_engine = "MAN_Kat1/powertrain/MAN_7t_EngineSimpleMap.json";
  const char* man_transmission = "MAN_Kat1/powertrain/MAN_7t_AutomaticTransmissionSimpleMap.json";
  const char* truck_engine = "truck/json/truck_EngineSimple.json";
  const char* truck_transmission = "truck/json/truck_AutomaticTransmissionSimpleMap.json";
  for (const test::ParkThenDrive& run :
       {test::ParkThenDrive{"MAN_Kat1/vehicle/MAN_5t_Vehicle_4WD.json", man_tire, man_engine, man_transmission},
        test::ParkThenDrive{"MAN_Kat1/vehicle/MAN_7t_Vehicle_6WD.json", man_tire, truck_engine, truck_transmission},
        test::ParkThenDrive{"MAN_Kat1/vehicle/MAN_10t_Vehicle_8WD.json", man_tire, truck_engine, truck_transmission},
        test::ParkThenDrive{"truck/json/truck_Vehicle.json", "truck/json/truck_TMeasyTire.json", truck_engine,
                            truck_transmission},
        test::ParkThenDrive{"gclass/vehicle/G500_Vehicle.json", "gclass/tire/G500_TMeasyTire.json",
                            "gclass/powertrain/G500_EngineSimpleMap.json",
                            "gclass/powertrain/G500_AutomaticTransmissionSimpleMap.json"}}) {
    SCOPED_TRACE(run.vehicle);
    const fs::path dir =
        fs::temp_directory_path() / ("motive-solid-axle-vehicle-" + fs::path(run.vehicle).stem().string());
    const auto csv = test::run_park_then_drive(run, dir);
    ASSERT_TRUE(csv);
    ASSERT_GT(csv->rows.size(), 250u);

    const double tire_mass = test::tire_file_mass(run.tire);
    EXPECT_GT(tire_mass, 0);
    int wheels = 0;
    const double weight = test::vehicle_mass_by_hand(run.vehicle, tire_mass, centre_bodies, wheels) * 9.81;
    // parked: the mean load over [1.5, 2] s
    const double load = test::mean_total_load(*csv, wheels, 1.5, 2.0);
    EXPECT_NEAR(load, weight, 5e-3 * weight) << wheels << " wheels";

    // driving: faster, and straight (heading within 2 mrad per metre,
    // sideways within 3 % of the distance)
    const test::Straightness s = test::straightness_after(*csv, 2.0);
    EXPECT_GT(s.end_speed, 1.0);
    EXPECT_GT(s.distance, 1.0);
    EXPECT_LT(std::abs(s.yaw_change), 2e-3 * s.distance);
    EXPECT_LT(std::abs(s.sideways), 0.03 * s.distance);
    std::printf("%s: %d wheels, weight %.1f N, parked load %.1f N; %.2f m straight, yaw change %.2e rad, "
                "sideways %.3f m\n",
                run.vehicle, wheels, weight, load, s.distance, s.yaw_change, s.sideways);
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace motive
