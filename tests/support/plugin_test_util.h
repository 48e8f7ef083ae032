// What the plugin tests share: the Chrono corpus folder, a temporary folder
// for inline configs, and the registry over the build's plugin folder.
// Files including it define MOTIVE_SOURCE_DIR and MOTIVE_TEST_PLUGIN_DIR.
#pragma once

#include "support/chrono_data.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace motive::test {

inline std::filesystem::path corpus_dir() {
  return motive_test::chrono_data_dir();
}

class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "motive-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path_ / name) << text; }

 private:
  std::filesystem::path path_;
};

// The registry over the build's plugin folder, discovered once.
inline const PluginRegistry& registry() {
  static PluginRegistry* r = [] {
    auto* p = new PluginRegistry({MOTIVE_TEST_PLUGIN_DIR});
    Diagnostics d;
    p->discover(d);
    EXPECT_FALSE(d.has_errors()) << d.to_string();
    return p;
  }();
  return *r;
}

}  // namespace motive::test
