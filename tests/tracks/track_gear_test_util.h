// What the running-gear tests (track wheels, road-wheel suspensions,
// idlers) share: loading a file with the files it refers to (so a
// suspension or idler gets its wheel through the config tree's factory),
// inline configs in a temporary folder, and the corpus folder.
// Files including it define MOTIVE_SOURCE_DIR and MOTIVE_TEST_PLUGIN_DIR.
#pragma once

#include "support/plugin_test_util.h"

#include "motive/registry/config_tree.h"
#include "motive/registry/data_path.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace motive::test {

constexpr double kG = 9.81;  // m/s^2, the kernel's default gravity magnitude below

// A file loaded with every file it refers to, its first node instantiated
// with the tree (children through CreateContext::factory).
struct Loaded {
  SubsystemPtr subsystem;
  std::string messages;
  bool errors = false;
  ConfigValue value;  // the top node's config, for hand calculations
  template <class T>
  T* as() const {
    return subsystem && std::string(subsystem->category()) == T::kCategory ? static_cast<T*>(subsystem.get())
                                                                           : nullptr;
  }
};

inline Loaded load_tree(const std::filesystem::path& root, const std::string& name) {
  const DataPath data = DataPath::standard({root}, false);
  Diagnostics d;
  Loaded out;
  const ConfigTree tree = ConfigTree::load(name, data, d, true);
  ValidationOptions options;
  options.data = &data;
  if (!tree.nodes().empty()) {
    out.value = tree.nodes()[0].value();
    out.subsystem = registry().instantiate(tree.nodes()[0], options, data, d, &tree);
  }
  out.messages = d.to_string();
  out.errors = d.has_errors();
  return out;
}

// The messages of loading `text` as file `name` in a fresh folder, expected
// to be refused.
inline std::string refusal(const std::string& name, const std::string& text,
                           const std::vector<std::pair<std::string, std::string>>& others = {}) {
  TempFolder folder;
  folder.write(name, text);
  for (const auto& [n, t] : others) folder.write(n, t);
  const Loaded l = load_tree(folder.path(), name);
  EXPECT_TRUE(l.errors && !l.subsystem) << "expected a refusal of " << name << ", got " << l.messages;
  return l.messages;
}

inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the config";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

inline bool corpus_present() { return std::filesystem::is_directory(corpus_dir()); }

inline Vec3 vec3_at(const ConfigValue& v, const std::string& object, const std::string& key) {
  return as_vec3(*v.find(object)->find(key));
}
inline double number_at(const ConfigValue& v, const std::string& object, const std::string& key) {
  return v.find(object)->find(key)->number;
}
inline double number_or(const ConfigValue& v, const std::string& object, const std::string& key, double fallback) {
  const ConfigValue* o = v.find(object);
  const ConfigValue* n = o ? o->find(key) : nullptr;
  return n ? n->number : fallback;
}

// A fixed "chassis" body at the world origin, world axes.
inline BodyId add_fixed_chassis(System& system) {
  BodySpec b;
  b.name = "chassis";
  b.mass = 1000;
  b.fixed = true;
  return system.add_body(b);
}

}  // namespace motive::test
