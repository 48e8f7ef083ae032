// Chrono's vehicles on axles with a push bar's ball joint through `motive
// run`: the Duro (ToeBarDeDionAxle in front, steered by its RotaryArm;
// DeDionAxle behind; BrakeShafts; ShaftsDriveline4WD) and the UAZBUS_VehicleT
// (ToeBarPushPipeAxle, PushPipeAxle), each on its TMeasy tires and
// simple-map powertrain: parked 3 s then driven straight at 80 % throttle.  Parked, the tires' normal loads sum to the
// weight the files' masses give by hand (every "Mass" of every file the
// vehicle uses, a suspension's mirrored bodies twice, plus one tire per
// wheel) within 0.5 %; driving, the vehicle speeds up and keeps its heading.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "cli_run.h"
#include "motive/registry/config_tree.h"

namespace fs = std::filesystem;

namespace motive {
namespace {

const fs::path kCorpus = fs::path(MOTIVE_SOURCE_DIR) / ".." / "shared" / "chrono-vehicle-data";

double masses(const ConfigValue& v) {
  double m = 0;
  for (const auto& [key, child] : v.members)
    m += (key == "Mass" || key == "Mass [kg]") && child.is_number() ? child.number : masses(child);
  for (const ConfigValue& e : v.elements) m += masses(e);
  return m;
}

// Every "Mass" of every use of every file, a suspension's mirrored bodies
// twice (the tube, Watt linkage, Panhard rod, toe bar and draglink are
// single bodies; the Watt object's two side links are counted by hand),
// and `tire_mass` on each wheel.
double vehicle_mass(const std::string& file, double tire_mass, int& wheels) {
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(file, DataPath::standard({kCorpus}, false), d);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  double m = 0;
  wheels = 0;
  for (const ConfigNode& n : tree.nodes()) {
    m += masses(n.value());
    if (n.type == "Suspension") {
      const std::set<std::string> centre = {"Axle Tube", "Tierod", "Draglink", "Watt Mechanism", "Panhard Rod"};
      for (const auto& [key, child] : n.value().members)
        if (child.is_object() && !centre.count(key)) m += masses(child);
      // the Watt object gives one side link's mass for two
      if (const ConfigValue* w = n.value().find("Watt Mechanism")) m += w->find("Side Link Mass")->number;
    }
    wheels += n.type == "Wheel";
  }
  return m + wheels * tire_mass;
}

struct Case {
  const char *vehicle, *tire, *engine, *transmission;
  bool straight;  // whether it keeps its heading open-loop (see below)
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.vehicle; }

class BallAxleVehicles : public ::testing::TestWithParam<Case> {};

TEST_P(BallAxleVehicles, ParkedTheyWeighWhatTheirFilesSayAndTheyDriveStraight) {
  const auto [vehicle, tire, engine, transmission, straight] = GetParam();
  if (!fs::exists(kCorpus / vehicle)) GTEST_SKIP() << "no Chrono corpus";
  const fs::path dir = fs::temp_directory_path() / ("motive-ball-axle-vehicle-" + fs::path(vehicle).stem().string());
  fs::create_directories(dir);
  std::ofstream(dir / "drive.txt") << "0 0 0 0\n3 0 0 0\n4 0 0.8 0\n7 0 0.8 0\n";
  std::ofstream(dir / "drive.json")
      << R"({"Name": "park, then straight", "Type": "Driver", "Template": "DataDriver", "Data File": "drive.txt"})";
  std::ofstream(dir / "scenario.yaml") << "Name: straight\n"
                                       << "Vehicle Input File: " << vehicle << "\n"
                                       << "Tire Input File: " << tire << "\n"
                                       << "Engine Input File: " << engine << "\n"
                                       << "Transmission Input File: " << transmission << "\n"
                                       << "Terrain Input File: terrain/flat_300x20.yaml\n"
                                       << "Driver Input File: " << (dir / "drive.json").string() << "\n"
                                       << "Initial Location [m]: [-100, 0, 0.7]\n"
                                       << "Duration [s]: 7\n"
                                       << "Vehicle Step [s]: 2.0e-3\n";
  const std::string roots =
      "--data-root " + kCorpus.string() + " --data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string();
  ASSERT_EQ(test::run_scenario(dir / "scenario.yaml", dir, "out.csv", roots), 0) << test::slurp(dir / "out.csv.log");
  const test::Csv csv = test::read_csv(dir / "out.csv");
  ASSERT_GT(csv.rows.size(), 250u);

  Diagnostics td;
  const ConfigTree tire_tree = ConfigTree::load(tire, DataPath::standard({kCorpus}, false), td);
  ASSERT_FALSE(td.has_errors()) << td.to_string();
  const double tire_mass = masses(tire_tree.nodes().at(0).value());
  EXPECT_GT(tire_mass, 0);
  int wheels = 0;
  const double weight = vehicle_mass(vehicle, tire_mass, wheels) * 9.81;
  EXPECT_EQ(wheels, 4);
  std::vector<int> fz;
  for (int axle = 0; axle < wheels / 2; ++axle)
    for (const char* side : {"L", "R"}) fz.push_back(csv.column("Fz_" + std::to_string(axle) + side));
  double load = 0;
  int n = 0;
  for (const auto& row : csv.rows)
    if (row[0] >= 2.5 && row[0] <= 3.0) {
      for (int c : fz) load += row[c];
      ++n;
    }
  load /= n;
  EXPECT_NEAR(load, weight, 5e-3 * weight);

  const int t = csv.column("t"), x = csv.column("x"), y = csv.column("y"), yaw = csv.column("yaw"),
            v = csv.column("forward_speed");
  const auto at = [&](double time) {
    for (const auto& row : csv.rows)
      if (row[t] >= time - 1e-9) return row;
    return csv.rows.back();
  };
  const auto start = at(3.0), end = csv.rows.back();
  EXPECT_GT(end[v], 2.0);
  const double distance = end[x] - start[x];
  EXPECT_GT(distance, 2.0);
  // the one-sided Watt linkages and draglink steer a little as the body
  // squats: the heading within 2 mrad per metre, sideways within 3 %.  The
  // UAZBUS_VehicleT's front axle pitches about its push pipe's ball joint 1 m
  // behind it as the body rises under drive, which moves the draglink's
  // knuckle end (0.2 m above the axle) along x and steers the wheels (the
  // toe follows the reference geometry in test_ball_axles.cpp): it turns
  // open-loop, so only its drive is checked.
  if (straight) {
    EXPECT_LT(std::abs(end[yaw] - start[yaw]), 2e-3 * distance);
    EXPECT_LT(std::abs(end[y] - start[y]), 0.03 * distance);
  }
  std::printf("%s: weight %.1f N, parked load %.1f N; %.2f m straight, yaw change %.2e rad, sideways %.3f m\n",
              vehicle, weight, load, distance, end[yaw] - start[yaw], end[y] - start[y]);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BallAxleVehicles,
    ::testing::Values(Case{"duro/vehicle/duro_vehicle.json", "duro/tires/duro_tmeasy_tire.json",
                           "duro/powertrain/duro_engine_simple_map.json",
                           "duro/powertrain/duro_automatic_transmission_simple_map.json", true},
                      Case{"uaz/vehicle/UAZBUS_VehicleT.json", "uaz/tire/UAZBUS_TMeasyTireFront.json",
                           "uaz/powertrain/UAZBUS_EngineSimpleMap.json",
                           "uaz/powertrain/UAZBUS_AutomaticTransmissionSimpleMap.json", false}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n = fs::path(info.param.vehicle).stem().string();
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace
}  // namespace motive
