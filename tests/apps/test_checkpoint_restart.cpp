// `motive run --checkpoint-at T FILE` and `--restart FILE` (issue 17;
// apps/motive/checkpoint_file.h, run_checkpoint.h).  The reference is the
// uninterrupted run, in a process of its own: the restarted run's CSV (its
// header, then its rows from the checkpoint on) must equal the uninterrupted
// run's header and rows from that time on, byte for byte, for the DLC on
// each tire model and for the HMMWV on SCM soil; writing a checkpoint must
// not change the run's own output.  Then the refusals: another scenario,
// changed --set options or config file, another build, a section that does
// not fit, and truncated or corrupt files (every cut and every flipped
// byte of a real file: refused with a message, never a crash).
#include "checkpoint_file.h"
#include "support/chrono_data.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using motive::cli::Checkpoint;
using motive::cli::CheckpointSection;
using motive::cli::decode_checkpoint;
using motive::cli::encode_checkpoint;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";

fs::path temp(const std::string& name) {
  const fs::path d = fs::path(test_support::process_temp_dir()) / name;
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& f, const std::string& bytes) {
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
}

// `motive run SCENARIO ARGS` over the data roots `roots` then configs/, its
// standard error in `log`; the exit code.
int run(const fs::path& scenario, const std::string& args, const fs::path& log, const std::string& roots = "") {
  const std::string cmd = std::string(MOTIVE_CLI) + " run \"" + scenario.string() + "\" " + roots + " --data-root \"" +
                          kConfigs.string() + "\" " + args + " > /dev/null 2> \"" + log.string() + "\"";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string duration(double s) { return "--set \"Duration [s]=" + std::to_string(s) + "\" "; }

// The header and the rows of `full` from the line that starts the rows of
// `restarted` on; empty when that line is not in `full`.
std::string rows_from(const std::string& full, const std::string& restarted) {
  const std::size_t header_end = full.find('\n') + 1;
  const std::size_t first_end = restarted.find('\n', restarted.find('\n') + 1);
  if (first_end == std::string::npos) return {};
  const std::string first = restarted.substr(restarted.find('\n') + 1, first_end - restarted.find('\n'));
  const std::size_t at = full.find("\n" + first);
  if (at == std::string::npos) return {};
  return full.substr(0, header_end) + full.substr(at + 1);
}

// The time of row k (from 0) of a CSV.
double row_time(const std::string& csv, int k = 0) {
  std::size_t start = csv.find('\n') + 1;
  for (int r = 0; r < k; ++r) start = csv.find('\n', start) + 1;
  return std::stod(csv.substr(start, csv.find(',', start) - start));
}

struct Case {
  const char* scenario;
  double duration, checkpoint;  // s
  const char* extra;            // of the restarted run only
  bool chrono_data = false;     // its files are Chrono's (skipped without them)
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scenario << " for " << c.duration << " s, checkpoint at " << c.checkpoint << " s " << c.extra;
}

class CheckpointRestart : public ::testing::TestWithParam<Case> {};

TEST_P(CheckpointRestart, TheRestartedCsvEqualsTheUninterruptedRunsFromTheCheckpointOn) {
  const Case& c = GetParam();
  const fs::path scenario = kConfigs / "scenarios" / c.scenario;
  const fs::path dir = temp(fs::path(c.scenario).stem().string());
  std::string d = duration(c.duration);
  if (c.chrono_data) {
    const fs::path chrono = motive_test::chrono_data_dir();
    if (!fs::exists(chrono)) GTEST_SKIP() << "Chrono's vehicle data not found at " << chrono;
    d += "--data-root \"" + chrono.string() + "\" ";
  }
  ASSERT_EQ(run(scenario, d + "--output " + (dir / "full.csv").string(), dir / "full.log"), 0)
      << read(dir / "full.log");
  ASSERT_EQ(run(scenario,
                d + "--output " + (dir / "ckpt.csv").string() + " --checkpoint-at " + std::to_string(c.checkpoint) +
                    " " + (dir / "state.ckpt").string(),
                dir / "ckpt.log"),
            0)
      << read(dir / "ckpt.log");
  ASSERT_EQ(run(scenario, d + "--output " + (dir / "restart.csv").string() + " --restart " +
                              (dir / "state.ckpt").string() + " " + c.extra,
                dir / "restart.log"),
            0)
      << read(dir / "restart.log");
  const std::string full = read(dir / "full.csv"), restarted = read(dir / "restart.csv");
  // writing the checkpoint changes nothing of the run itself
  EXPECT_TRUE(read(dir / "ckpt.csv") == full);
  // the restart begins at the first output row at or after T, and has the
  // rows from there to the end, (duration - t0) / (the rows' spacing) + 1
  const double t0 = row_time(restarted), dt = row_time(full, 1) - row_time(full, 0);
  EXPECT_GE(t0, c.checkpoint - 1e-9);
  EXPECT_LT(t0, c.checkpoint + dt - 1e-9);
  const std::string expected = rows_from(full, restarted);
  ASSERT_FALSE(expected.empty()) << "the restart's first row is no row of the uninterrupted run";
  EXPECT_EQ(std::count(restarted.begin(), restarted.end(), '\n'), 1 + std::lround((c.duration - t0) / dt) + 1);
  EXPECT_TRUE(restarted == expected) << "the restarted run's CSV differs from the uninterrupted run's from t = "
                                     << t0 << " s on";
}

INSTANTIATE_TEST_SUITE_P(
    EachTireAndTheSoil, CheckpointRestart,
    ::testing::Values(Case{"hmmwv_dlc.yaml", 3, 1.5, ""},            // TMeasy
                      Case{"hmmwv_dlc_fiala.yaml", 3, 1.5, ""},      //
                      Case{"hmmwv_dlc_lugre.yaml", 3, 1.5, ""},      //
                      Case{"hmmwv_dlc_pac02.yaml", 3, 1.5, ""},      //
                      Case{"hmmwv_dlc_pac89.yaml", 3, 1.5, ""},      //
                      Case{"hmmwv_dlc_tmsimple.yaml", 3, 1.5, ""},   //
                      Case{"hmmwv_dlc_rigid.yaml", 3, 1.5, ""},      // kernel contact
                      Case{"hmmwv_dlc_rigidmesh.yaml", 3, 1.5, ""},  //
                      // SCM soil, the checkpoint between output rows (1.21 s: the row at 1.22 s)
                      Case{"hmmwv_scm.yaml", 2, 1.21, ""},
                      // and restarted on another number of threads
                      Case{"hmmwv_scm.yaml", 2, 1.5, "--threads 2"},
                      // a trailer; a tracked vehicle; Chrono's Audi (Pac02 from
                      // Chrono's file, map engine, simple-map gearbox shifting 1-2 after T)
                      Case{"hmmwv_trailer.yaml", 2, 1, ""}, Case{"m113_turn.yaml", 0.4, 0.2, ""},
                      Case{"audi_half_throttle.yaml", 7, 6, "", true}),  // shifts at 6.36 s
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n = fs::path(info.param.scenario).stem().string() + (*info.param.extra ? "_threads2" : "");
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// A checkpoint of hmmwv_dlc.yaml at 1 s, shared by the refusal tests.
fs::path dlc_checkpoint(const fs::path& dir) {
  const fs::path file = dir / "dlc.ckpt";
  if (!fs::exists(file))
    EXPECT_EQ(run(kConfigs / "scenarios" / "hmmwv_dlc.yaml",
                  duration(2) + "--output " + (dir / "dlc.csv").string() + " --checkpoint-at 1 " + file.string(),
                  dir / "dlc.log"),
              0)
        << read(dir / "dlc.log");
  return file;
}

TEST(CheckpointRefused, AnotherScenariosCheckpointNamesTheScenario) {
  const fs::path dir = temp("refused_scenario");
  const fs::path ckpt = dlc_checkpoint(dir);
  EXPECT_EQ(run(kConfigs / "scenarios" / "hmmwv_dlc_fiala.yaml",
                duration(2) + "--output " + (dir / "x.csv").string() + " --restart " + ckpt.string(), dir / "x.log"),
            1);
  const std::string log = read(dir / "x.log");
  EXPECT_NE(log.find("the scenario differs"), std::string::npos) << log;
  EXPECT_NE(log.find("hmmwv_dlc.yaml"), std::string::npos) << log;
  EXPECT_NE(log.find("hmmwv_dlc_fiala.yaml"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
  // the same scenario with another --set
  EXPECT_EQ(run(kConfigs / "scenarios" / "hmmwv_dlc.yaml",
                duration(3) + "--output " + (dir / "y.csv").string() + " --restart " + ckpt.string(), dir / "y.log"),
            1);
  const std::string y = read(dir / "y.log");
  EXPECT_NE(y.find("the --set options differ: the checkpoint's run had Duration [s]=2.000000, this run has "
                   "Duration [s]=3.000000"),
            std::string::npos)
      << y;
  EXPECT_EQ(y.find("the scenario differs"), std::string::npos) << y;
}

TEST(CheckpointRefused, AScenarioFileChangedSinceIsNamed) {
  const fs::path dir = temp("refused_scenario_changed");
  const fs::path scenario = dir / "dlc.yaml";
  fs::copy_file(kConfigs / "scenarios" / "hmmwv_dlc.yaml", scenario, fs::copy_options::overwrite_existing);
  ASSERT_EQ(run(scenario, duration(1) + "--output " + (dir / "a.csv").string() + " --checkpoint-at 0.5 " +
                              (dir / "a.ckpt").string(),
                dir / "a.log"),
            0)
      << read(dir / "a.log");
  std::ofstream(scenario, std::ios::app) << "# changed after the checkpoint\n";
  EXPECT_EQ(run(scenario, duration(1) + "--output " + (dir / "b.csv").string() + " --restart " +
                              (dir / "a.ckpt").string(),
                dir / "b.log"),
            1);
  const std::string log = read(dir / "b.log");
  EXPECT_NE(log.find("the scenario differs"), std::string::npos) << log;
  EXPECT_NE(log.find("(the file changed since)"), std::string::npos) << log;
}

TEST(CheckpointRefused, AChangedConfigFileIsNamed) {
  // the tire file from a data root in front of configs/, changed after the checkpoint
  const fs::path dir = temp("refused_config");
  const fs::path root = dir / "root";
  fs::create_directories(root / "vehicles" / "hmmwv");
  const fs::path tire = root / "vehicles" / "hmmwv" / "HMMWV_TMeasyTire.yaml";
  fs::copy_file(kConfigs / "vehicles" / "hmmwv" / "HMMWV_TMeasyTire.yaml", tire, fs::copy_options::overwrite_existing);
  const fs::path scenario = kConfigs / "scenarios" / "hmmwv_dlc.yaml";
  const std::string common = duration(1), roots = "--data-root " + root.string();
  ASSERT_EQ(run(scenario, common + "--output " + (dir / "a.csv").string() + " --checkpoint-at 0.5 " +
                              (dir / "a.ckpt").string(),
                dir / "a.log", roots),
            0)
      << read(dir / "a.log");
  std::ofstream(tire, std::ios::app) << "# changed after the checkpoint\n";
  EXPECT_EQ(run(scenario, common + "--output " + (dir / "b.csv").string() + " --restart " + (dir / "a.ckpt").string(),
                dir / "b.log", roots),
            1);
  const std::string log = read(dir / "b.log");
  EXPECT_NE(log.find("config file 'vehicles/hmmwv/HMMWV_TMeasyTire.yaml' changed"), std::string::npos) << log;
  EXPECT_EQ(log.find("the scenario differs"), std::string::npos) << log;
}

TEST(CheckpointRefused, AnotherBuildAndASectionThatDoesNotFitAreNamed) {
  const fs::path dir = temp("refused_build");
  std::string error;
  std::optional<Checkpoint> c = decode_checkpoint(read(dlc_checkpoint(dir)), error);
  ASSERT_TRUE(c) << error;
  const fs::path scenario = kConfigs / "scenarios" / "hmmwv_dlc.yaml";
  const std::string restart = duration(2) + "--output " + (dir / "x.csv").string() + " --restart ";
  {
    Checkpoint other = *c;
    other.header.build = "gcc 1.0; another build";
    write(dir / "build.ckpt", encode_checkpoint(other));
    EXPECT_EQ(run(scenario, restart + (dir / "build.ckpt").string(), dir / "build.log"), 1);
    const std::string log = read(dir / "build.log");
    EXPECT_NE(log.find("the build differs"), std::string::npos) << log;
    EXPECT_NE(log.find("gcc 1.0; another build"), std::string::npos) << log;
  }
  {
    // a subsystem's section one value short, another renamed
    Checkpoint other = *c;
    CheckpointSection* tire = nullptr;
    for (auto& s : other.sections)
      if (s.name.rfind("Tire:", 0) == 0) tire = &s;
    ASSERT_NE(tire, nullptr);
    const std::string tire_name = tire->name;
    tire->values.pop_back();
    auto* driver = &other.sections[other.sections.size() - 2];
    ASSERT_EQ(driver->name.rfind("Driver:", 0), 0u) << driver->name;
    const std::string driver_name = driver->name;
    driver->name = "Driver:nobody";
    write(dir / "sections.ckpt", encode_checkpoint(other));
    EXPECT_EQ(run(scenario, restart + (dir / "sections.ckpt").string(), dir / "sections.log"), 1);
    const std::string log = read(dir / "sections.log");
    EXPECT_NE(log.find("section '" + tire_name + "': " + std::to_string(tire->values.size()) +
                       " values, this run's subsystem has " + std::to_string(tire->values.size() + 1)),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("section '" + driver_name + "' is missing"), std::string::npos) << log;
    EXPECT_NE(log.find("section 'Driver:nobody' belongs to no subsystem"), std::string::npos) << log;
  }
  {
    // the loop's position: a row one channel short; a step between rows
    for (int k = 0; k < 2; ++k) {
      Checkpoint other = *c;
      std::vector<double>& run_values = other.sections.back().values;
      ASSERT_EQ(other.sections.back().name, "run");
      if (k == 0) run_values.pop_back();
      else run_values[0] += 1;
      write(dir / "run.ckpt", encode_checkpoint(other));
      EXPECT_EQ(run(scenario, restart + (dir / "run.ckpt").string(), dir / "run.log"), 1);
      const std::string log = read(dir / "run.log");
      EXPECT_NE(log.find(k == 0 ? "channels, this run writes" : "is no output row of this run"), std::string::npos)
          << log;
    }
  }
}

TEST(CheckpointRestored, ATireStateChangedInTheFileChangesTheContinuation) {
  // the sections are what the restart runs on: one tire's tread deflection
  // (TMeasy's first state) moved by 1 mm changes the rows after the first
  const fs::path dir = temp("restored_changed");
  const fs::path ckpt = dlc_checkpoint(dir);
  std::string error;
  std::optional<Checkpoint> c = decode_checkpoint(read(ckpt), error);
  ASSERT_TRUE(c) << error;
  const fs::path scenario = kConfigs / "scenarios" / "hmmwv_dlc.yaml";
  const std::string restart = duration(2) + "--output ";
  ASSERT_EQ(run(scenario, restart + (dir / "same.csv").string() + " --restart " + ckpt.string(), dir / "same.log"), 0)
      << read(dir / "same.log");
  for (auto& s : c->sections)
    if (s.name.rfind("Tire:", 0) == 0) {
      ASSERT_EQ(s.values.size(), 3u);  // TMeasy: two tread deflections, the vehicle step
      s.values[0] += 1e-3;
      break;
    }
  write(dir / "changed.ckpt", encode_checkpoint(*c));
  ASSERT_EQ(run(scenario, restart + (dir / "changed.csv").string() + " --restart " + (dir / "changed.ckpt").string(),
                dir / "changed.log"),
            0)
      << read(dir / "changed.log");
  const std::string same = read(dir / "same.csv"), changed = read(dir / "changed.csv");
  EXPECT_EQ(rows_from(read(dir / "dlc.csv"), same), same);
  // the first row is the saved one; the next differ
  const std::size_t second = same.find('\n', same.find('\n') + 1) + 1;
  EXPECT_EQ(changed.substr(0, second), same.substr(0, second));
  EXPECT_NE(changed, same);
}

TEST(CheckpointRefused, SoilWhoseCountsDoNotFitItsSectionIsNotTaken) {
  // SCM's growing block (scm_checkpoint.cpp): the stored nodes' count one
  // more, or a node off the grid, in a file whose checksum is right
  const fs::path dir = temp("refused_soil");
  const fs::path scenario = kConfigs / "scenarios" / "hmmwv_scm.yaml";
  const std::string d = duration(0.6);
  ASSERT_EQ(run(scenario, d + "--output " + (dir / "a.csv").string() + " --checkpoint-at 0.3 " +
                              (dir / "a.ckpt").string(),
                dir / "a.log"),
            0)
      << read(dir / "a.log");
  std::string error;
  const std::optional<Checkpoint> c = decode_checkpoint(read(dir / "a.ckpt"), error);
  ASSERT_TRUE(c) << error;
  std::size_t soil = 0;
  for (std::size_t k = 0; k < c->sections.size(); ++k)
    if (c->sections[k].name.rfind("Terrain:", 0) == 0) soil = k;
  ASSERT_GT(soil, 0u);
  // mark, length, started, last time, top, update count, disjoint, node count
  const std::vector<double>& v = c->sections[soil].values;
  ASSERT_GT(v.size(), 8u);
  ASSERT_GT(v[7], 0) << "the wheels touch the soil from the start";
  for (const auto& [at, value] : {std::pair{std::size_t{7}, v[7] + 1}, std::pair{std::size_t{8}, -5.0}}) {
    Checkpoint bad = *c;
    bad.sections[soil].values[at] = value;
    write(dir / "bad.ckpt", encode_checkpoint(bad));
    EXPECT_EQ(run(scenario, d + "--output " + (dir / "b.csv").string() + " --restart " + (dir / "bad.ckpt").string(),
                  dir / "b.log"),
              1);
    const std::string log = read(dir / "b.log");
    EXPECT_NE(log.find("section '" + c->sections[soil].name + "': the subsystem did not take its"), std::string::npos)
        << log;
  }
}

TEST(CheckpointRefused, EveryTruncationAndEveryFlippedByteIsRefusedWithAMessage) {
  const fs::path dir = temp("refused_truncated");
  const std::string bytes = read(dlc_checkpoint(dir));
  ASSERT_GT(bytes.size(), 1000u);
  std::string error;
  ASSERT_TRUE(decode_checkpoint(bytes, error)) << error;
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    error.clear();
    EXPECT_FALSE(decode_checkpoint(std::string_view(bytes).substr(0, n), error)) << n;
    const bool named = error.find("truncated") != std::string::npos ||
                       error.find("not a Motive checkpoint") != std::string::npos ||
                       error.find("checksum") != std::string::npos;
    EXPECT_TRUE(named) << "cut at " << n << ": " << error;
  }
  // one changed byte anywhere: refused (most by the checksum; a changed
  // length reads as a truncation)
  std::string changed = bytes;
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    changed[k] = static_cast<char>(changed[k] ^ 0x5a);
    error.clear();
    EXPECT_FALSE(decode_checkpoint(changed, error)) << k;
    EXPECT_FALSE(error.empty()) << k;
    changed[k] = bytes[k];
  }
  // and through the command: exit code 1, the message names the file and the cut
  write(dir / "half.ckpt", bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(run(kConfigs / "scenarios" / "hmmwv_dlc.yaml",
                duration(2) + "--output " + (dir / "x.csv").string() + " --restart " + (dir / "half.ckpt").string(),
                dir / "half.log"),
            1);
  const std::string log = read(dir / "half.log");
  EXPECT_NE(log.find("half.ckpt"), std::string::npos) << log;
  EXPECT_NE(log.find("truncated"), std::string::npos) << log;
  write(dir / "empty.ckpt", "");
  EXPECT_EQ(run(kConfigs / "scenarios" / "hmmwv_dlc.yaml",
                duration(2) + "--output " + (dir / "x.csv").string() + " --restart " + (dir / "empty.ckpt").string(),
                dir / "empty.log"),
            1);
  EXPECT_NE(read(dir / "empty.log").find("not a Motive checkpoint"), std::string::npos) << read(dir / "empty.log");
}

TEST(CheckpointOptions, ATimePastTheRunIsABadCommandLine) {
  const fs::path dir = temp("options");
  EXPECT_EQ(run(kConfigs / "scenarios" / "hmmwv_dlc.yaml",
                duration(1) + "--output " + (dir / "x.csv").string() + " --checkpoint-at 5 " +
                    (dir / "x.ckpt").string(),
                dir / "x.log"),
            2);
  EXPECT_NE(read(dir / "x.log").find("--checkpoint-at 5 s lies outside the run"), std::string::npos)
      << read(dir / "x.log");
  EXPECT_EQ(run(kConfigs / "scenarios" / "hmmwv_dlc.yaml", "--checkpoint-at -1 x.ckpt", dir / "y.log"), 2);
  // a file that cannot be written: exit code 4 before the run
  EXPECT_EQ(run(kConfigs / "scenarios" / "hmmwv_dlc.yaml",
                duration(1) + "--output " + (dir / "z.csv").string() + " --checkpoint-at 0.5 " +
                    (dir / "no" / "such" / "folder" / "z.ckpt").string(),
                dir / "z.log"),
            4);
  EXPECT_NE(read(dir / "z.log").find("cannot write the checkpoint"), std::string::npos) << read(dir / "z.log");
  EXPECT_FALSE(fs::exists(dir / "z.csv"));
}

}  // namespace
