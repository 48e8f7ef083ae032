// Project Chrono's vehicle data, read as it is: every JSON file parses (but
// four that are malformed in the corpus itself), every node whose template
// Motive implements validates and builds, every other node gets the 'no
// plugin provides' message, and every vehicle's tree of files resolves.
#include "support/chrono_data.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>

namespace fs = std::filesystem;

namespace motive {
namespace {

// Malformed in the corpus (RapidJSON, which Chrono uses, rejects them too).
const std::set<std::string> kMalformed = {
    "M113/M113_TrackSystem.json",                   // "SpringK:" 100000 (colon inside the key)
    "M113/powertrain/M113_EngineSimpleMap.json",    // a second closing brace
    "M113_RS/powertrain/M113_EngineSimpleMap.json", // same
    "terrain/RigidSlope20.json",                    // missing comma
};

// Files the corpus's vehicles refer to that the corpus does not hold (older
// Chrono layouts: one-piece powertrains, moved vehicle files).
const std::set<std::string> kAbsentReferences = {
    "M113/TrackSystem.json",
    "Nissan_Patrol/json/suv_SimpleMapPowertrain.json",
    "Nissan_Patrol/suv_Vehicle.json",
    "VW_microbus/json/van_SimpleMapPowertrain.json",
    "VW_microbus/van_Vehicle.json",
    "audi/audi_Vehicle.json",
    "audi/json/audi_SimpleMapPowertrain.json",
    "citybus/powertrain/CityBus_SimpleMapPowertrain.json",
    "sedan/powertrain/Sedan_SimpleMapPowertrain.json",
    "truck/json/truck_SimpleCVTPowertrain.json",
    "truck/truck_Vehicle.json",
};

class ChronoCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = motive_test::chrono_data_dir();
    if (!fs::is_directory(root_)) GTEST_SKIP() << "no Chrono vehicle data at " << root_;
    root_ = fs::canonical(root_);
    for (const auto& e : fs::recursive_directory_iterator(root_))
      if (e.is_regular_file() && e.path().extension() == ".json")
        files_.push_back(e.path().lexically_relative(root_).generic_string());
    std::sort(files_.begin(), files_.end());
    data_ = DataPath::standard({root_}, false);
  }
  fs::path root_;
  std::vector<std::string> files_;
  DataPath data_;
};

TEST_F(ChronoCorpus, EveryFileParses) {
  int parsed = 0;
  std::set<std::string> failed;
  for (const std::string& f : files_) {
    Diagnostics d;
    const ConfigTree tree = ConfigTree::load(f, data_, d, false);
    if (tree.files().size() == 1 && !d.has_errors()) {
      ++parsed;
      continue;
    }
    failed.insert(f);
    // a syntax error names the file, line and column
    ASSERT_EQ(d.num_errors(), 1) << d.to_string();
    EXPECT_EQ(d.items()[0].to_string().rfind(f + ":", 0), 0u) << d.to_string();
    EXPECT_GT(d.items()[0].where.line, 0) << d.to_string();
    std::cout << "  malformed in the corpus: " << d.items()[0].to_string() << "\n";
  }
  std::cout << "parsed " << parsed << " of " << files_.size() << " JSON files\n";
  EXPECT_EQ(files_.size(), 526u);
  EXPECT_EQ(failed, kMalformed);
}

// Stand-ins for what a vehicle gives a subsystem: a chassis, a spindle on
// an upright, axle shafts, and a crankshaft and a driveshaft.
BuildContext harness(System& system, const ConfigNode& node) {
  const std::string& type = node.type;
  auto body = [&system](const char* name, const Vec3& p) {
    BodySpec b;
    b.name = name;
    b.position_W = p;
    return system.add_body(b);
  };
  auto shaft = [&system](const char* name) {
    ShaftSpec s;
    s.name = name;
    return system.add_shaft(s);
  };
  BuildContext ctx(system);
  ctx.chassis = body("harness chassis", {0, 0, 0.5});
  const BodyId upright = body("harness upright", {1.5, 0.8, 0.5});
  const BodyId spindle = body("harness spindle", {1.5, 0.9, 0.5});
  const bool on_wheel = type == "Wheel" || type == "Brake" || type == "Tire";
  ctx.attach_to = on_wheel ? spindle : ctx.chassis;
  // a chassis connector joins the front unit (chassis) to a rear unit
  if (type == "ChassisConnector") ctx.attach_to = body("harness rear chassis", {-2, 0, 0.5});
  ctx.reaction_body = upright;
  ctx.antiroll_bodies = {body("harness lower arm L", {1.5, 0.7, 0.3}), body("harness lower arm R", {1.5, -0.7, 0.3})};
  ctx.driven_axles = {{shaft("harness axle FL"), shaft("harness axle FR")},
                      {shaft("harness axle RL"), shaft("harness axle RR")}};
  // exactly one driven axle: a 2WD driveline, a track driveline's two sprockets
  if (node.template_name == "ShaftsDriveline2WD" || type == "TrackDriveline") ctx.driven_axles.resize(1);
  ctx.input_shaft = shaft("harness crankshaft");
  ctx.output_shaft = shaft("harness driveshaft");
  return ctx;
}

TEST_F(ChronoCorpus, NodesValidateOrHaveNoPlugin) {
  PluginRegistry registry({MOTIVE_TEST_PLUGIN_DIR});
  Diagnostics discovery;
  registry.discover(discovery);
  ASSERT_FALSE(discovery.has_errors()) << discovery.to_string();

  std::set<std::string> pairs, implemented, type_only, type_only_implemented;
  int nodes = 0, built = 0, unsupported = 0, missing_data = 0;
  for (const std::string& f : files_) {
    Diagnostics d;
    const ConfigTree tree = ConfigTree::load(f, data_, d, false);
    for (const ConfigNode& node : tree.nodes()) {
      ++nodes;
      // a file named by "Type" alone (cosim terrains, track parts) is no pair
      (node.type.empty() ? type_only : pairs).insert(node.label());
      Diagnostics v;
      if (node.type == "Vehicle" && registry.find(node.type, node.template_name)) {
        // a composite: its own keys validate; built from its whole tree, it
        // either builds or names what is missing (a template, a feature, a file)
        implemented.insert(node.label());
        EXPECT_TRUE(registry.validate(node, {}, v)) << f << ":\n" << v.to_string();
        Diagnostics dt, vt;
        const ConfigTree whole = ConfigTree::load(f, data_, dt);
        SubsystemPtr vehicle = registry.instantiate(whole.nodes().at(0), {}, data_, vt, &whole);
        if (vehicle) {
          System system;
          const Status st = vehicle->initialize(BuildContext{system});
          EXPECT_TRUE(st.ok) << f << ": " << st.message;
          ++built;
        } else {
          EXPECT_TRUE(vt.contains("no plugin provides") || vt.contains("not supported yet") ||
                      vt.contains("which Motive does not have yet") ||
                      dt.contains("cannot find"))
              << f << ":\n" << dt.to_string() << vt.to_string();
        }
        continue;
      }
      SubsystemPtr s = registry.instantiate(node, {}, data_, v);
      if (registry.find(node.type, node.template_name)) {
        (node.type.empty() ? type_only_implemented : implemented).insert(node.label());
        // a feature of a later issue (dual wheels, ANCF track bands), refused clearly
        if (!s && (v.contains("not supported yet") || v.contains("which Motive does not have yet"))) {
          ++unsupported;
          continue;
        }
        // a composite (a track assembly) builds its children from its tree:
        // the vehicles that name it build it, above
        if (!s && v.contains("must be built from a config tree")) continue;
        if (!s && v.contains("cannot find")) {  // a file the corpus names but does not ship (meshes)
          ++missing_data;
          continue;
        }
        // (Chrono's MTV axle files give the spindles the moments [0, 1.035, 0]:
        // they build, their wheels complete the inertia; see
        // tests/suspensions/test_three_link_axles.cpp)
        ASSERT_TRUE(s) << f << ":\n" << v.to_string();
        EXPECT_EQ(v.num_errors(), 0) << v.to_string();
        System system;
        const Status st = s->initialize(harness(system, node));
        EXPECT_TRUE(st.ok) << f << ": " << st.message;
        ++built;
      } else {
        EXPECT_FALSE(s);
        ASSERT_EQ(v.num_errors(), 1) << v.to_string();
        // a file named by "Type" alone (Chrono's co-simulation files) names a template
        const std::string expected = node.type.empty() ? "no plugin provides a template named " + node.template_name
                                                       : "no plugin provides " + node.label();
        EXPECT_NE(v.items()[0].message.find(expected), std::string::npos) << v.to_string();
      }
    }
  }
  std::cout << nodes << " nodes in " << files_.size() << " files; " << built << " built, " << unsupported
            << " refused as not supported yet, " << missing_data << " naming a data file the corpus lacks\n";
  std::cout << "(Type, Template) pairs implemented: " << implemented.size() << " of " << pairs.size() << ":";
  for (const std::string& p : implemented) std::cout << " [" << p << "]";
  std::cout << "\n";
  std::cout << "named by Type alone: " << type_only_implemented.size() << " of " << type_only.size() << ":";
  for (const std::string& p : type_only_implemented) std::cout << " [" << p << "]";
  std::cout << "\n";
  EXPECT_EQ(pairs.size(), 84u);
  EXPECT_EQ(type_only.size(), 8u);
  EXPECT_GE(implemented.size(), 2u);  // Chassis RigidChassis, ChassisRear RigidChassisRear
}

TEST_F(ChronoCorpus, EveryVehicleTreeResolves) {
  int vehicles = 0, complete_vehicles = 0;
  for (const std::string& f : files_) {
    Diagnostics d;
    const ConfigTree top = ConfigTree::load(f, data_, d, false);
    if (top.nodes().empty()) continue;
    const std::string type = top.nodes()[0].type;
    if (type != "Vehicle" && type != "TrackVehicle" && type != "Trailer") continue;
    ++vehicles;
    Diagnostics full;
    const ConfigTree tree = ConfigTree::load(f, data_, full, true);
    // the only errors allowed: syntax errors of the corpus's malformed files,
    // and references to files the corpus lacks, named with the chain
    bool complete = true;
    for (const Diagnostic& e : full.items()) {
      if (e.severity != Severity::Error) continue;
      complete = false;
      if (kMalformed.count(e.where.file_name())) continue;
      const std::string m = e.to_string();
      const std::size_t q = m.find("cannot find \"");
      ASSERT_NE(q, std::string::npos) << f << ": " << m;
      const std::string missing = m.substr(q + 13, m.find('"', q + 13) - q - 13);
      EXPECT_TRUE(kAbsentReferences.count(missing)) << f << ": " << m;
      EXPECT_NE(m.find("referred to by " + f), std::string::npos) << m;
    }
    complete_vehicles += complete;
    if (type == "Vehicle") {
      EXPECT_GT(tree.nodes().size(), 1u) << f;
    }
  }
  std::cout << vehicles << " vehicle trees, " << complete_vehicles << " with every referred file present\n";
  EXPECT_EQ(vehicles, 61);  // 59 "Vehicle", one "TrackVehicle", one "Trailer"
}

}  // namespace
}  // namespace motive
