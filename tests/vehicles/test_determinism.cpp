// Determinism of every shipped scenario (issue 17): the hash of the whole
// state after every step (`motive run --state-hash`: kernel and subsystem
// states, bit for bit) is the same for two runs on one thread and for a run
// on two threads (the kernel's split factorization and TBB's contact and
// soil loops).  The reference is the run itself repeated: determinism is
// the property checked.  Each scenario runs its first 0.5 s (--set).
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
const fs::path kCorpus = motive_test::chrono_data_dir();

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(kConfigs / "scenarios"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string hash_of(const fs::path& dir, const std::string& scenario, int threads, const std::string& data_root) {
  const std::string out = scenario + "_t" + std::to_string(threads) + ".csv";
  const int rc = test::run_scenario(kConfigs / "scenarios" / (scenario + ".yaml"), dir, out,
                                    "--data-root " + data_root + " --set \"Duration [s]=" +
                                        // a tracked vehicle's step costs a hundred wheeled ones'
                                        (scenario.rfind("m113", 0) == 0 ? "0.05" : "0.5") + "\" --state-hash --threads " +
                                        std::to_string(threads));
  const std::string log = test::slurp(dir / (out + ".log"));
  EXPECT_EQ(rc, 0) << log;
  const auto at = log.find("state hash: ");
  if (at == std::string::npos) return "none";
  return log.substr(at + 12, 16);
}

class Determinism : public testing::TestWithParam<std::string> {};

TEST_P(Determinism, SameStateHashForRepeatedRunsAndAnyThreadCount) {
  const std::string scenario = GetParam();
  // the Audi scenario runs Chrono's files
  const bool corpus = scenario.rfind("audi", 0) == 0;
  if (corpus && !fs::exists(kCorpus / "audi")) GTEST_SKIP() << "no Chrono vehicle data at " << kCorpus;
  const std::string root = corpus ? kCorpus.string() : kConfigs.string();
  const fs::path dir = fs::path(test_support::process_temp_dir()) / ("determinism_" + scenario);
  fs::create_directories(dir);
  const std::string first = hash_of(dir, scenario, 1, root);
  EXPECT_NE(first, "none");
  EXPECT_EQ(hash_of(dir, scenario, 1, root), first);
  EXPECT_EQ(hash_of(dir, scenario, 2, root), first);
}

INSTANTIATE_TEST_SUITE_P(Shipped, Determinism, testing::ValuesIn(shipped_scenarios()),
                         [](const testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
