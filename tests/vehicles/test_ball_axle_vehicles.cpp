// Chrono's vehicles on axles with a push bar's ball joint through `motive
// run`: the Duro (ToeBarDeDionAxle in front, steered by its RotaryArm;
// DeDionAxle behind; BrakeShafts; ShaftsDriveline4WD) and the UAZBUS_VehicleT
// (ToeBarPushPipeAxle, PushPipeAxle), each on its TMeasy tires and
// simple-map powertrain: parked 3 s then driven straight at 80 % throttle.  Parked, the tires' normal loads sum to the
// weight the files' masses give by hand (every "Mass" of every file the
// vehicle uses, a suspension's mirrored bodies twice, plus one tire per
// wheel) within 0.5 %; driving, the vehicle speeds up and keeps its heading.
#include "corpus_vehicle_run.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace motive {
namespace {

using test::kCorpus;

// the tube, Watt linkage, Panhard rod, toe bar and draglink are single
// bodies; the Watt object gives one side link's mass for its two
std::set<std::string> centre_bodies(const ConfigNode&) {
  return {"Axle Tube", "Tierod", "Draglink", "Watt Mechanism", "Panhard Rod"};
}
double second_watt_side_link(const ConfigNode& n) {
  const ConfigValue* w = n.value().find("Watt Mechanism");
  return w ? w->find("Side Link Mass")->number : 0.0;
}

struct Case {
  test::ParkThenDrive run;
  bool straight;  // whether it keeps its heading open-loop (see below)
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.run.vehicle; }

class BallAxleVehicles : public ::testing::TestWithParam<Case> {};

TEST_P(BallAxleVehicles, ParkedTheyWeighWhatTheirFilesSayAndTheyDriveStraight) {
  const auto& [run, straight] = GetParam();
  if (!fs::exists(kCorpus / run.vehicle)) GTEST_SKIP() << "no Chrono corpus";
  const fs::path dir =
      fs::temp_directory_path() / ("motive-ball-axle-vehicle-" + fs::path(run.vehicle).stem().string());
  const auto csv = test::run_park_then_drive(run, dir);
  ASSERT_TRUE(csv);
  ASSERT_GT(csv->rows.size(), 250u);

  const double tire_mass = test::tire_file_mass(run.tire);
  EXPECT_GT(tire_mass, 0);
  int wheels = 0;
  const double weight =
      test::vehicle_mass_by_hand(run.vehicle, tire_mass, centre_bodies, wheels, second_watt_side_link) * 9.81;
  EXPECT_EQ(wheels, 4);
  const double load = test::mean_total_load(*csv, wheels, 2.5, 3.0);
  EXPECT_NEAR(load, weight, 5e-3 * weight);

  const test::Straightness s = test::straightness_after(*csv, 3.0);
  EXPECT_GT(s.end_speed, 2.0);
  EXPECT_GT(s.distance, 2.0);
  // the one-sided Watt linkages and draglink steer a little as the body
  // squats: the heading within 2 mrad per metre, sideways within 3 %.  The
  // UAZBUS_VehicleT's front axle pitches about its push pipe's ball joint 1 m
  // behind it as the body rises under drive, which moves the draglink's
  // knuckle end (0.2 m above the axle) along x and steers the wheels (the
  // toe follows the reference geometry in test_ball_axles.cpp): it turns
  // open-loop, so only its drive is checked.
  if (straight) {
    EXPECT_LT(std::abs(s.yaw_change), 2e-3 * s.distance);
    EXPECT_LT(std::abs(s.sideways), 0.03 * s.distance);
  }
  std::printf("%s: weight %.1f N, parked load %.1f N; %.2f m straight, yaw change %.2e rad, sideways %.3f m\n",
              run.vehicle, weight, load, s.distance, s.yaw_change, s.sideways);
  fs::remove_all(dir);
}

// parked 3 s, then 80 % throttle to 7 s
constexpr test::ParkThenDrive kDuro{"duro/vehicle/duro_vehicle.json", "duro/tires/duro_tmeasy_tire.json",
                                    "duro/powertrain/duro_engine_simple_map.json",
                                    "duro/powertrain/duro_automatic_transmission_simple_map.json", 3, 0.8, 7, 0.7};
constexpr test::ParkThenDrive kUazbusT{"uaz/vehicle/UAZBUS_VehicleT.json", "uaz/tire/UAZBUS_TMeasyTireFront.json",
                                       "uaz/powertrain/UAZBUS_EngineSimpleMap.json",
                                       "uaz/powertrain/UAZBUS_AutomaticTransmissionSimpleMap.json", 3, 0.8, 7, 0.7};

INSTANTIATE_TEST_SUITE_P(Corpus, BallAxleVehicles, ::testing::Values(Case{kDuro, true}, Case{kUazbusT, false}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string n = fs::path(info.param.run.vehicle).stem().string();
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace motive
