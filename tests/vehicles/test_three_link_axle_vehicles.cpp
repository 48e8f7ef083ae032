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
#include <gtest/gtest.h>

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

// The vehicle's mass by hand from its files: every "Mass" of every use of
// every file, a suspension's left-side bodies twice (Chrono mirrors them),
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
      // the bodies on the centre line, built once
      std::set<std::string> centre = {"Axle Tube", "Triangular Link", "Panhard Rod"};
      if (n.template_name == "SolidBellcrankThreeLinkAxle") centre.insert({"Bellcrank", "Draglink"});
      if (n.template_name == "ToeBarRigidPanhardAxle") centre.insert({"Tierod", "Draglink"});
      for (const auto& [key, child] : n.value().members)
        if (child.is_object() && !centre.count(key)) m += masses(child);
    }
    wheels += n.type == "Wheel";
  }
  return m + wheels * tire_mass;
}

TEST(ThreeLinkAxleVehicles, ParkedTheyWeighWhatTheirFilesSayAndTheyDriveStraight) {
  if (!fs::exists(kCorpus / "MAN_Kat1/vehicle/MAN_5t_Vehicle_4WD.json")) GTEST_SKIP() << "no Chrono corpus";
  struct Case {
    const char *vehicle, *tire, *engine, *transmission;
  };
  const char* man_tire = "MAN_Kat1/tire/MAN_5t_TMeasyTire.json";
  const char* man_engine = "MAN_Kat1/powertrain/MAN_7t_EngineSimpleMap.json";
  const char* man_transmission = "MAN_Kat1/powertrain/MAN_7t_AutomaticTransmissionSimpleMap.json";
  const char* truck_engine = "truck/json/truck_EngineSimple.json";
  const char* truck_transmission = "truck/json/truck_AutomaticTransmissionSimpleMap.json";
  for (const auto& [vehicle, tire, engine, transmission] :
       {Case{"MAN_Kat1/vehicle/MAN_5t_Vehicle_4WD.json", man_tire, man_engine, man_transmission},
        Case{"MAN_Kat1/vehicle/MAN_7t_Vehicle_6WD.json", man_tire, truck_engine, truck_transmission},
        Case{"MAN_Kat1/vehicle/MAN_10t_Vehicle_8WD.json", man_tire, truck_engine, truck_transmission},
        Case{"truck/json/truck_Vehicle.json", "truck/json/truck_TMeasyTire.json", truck_engine, truck_transmission},
        Case{"gclass/vehicle/G500_Vehicle.json", "gclass/tire/G500_TMeasyTire.json",
             "gclass/powertrain/G500_EngineSimpleMap.json",
             "gclass/powertrain/G500_AutomaticTransmissionSimpleMap.json"}}) {
    SCOPED_TRACE(vehicle);
    const fs::path dir = fs::temp_directory_path() / ("motive-solid-axle-vehicle-" + fs::path(vehicle).stem().string());
    fs::create_directories(dir);
    std::ofstream(dir / "drive.txt") << "0 0 0 0\n2 0 0 0\n3 0 0.4 0\n6 0 0.4 0\n";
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
                                         << "Duration [s]: 6\n"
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
    std::vector<int> fz;
    for (int axle = 0; axle < wheels / 2; ++axle)
      for (const char* side : {"L", "R"}) fz.push_back(csv.column("Fz_" + std::to_string(axle) + side));

    // parked: the mean load over [1.5, 2] s
    double load = 0;
    int n = 0;
    for (const auto& row : csv.rows)
      if (row[0] >= 1.5 && row[0] <= 2.0) {
        for (int c : fz) load += row[c];
        ++n;
      }
    load /= n;
    EXPECT_NEAR(load, weight, 5e-3 * weight) << wheels << " wheels";

    // driving: faster, and straight (heading within 2 mrad per metre,
    // sideways within 3 % of the distance)
    const int t = csv.column("t"), x = csv.column("x"), y = csv.column("y"), yaw = csv.column("yaw"),
              v = csv.column("forward_speed");
    const auto at = [&](double time) {
      for (const auto& row : csv.rows)
        if (row[t] >= time - 1e-9) return row;
      return csv.rows.back();
    };
    const auto start = at(2.0), end = csv.rows.back();
    EXPECT_GT(end[v], 1.0);
    const double distance = end[x] - start[x];
    EXPECT_GT(distance, 1.0);
    EXPECT_LT(std::abs(end[yaw] - start[yaw]), 2e-3 * distance);
    EXPECT_LT(std::abs(end[y] - start[y]), 0.03 * distance);
    std::printf("%s: %d wheels, weight %.1f N, parked load %.1f N; %.2f m straight, yaw change %.2e rad, "
                "sideways %.3f m\n",
                vehicle, wheels, weight, load, distance, end[yaw] - start[yaw], end[y] - start[y]);
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace motive
