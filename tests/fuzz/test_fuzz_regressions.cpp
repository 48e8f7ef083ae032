// Every input that ever crashed, leaked or hung a loader under fuzzing
// (scripts/fuzz.sh), kept in regressions/<target>/, run through the same
// loader call as its fuzz target.  Each is a bad file: the loader must
// refuse it with its documented error (a message naming the file), not
// crash, hang or throw anything else.  A file whose name starts with "ok-"
// is a good one the loader once mishandled: it must be accepted.
#include "fuzz_targets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace {

using Loader = std::string (*)(const std::uint8_t*, std::size_t);

const std::map<std::string, std::pair<Loader, std::string>>& loaders() {
  // target -> its loader and the file name its messages carry
  static const std::map<std::string, std::pair<Loader, std::string>> m = {
      {"json", {motive::fuzz::load_json, "fuzz.json"}},
      {"yaml", {motive::fuzz::load_yaml, "fuzz.yaml"}},
      {"tir", {motive::fuzz::load_tir, "fuzz.tir"}},
      {"bmp", {motive::fuzz::load_bmp, "motive_fuzz_bmp_"}},
      {"obj", {motive::fuzz::load_obj, "motive_fuzz_obj_"}},
      {"driver_data", {motive::fuzz::load_driver_data, "fuzz_driver.txt"}},
      {"path", {motive::fuzz::load_path, "fuzz_path.txt"}},
      {"scenario", {motive::fuzz::load_scenario, "motive_fuzz_scenario_"}},
  };
  return m;
}

std::vector<std::uint8_t> bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzRegressions, EveryFolderNamesATarget) {
  const std::filesystem::path root = MOTIVE_FUZZ_REGRESSIONS_DIR;
  ASSERT_TRUE(std::filesystem::is_directory(root));
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    if (dir.is_directory()) {
      EXPECT_TRUE(loaders().count(dir.path().filename().string())) << dir.path();
    }
  }
}

TEST(FuzzRegressions, EachInputIsRefusedCleanly) {
  const std::filesystem::path root = MOTIVE_FUZZ_REGRESSIONS_DIR;
  int inputs = 0;
  for (const auto& [target, loader] : loaders()) {
    const std::filesystem::path dir = root / target;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      const std::string name = entry.path().filename().string();
      const std::vector<std::uint8_t> input = bytes_of(entry.path());
      SCOPED_TRACE(target + "/" + name);
      std::string message;
      EXPECT_NO_THROW(message = loader.first(input.data(), input.size()));
      if (name.rfind("ok-", 0) == 0) {
        EXPECT_EQ(message, "");
      } else {
        EXPECT_NE(message, "") << "accepted a bad input";
        EXPECT_NE(message.find(loader.second), std::string::npos) << message;
      }
      ++inputs;
    }
  }
  EXPECT_GT(inputs, 0);
}

}  // namespace
