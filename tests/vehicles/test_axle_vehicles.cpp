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
// every file, a suspension's left-side bodies twice, and `tire_mass` on each
// wheel (`wheels` counts them).
double vehicle_mass(const std::string& file, double tire_mass, int& wheels) {
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(file, DataPath::standard({kCorpus}, false), d);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  double m = 0;
  wheels = 0;
  for (const ConfigNode& n : tree.nodes()) {
    m += masses(n.value());
    // a suspension's bodies stand for two (Chrono mirrors the left side's),
    // but for those on the centre line
    if (n.type == "Suspension") {
      std::set<std::string> centre;
      if (n.template_name == "SolidAxle") centre = {"Axle Tube", "Trackbar", "Tierod", "Draglink", "Bell Crank"};
      if (n.template_name == "RigidPinnedAxle") centre = {"Tube"};
      if (n.template_name == "LeafspringAxle") centre = {"Axle Tube"};
      if (n.template_name == "ToeBarLeafspringAxle") centre = {"Axle Tube", "Tierod", "Draglink"};
      for (const auto& [key, child] : n.value().members)
        if (child.is_object() && !centre.count(key)) m += masses(child);
    }
    wheels += n.type == "Wheel";
  }
  return m + wheels * tire_mass;
}

TEST(AxleVehicles, ParkedTheyWeighWhatTheirFilesSayAndTheyDriveStraight) {
  if (!fs::exists(kCorpus / "generic/vehicle/Vehicle_SolidAxles.json")) GTEST_SKIP() << "no Chrono corpus";
  struct Case {
    const char *vehicle, *tire, *engine, *transmission;
  };
  const char* generic_tire = "generic/tire/FialaTire.json";
  const char* generic_engine = "generic/powertrain/EngineShafts.json";
  const char* generic_transmission = "generic/powertrain/AutomaticTransmissionShafts.json";
  for (const auto& [vehicle, tire, engine, transmission] :
       {Case{"generic/vehicle/Vehicle_SolidAxles.json", generic_tire, generic_engine, generic_transmission},
        Case{"generic/vehicle_multisteer/Vehicle_DualFront_Independent.json", generic_tire, generic_engine,
             generic_transmission},
        Case{"generic/vehicle_multisteer/Vehicle_DualFront_Shared.json", generic_tire, generic_engine,
             generic_transmission},
        Case{"generic/vehicle/Vehicle_RigidSuspension.json", generic_tire, generic_engine, generic_transmission},
        Case{"generic/vehicle/Vehicle_RigidPinnedAxle.json", generic_tire, generic_engine, generic_transmission},
        Case{"uaz/vehicle/UAZBUS_Vehicle.json", "uaz/tire/UAZBUS_TMeasyTireFront.json",
             "uaz/powertrain/UAZBUS_EngineSimpleMap.json", "uaz/powertrain/UAZBUS_AutomaticTransmissionSimpleMap.json"},
        Case{"uaz/vehicle/UAZ469_Vehicle.json", "uaz/tire/UAZBUS_TMeasyTireFront.json",
             "uaz/powertrain/UAZBUS_EngineSimpleMap.json",
             "uaz/powertrain/UAZBUS_AutomaticTransmissionSimpleMap.json"}}) {
    SCOPED_TRACE(vehicle);
    const fs::path dir = fs::temp_directory_path() / ("motive-axle-vehicle-" + fs::path(vehicle).stem().string());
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
                                         << "Initial Location [m]: [-100, 0, 0.5]\n"
                                         << "Duration [s]: 6\n"
                                         << "Vehicle Step [s]: 2.0e-3\n";
    const std::string roots =
        "--data-root " + kCorpus.string() + " --data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string();
    ASSERT_EQ(test::run_scenario(dir / "scenario.yaml", dir, "out.csv", roots), 0) << test::slurp(dir / "out.csv.log");
    const test::Csv csv = test::read_csv(dir / "out.csv");
    ASSERT_GT(csv.rows.size(), 250u);

    // the tire file's mass, the wheels counted in the vehicle's files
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

    // parked: the mean load over [1.5, 2] s (the Fiala tire's undamped
    // bounce averages out)
    double load = 0;
    int n = 0;
    for (const auto& row : csv.rows)
      if (row[0] >= 1.5 && row[0] <= 2.0) {
        for (int c : fz) load += row[c];
        ++n;
      }
    load /= n;
    EXPECT_NEAR(load, weight, 5e-3 * weight) << wheels << " wheels";

    // driving: faster, and straight within what open-loop driving allows:
    // the settled generic solid axles roll the body (their single motion),
    // cambering the wheels, and the one-sided draglinks steer both wheels a
    // little as the body squats (bump steer): the heading within 2 mrad per
    // metre travelled, sideways within 3 % of the distance
    const int t = csv.column("t"), x = csv.column("x"), y = csv.column("y"), yaw = csv.column("yaw"),
              v = csv.column("forward_speed");
    const auto at = [&](double time) {
      for (const auto& row : csv.rows)
        if (row[t] >= time - 1e-9) return row;
      return csv.rows.back();
    };
    const auto start = at(2.0), end = csv.rows.back();
    EXPECT_GT(end[v], 2.0);
    const double distance = end[x] - start[x];
    EXPECT_GT(distance, 2.0);
    EXPECT_LT(std::abs(end[yaw] - start[yaw]), 2e-3 * distance);
    EXPECT_LT(std::abs(end[y] - start[y]), 0.03 * distance);
    std::printf("%s: weight %.1f N, parked load %.1f N; %.2f m straight, yaw change %.2e rad, sideways %.3f m\n",
                vehicle, weight, load, distance, end[yaw] - start[yaw], end[y] - start[y]);
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace motive
