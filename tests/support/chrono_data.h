// Where the tests find Chrono's vehicle data (the data/vehicle folder of
// Project Chrono's repository, BSD-3): the MOTIVE_CHRONO_DATA environment
// variable when set, else ../shared/chrono-vehicle-data beside the source
// folder.  Tests that read it skip when it is absent.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace motive_test {

inline std::filesystem::path chrono_data_dir() {
  if (const char* env = std::getenv("MOTIVE_CHRONO_DATA"); env && *env) return std::filesystem::path(env);
#if defined(MOTIVE_CHRONO_DATA)
  return std::filesystem::path(MOTIVE_CHRONO_DATA);  // the build's default (tests/*.cmake)
#else
  return std::filesystem::path(MOTIVE_SOURCE_DIR) / ".." / "shared" / "chrono-vehicle-data";
#endif
}

}  // namespace motive_test
