// Helpers for the powertrain tests: configs loaded from inline text or the
// Chrono corpus, instantiated through the registry, and a small shaft rig
// (a chassis body, a crankshaft stand-in, a load) to build them into.
//
// The references the tests check against are computed here from the files'
// own numbers (rpm and N m, as written), never from the plugins' Params.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "motive/plugin_api/subsystem.h"
#include "motive/registry/plugin_registry.h"
#include "support/plugin_test_util.h"

namespace motive::test {

inline constexpr double kRpm = std::numbers::pi / 30;  // rad/s per rpm




// A config file (relative to `root`) loaded as a tree and, when asked,
// instantiated.
class LoadedConfig {
 public:
  LoadedConfig(const std::filesystem::path& root, const std::string& name) : data_(DataPath::standard({root}, false)) {
    tree_ = ConfigTree::load(name, data_, diagnostics_);
  }
  bool has_node() const { return !tree_.nodes().empty(); }
  const ConfigNode& node() const { return tree_.nodes().at(0); }
  const ConfigValue& value() const { return node().value(); }
  Diagnostics& diagnostics() { return diagnostics_; }
  // The subsystem, or nullptr with the reasons in diagnostics().
  SubsystemPtr instantiate() { return registry().instantiate(node(), {}, data_, diagnostics_); }

 private:
  DataPath data_;
  Diagnostics diagnostics_;
  ConfigTree tree_;
};

// An inline config written to a temporary folder and loaded.
struct InlineConfig {
  TempFolder folder;
  std::unique_ptr<LoadedConfig> config;
  explicit InlineConfig(const std::string& text, const std::string& name = "powertrain.json") {
    folder.write(name, text);
    config = std::make_unique<LoadedConfig>(folder.path(), name);
  }
};

// [[x, y], ...] of a config value, as written.
inline std::vector<std::pair<double, double>> table_of(const ConfigValue& v) {
  std::vector<std::pair<double, double>> t;
  for (const ConfigValue& row : v.elements()) t.emplace_back(row.elements().at(0).number, row.elements().at(1).number);
  return t;
}
inline const ConfigValue& at(const ConfigValue& v, const std::string& key) {
  const ConfigValue* m = v.find(key);
  if (!m) throw std::runtime_error("test: no key " + key);
  return *m;
}

// Linear interpolation of a table as written, held at its ends.
inline double interpolate(const std::vector<std::pair<double, double>>& t, double x) {
  if (x <= t.front().first) return t.front().second;
  if (x >= t.back().first) return t.back().second;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (x <= t[i].first) {
      const double s = (x - t[i - 1].first) / (t[i].first - t[i - 1].first);
      return t[i - 1].second + s * (t[i].second - t[i - 1].second);
    }
  return t.back().second;
}

// A system with a chassis body (free or fixed, no gravity) to build
// powertrain subsystems into.
struct Rig {
  System system;
  BodyId chassis;
  static constexpr double kChassisIxx = 800;  // kg m^2 about x

  explicit Rig(bool fixed_chassis = true) {
    system.set_gravity(Vec3::Zero());
    BodySpec c;
    c.name = "chassis";
    c.mass = 2000;
    c.inertia_B = Vec3(kChassisIxx, 3000, 3500).asDiagonal();
    c.fixed = fixed_chassis;
    chassis = system.add_body(c);
  }
  ShaftId shaft(const std::string& name, double inertia, bool fixed = false, double speed = 0) {
    ShaftSpec s;
    s.speed = speed;
    s.name = name;
    s.inertia = inertia;
    s.fixed = fixed;
    return system.add_shaft(s);
  }
  BuildContext context() {
    BuildContext ctx{system};
    ctx.chassis = chassis;
    ctx.attach_to = chassis;
    return ctx;
  }
};

inline void expect_ok(const Status& s) { EXPECT_TRUE(s.ok) << s.message; }

}  // namespace motive::test
