// Helpers for the driveline, brake and wheel tests: loading a template
// through the registry (the suspension tests' loader), and a rig of fake
// axle shafts and a chassis that a driveline builds onto.
#pragma once

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "suspensions/wishbone_test_util.h"

namespace motive::test {

inline std::string with(std::string text, const std::string& key, const std::string& value) {
  const auto at = text.find(key);
  if (at == std::string::npos) throw std::runtime_error("test: no " + key + " in the inline config");
  return text.replace(at, key.size(), value);
}

// The registry's message for a config that instantiation must refuse.
inline std::string refusal(const std::string& file, const std::string& text) {
  TempFolder dir;
  dir.write(file, text);
  const LoadedConfig config(dir.path(), file);
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  EXPECT_TRUE(d.has_errors());
  return d.to_string();
}

inline bool corpus_present() { return std::filesystem::is_directory(corpus_dir()); }

// The corpus files (relative names, sorted) whose node names this template
// (and this type, when `type` is not empty).
inline std::vector<std::string> corpus_files(const std::string& template_name, const std::string& type = "") {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(corpus_dir())) {
    if (e.path().extension() != ".json") continue;
    const std::string rel = std::filesystem::relative(e.path(), corpus_dir()).generic_string();
    const LoadedConfig config(corpus_dir(), rel);
    if (config.diagnostics().has_errors() || !config.has_node()) continue;
    const ConfigValue* t = config.value().find("Template");
    const ConfigValue* y = config.value().find("Type");
    if (!t || t->string() != template_name || (!type.empty() && (!y || y->string() != type))) continue;
    out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Fake axles: `axles` driven axles of two shafts each (inertia `inertia[i]`
// for axle i), a chassis body (fixed unless `free_chassis`), no gravity.
struct DrivelineRig {
  System system;
  SubsystemPtr subsystem;
  BodyId chassis;
  std::vector<std::array<ShaftId, 2>> axles;
  std::vector<ConstraintId> holds;     // speed motors holding shafts at rest, when asked
  bool synchronize_each_step = false;  // call the driveline's synchronize() before each step

  DrivelineSubsystem& driveline() const { return static_cast<DrivelineSubsystem&>(*subsystem); }
  ShaftId driveshaft() const { return driveline().driveshaft(); }
  double speed(ShaftId s) const { return system.shaft(s).speed; }

  // Builds, without finalizing (tests add holds or loads first).
  void build(const LoadedConfig& config, const std::vector<double>& inertia, bool free_chassis = false) {
    std::vector<std::array<double, 2>> both;
    for (double i : inertia) both.push_back({i, i});
    build_sides(config, both, free_chassis);
  }
  // Left and right inertias of each axle.
  void build_sides(const LoadedConfig& config, const std::vector<std::array<double, 2>>& inertia,
                   bool free_chassis = false) {
    Diagnostics d;
    subsystem = registry().instantiate(config.node(), {}, config.data(), d);
    ASSERT_TRUE(subsystem) << d.to_string();
    ASSERT_EQ(d.num_errors(), 0) << d.to_string();
    ASSERT_STREQ(subsystem->category(), "Driveline");
    system.set_gravity(Vec3::Zero());
    BodySpec c;
    c.name = "chassis";
    c.mass = 2000;
    c.inertia_B = Vec3(1000, 3000, 3500).asDiagonal();
    c.fixed = !free_chassis;
    chassis = system.add_body(c);
    for (std::size_t i = 0; i < inertia.size(); ++i) {
      std::array<ShaftId, 2> a;
      for (int s = 0; s < 2; ++s) {
        ShaftSpec spec;
        spec.name = "axle" + std::to_string(i) + (s ? "_R" : "_L");
        spec.inertia = inertia[i][s];
        a[s] = system.add_shaft(spec);
      }
      axles.push_back(a);
    }
    BuildContext ctx{system};
    ctx.attach_to = chassis;
    ctx.chassis = chassis;
    ctx.driven_axles = axles;
    const Status st = subsystem->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }
  // Holds a shaft at rest with a speed motor; its multiplier is the torque.
  ConstraintId hold(ShaftId s) {
    holds.push_back(
        system.add_shaft_speed_motor(system.shaft_name(s) + "_hold", s, std::nullopt, TimeFunction::constant(0)));
    return holds.back();
  }
  double hold_torque(ConstraintId c) const { return system.multipliers(c).at(0); }
  // Steps `n` steps of h with a constant torque on each given shaft.
  void run(int n, double h, const std::vector<std::pair<ShaftId, double>>& torques) {
    const auto apply = [&] {
      system.clear_external_loads();
      for (const auto& [s, t] : torques) system.add_shaft_torque(s, t);
      if (synchronize_each_step) {
        const Status st = subsystem->synchronize(system.time(), DriverInputs{});
        EXPECT_TRUE(st.ok) << st.message;
      }
    };
    apply();
    if (!system.finalized()) system.finalize();
    for (int i = 0; i < n; ++i) {
      system.step(h);
      apply();
    }
  }
};

}  // namespace motive::test
