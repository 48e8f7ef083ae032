// The M113 (configs/vehicles/m113) built as `motive run` builds it, on flat
// rigid ground, for the tracked-vehicle tests (test_tracked_vehicle*.cpp):
// the scenario of m113_accel.yaml with a chosen vehicle file and step, the
// loop of synchronize / step / advance, and the ground's normal forces on
// each side's shoes.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "run_assembly.h"
#include "session.h"

namespace motive::m113 {

namespace fs = std::filesystem;

inline const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";

struct M113 {
  fs::path dir;
  DataPath data;
  Diagnostics d;
  ConfigTree tree;
  cli::RunSettings settings;
  PluginRegistry registry{{MOTIVE_TEST_PLUGIN_DIR}};  // outlives the subsystems its plugins made
  cli::RunAssembly a;
  std::vector<Subsystem*> loop;
  std::set<int> shoes[2];

  // The scenario as m113_accel.yaml's, with `vehicle` (relative to configs/).
  bool load(const std::string& name, const std::string& vehicle = "vehicles/m113/M113_Vehicle_SinglePin.yaml",
            double step = 5e-4) {
    dir = fs::temp_directory_path() / ("motive-m113-" + name);
    fs::create_directories(dir);
    std::ofstream(dir / "scenario.yaml") << "Name: " << name << "\n"
                                         << "Vehicle Input File: " << vehicle << "\n"
                                         << "Engine Input File: vehicles/m113/M113_EngineSimple.yaml\n"
                                         << "Transmission Input File: "
                                            "vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml\n"
                                         << "Terrain Input File: terrain/flat_300x20.yaml\n"
                                         << "Driver Input File: drivers/DataDriver_Brake.json\n"
                                         << "Initial Location [m]: [0, 0, 0.6]\n"
                                         << "Vehicle Step [s]: " << step << "\n";
    data = DataPath::standard({kConfigs}, false);
    tree = ConfigTree::load((dir / "scenario.yaml").string(), data, d);
    registry.discover(d);
    settings = cli::read_run_settings(tree.files()[0]->root, "", d);
    return !d.has_errors() && cli::instantiate_subsystems(a, tree, registry, data, d);
  }
  void build() {
    cli::build_system(a, settings);
    loop = {a.vehicle.get(), a.engine.get(), a.transmission.get(), a.terrain.get()};
    for (int side = 0; side < 2; ++side) {
      const TrackAssemblySubsystem* t = track(side);
      for (int k = 0; k < t->num_shoes(); ++k) shoes[side].insert(t->shoe_body(k).index);
    }
  }
  ~M113() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  const TrackAssemblySubsystem* track(int side) const {
    int seen = 0;
    for (int i = 0; i < a.vehicle_sub->num_children(); ++i)
      if (std::string(a.vehicle_sub->child(i)->category()) == TrackAssemblySubsystem::kCategory && seen++ == side)
        return static_cast<const TrackAssemblySubsystem*>(a.vehicle_sub->child(i));
    return nullptr;
  }
  void step(const DriverInputs& in) {
    System& sys = a.system;
    sys.clear_external_loads();
    for (Subsystem* s : loop) ASSERT_TRUE(s->synchronize(sys.time(), in).ok) << s->name();
    sys.step(settings.step);
    for (Subsystem* s : loop) ASSERT_TRUE(s->advance(settings.step).ok) << s->name();
  }
  // The ground's vertical force on each side's shoes, N.
  std::array<double, 2> ground_normal_forces() const {
    const System& sys = a.system;
    std::array<double, 2> f{0, 0};
    for (const ContactPoint& c : sys.contacts()) {
      const int ba = sys.contact_shape(c.shape_A).body.index, bc = sys.contact_shape(c.shape_C).body.index;
      for (int side = 0; side < 2; ++side) {
        if (shoes[side].count(ba) && bc == kGround.index) f[side] += c.force_W.z();
        if (shoes[side].count(bc) && ba == kGround.index) f[side] -= c.force_W.z();
      }
    }
    return f;
  }
  double weight() const {
    double m = 0;
    for (int i = 0; i < a.system.num_bodies(); ++i)
      if (!a.system.body_fixed(BodyId{i})) m += a.system.body_mass(BodyId{i});
    return -m * a.system.gravity().z();
  }
};

}  // namespace motive::m113
