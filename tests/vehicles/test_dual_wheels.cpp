// Dual wheels (an axle's "Wheel Separation" with inside and outside wheel
// files; Chrono::Vehicle ChAxle, release 9/10) on Chrono's city bus
// (citybus/vehicle/CityBus_Vehicle.json: the rear axle carries four wheels),
// built as `motive run` builds it on its TMeasy tires and flat ground:
//  - the rear axle has four wheel ports at -/+ half the separation from each
//    spindle's centre (inner inboard, outer outboard), each with its own tire;
//  - parked, the tires carry the bus's weight (statics: the sum of its
//    bodies' masses times g, 0.5 %), and each rear side's inner and outer
//    tires share that side's load equally (same spindle, same deflection on
//    level ground: by hand, within 3 %);
//  - at half throttle it drives off straight, its four rear tires pulling.
// (Set down a few centimetres above its rest height, braked for 4 s:
// settled over the fourth second.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "run_assembly.h"
#include "session.h"

namespace fs = std::filesystem;

namespace motive {
namespace {

const fs::path kCorpus = fs::path(MOTIVE_SOURCE_DIR) / ".." / "shared" / "chrono-vehicle-data";

struct Loaded {
  fs::path dir;
  DataPath data = DataPath::standard({kCorpus}, false);
  Diagnostics d;
  ConfigTree tree;
};

void load(Loaded& l, const std::string& name, const std::string& tire) {
  l.dir = fs::temp_directory_path() / ("motive-dual-wheels-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(l.dir);
  std::ofstream(l.dir / "ground.yaml") << R"(Name: Flat 400 x 100
Type: Terrain
Template: RigidTerrain
Patches:
  - Location: [100, 0, 0]
    Orientation: [1, 0, 0, 0]
    Geometry:
      Dimensions: [400, 100, 2]
    Contact Material:
      Coefficient of Friction: 0.9
      Coefficient of Restitution: 0.01
)";
  std::ofstream(l.dir / "drive.txt") << "0 0 0 1\n4.0 0 0 1\n4.001 0 0.5 0\n100 0 0.5 0\n";
  std::ofstream(l.dir / "drive.json")
      << R"({"Name": "D", "Type": "Driver", "Template": "DataDriver", "Data File": "drive.txt"})";
  std::ofstream(l.dir / "scenario.yaml") << "Name: city bus\n"
                                         << "Vehicle Input File: citybus/vehicle/CityBus_Vehicle.json\n"
                                         << "Tire Input File: " << tire << "\n"
                                         << "Engine Input File: citybus/powertrain/CityBus_EngineSimpleMap.json\n"
                                         << "Transmission Input File: "
                                            "citybus/powertrain/CityBus_AutomaticTransmissionSimpleMap.json\n"
                                         << "Terrain Input File: " << (l.dir / "ground.yaml").string() << "\n"
                                         << "Driver Input File: " << (l.dir / "drive.json").string() << "\n"
                                         << "Initial Location [m]: [0, 0, -0.04]\n"
                                         << "Duration [s]: 9\n"
                                         << "Vehicle Step [s]: 2.0e-3\n"
                                         << "Integrator:\n  Mode: fast\n";
  l.tree = ConfigTree::load((l.dir / "scenario.yaml").string(), l.data, l.d);
}

TEST(DualWheels, TheCityBusParksOnItsSixTiresAndDrivesOff) {
  if (!fs::exists(kCorpus / "citybus/vehicle/CityBus_Vehicle.json")) GTEST_SKIP() << "no Chrono corpus";
  Loaded l;
  load(l, "bus", "citybus/tire/CityBus_TMeasyTire.json");
  ASSERT_FALSE(l.d.has_errors()) << l.d.to_string();
  PluginRegistry registry({MOTIVE_TEST_PLUGIN_DIR});
  registry.discover(l.d);
  const cli::RunSettings settings = cli::read_run_settings(l.tree.files()[0]->root, "", l.d);
  cli::RunAssembly a;
  ASSERT_TRUE(cli::instantiate_subsystems(a, l.tree, registry, l.data, l.d)) << l.d.to_string();
  cli::build_system(a, settings);
  System& system = a.system;

  // the ports: two front wheels, four rear, in Chrono's order
  ASSERT_EQ(a.tires.size(), 6u);
  const std::vector<std::string> labels{"0L", "0R", "1LI", "1RI", "1LO", "1RO"};
  EXPECT_EQ(a.tire_labels, labels);
  const double half = 0.33528 / 2;  // the file's "Wheel Separation" / 2
  const double offsets[6] = {0, 0, -half, +half, +half, -half};
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(a.mounts[k].offset, offsets[k]) << labels[k];
  EXPECT_EQ(a.spindles[2].index, a.spindles[4].index);  // inner and outer left share the left spindle
  EXPECT_EQ(a.spindles[3].index, a.spindles[5].index);

  double mass = 0;
  for (int i = 0; i < system.num_bodies(); ++i)
    if (!system.body_fixed(BodyId{i})) mass += system.body_mass(BodyId{i});
  const double weight = mass * system.gravity().norm();

  std::vector<Subsystem*> loop{a.vehicle.get()};
  for (auto& t : a.tires) loop.push_back(t.get());
  loop.push_back(a.engine.get());
  loop.push_back(a.transmission.get());
  loop.push_back(a.terrain.get());
  auto* driver = static_cast<DriverSubsystem*>(a.driver.get());
  const double h = settings.step;
  double load[6] = {}, lateral[6] = {}, fx_rear = 0;
  int parked_samples = 0, driving_samples = 0;
  double y_max = 0;
  while (system.time() < settings.duration - 1e-9) {
    const double t = system.time();
    ASSERT_TRUE(driver->synchronize(t, {}).ok);
    const DriverInputs in = driver->inputs();
    system.clear_external_loads();
    for (Subsystem* s : loop) ASSERT_TRUE(s->synchronize(t, in).ok) << s->name();
    if (t > 3.0 && t < 4.0) {  // settled, braked
      for (int k = 0; k < 6; ++k) {
        const TireSubsystem::Report r = static_cast<const TireSubsystem*>(a.tires[k].get())->report();
        load[k] += r.force_K.z();
        // the contact points' lateral positions in the chassis frame
        lateral[k] = (system.body(a.chassis).R_WB.transpose() * (r.point_W - system.body(a.chassis).p_W)).y();
      }
      ++parked_samples;
    }
    if (t > 5.0) {
      for (int k = 2; k < 6; ++k) fx_rear += static_cast<const TireSubsystem*>(a.tires[k].get())->report().force_K.x();
      ++driving_samples;
      y_max = std::max(y_max, std::fabs(system.body(a.chassis).p_W.y()));
    }
    system.step(h);
    for (Subsystem* s : loop) ASSERT_TRUE(s->advance(h).ok) << s->name();
  }
  ASSERT_GT(parked_samples, 100);
  double total = 0;
  for (double& f : load) total += (f /= parked_samples);
  EXPECT_NEAR(total, weight, 0.005 * weight) << "tires carry " << total << " N of " << weight << " N";
  EXPECT_NEAR(load[2], load[4], 0.03 * load[4]) << "left inner " << load[2] << " N, outer " << load[4];
  EXPECT_NEAR(load[3], load[5], 0.03 * load[5]) << "right inner " << load[3] << " N, outer " << load[5];
  EXPECT_GT(load[2], 0.1 * total);  // each rear tire carries its share, none is off the ground
  // outer outboard of inner by the separation, on both sides (the file's
  // geometry; the rear axle has no camber to shift the patches)
  EXPECT_NEAR(lateral[4] - lateral[2], 2 * half, 2e-3) << "left outer " << lateral[4] << ", inner " << lateral[2];
  EXPECT_NEAR(lateral[3] - lateral[5], 2 * half, 2e-3) << "right inner " << lateral[3] << ", outer " << lateral[5];
  EXPECT_GT(lateral[2], 0.3);
  EXPECT_LT(lateral[3], -0.3);
  const BodyKinematics& c = system.body(a.chassis);
  const double speed = c.v_W.dot(c.R_WB.col(0));
  EXPECT_GT(speed, 0.5) << "the bus did not drive off";
  EXPECT_GT(fx_rear / std::max(driving_samples, 1), 0.0);  // the driven rear tires push
  EXPECT_LT(y_max, 0.1);  // straight (it drifts 3 cm right over its first 2.5 m)
  std::printf("city bus: %.0f kg; tires %.0f N of %.0f N; rear left inner/outer %.0f/%.0f N, right %.0f/%.0f N; "
              "%.2f m/s after 5 s of half throttle\n",
              mass, total, weight, load[2], load[4], load[3], load[5], speed);
  fs::remove_all(l.dir);
}

}  // namespace
}  // namespace motive
