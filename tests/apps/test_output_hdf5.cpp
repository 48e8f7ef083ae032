// `motive run --output run.h5` (issue 15): the HDF5 file read back with
// libhdf5's C API holds the CSV's channels to the last digit (each value
// printed the CSV's way gives the CSV's text), units and descriptions,
// body and tire datasets consistent with the channels and with kinematics
// (finite differences of the positions against the velocities), the
// scenario text; an unwritable path exits 4; a run that diverges exits 5
// with a readable file cut at its last good state (issue 17); a deformable
// soil's sinkage snapshots end at the soil's own grid file.
#include "apps/hdf5_read.h"
#include "support/temp_dir.h"
#include "vehicles/cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>
#include <chrono>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";

fs::path temp(const std::string& name) {
  const fs::path d = fs::path(test_support::process_temp_dir()) / name;
  fs::create_directories(d);
  return d;
}

// the CSV as text: header names and each row's fields as written
struct CsvText {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
};

CsvText read_csv_text(const fs::path& file) {
  CsvText c;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) c.names.push_back(n);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::vector<std::string> row;
    for (std::string v; std::getline(s, v, ',');) row.push_back(v);
    c.rows.push_back(row);
  }
  return c;
}

// a double printed as ChannelTable prints it (ostream, max_digits10)
std::string csv_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// the /channels dataset of each CSV column, by its "csv_column" attribute
std::map<std::string, std::string> channel_paths(const test::Hdf5File& f) {
  std::map<std::string, std::string> by_column;
  for (const std::string& m : f.members("/channels")) {
    const std::string path = "/channels/" + m;
    by_column[f.attribute(path, "csv_column")] = path;
  }
  return by_column;
}

TEST(OutputHdf5, ChannelsEqualTheCsvToTheLastDigit) {
  const fs::path dir = temp("hdf5_dlc");
  const fs::path scenario = kConfigs / "scenarios" / "hmmwv_dlc.yaml";
  ASSERT_EQ(test::run_scenario(scenario, dir, "run.h5",
                               "--data-root " + kConfigs.string() + " --set \"Duration [s]=1.5\" --csv " +
                                   (dir / "run.csv").string()),
            0)
      << test::slurp(dir / "run.h5.log");
  const CsvText csv = read_csv_text(dir / "run.csv");
  ASSERT_EQ(csv.rows.size(), 76u);  // 1.5 s at 50 Hz and t = 0
  const test::Hdf5File f((dir / "run.h5").string());
  ASSERT_TRUE(f.ok());
  const auto paths = channel_paths(f);
  ASSERT_EQ(paths.size(), csv.names.size());
  for (std::size_t c = 0; c < csv.names.size(); ++c) {
    ASSERT_TRUE(paths.count(csv.names[c])) << csv.names[c];
    const std::string& path = paths.at(csv.names[c]);
    std::vector<hsize_t> dims;
    const std::vector<double> v = f.doubles(path, &dims);
    ASSERT_EQ(dims, std::vector<hsize_t>{csv.rows.size()}) << path;
    for (std::size_t r = 0; r < csv.rows.size(); ++r)
      ASSERT_EQ(csv_text(v[r]), csv.rows[r][c]) << path << " row " << r;
    EXPECT_FALSE(f.attribute(path, "description").empty()) << path;
  }
  // units, by what each quantity is
  EXPECT_EQ(f.attribute("/channels/t", "unit"), "s");
  EXPECT_EQ(f.attribute("/channels/x", "unit"), "m");
  EXPECT_EQ(f.attribute("/channels/yaw", "unit"), "rad");
  EXPECT_EQ(f.attribute("/channels/forward_speed", "unit"), "m/s");
  EXPECT_EQ(f.attribute("/channels/Fz_0L", "unit"), "N");
  EXPECT_EQ(f.attribute("/channels/engine_speed_rpm", "unit"), "rpm");

  // metadata: the scenario's own text, the version, the command line
  EXPECT_EQ(f.text("/metadata/scenario"), test::slurp(scenario));
  EXPECT_EQ(f.attribute("/metadata", "scenario_file"), scenario.string());
  EXPECT_FALSE(f.attribute("/metadata", "motive_version").empty());
  EXPECT_NE(f.attribute("/metadata", "command_line").find("--csv"), std::string::npos);
  EXPECT_EQ(f.attribute("/metadata", "outcome"), "completed");

  // tires: the contact-frame force is the channels' Fz and Fx, value for value
  const std::vector<double> fz = f.doubles("/channels/Fz_1R"), fx = f.doubles("/channels/Fx_1R");
  std::vector<hsize_t> dims;
  const std::vector<double> force = f.doubles("/tires/1R/force", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{csv.rows.size(), 3}));
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    EXPECT_EQ(force[3 * r + 2], fz[r]);
    EXPECT_EQ(force[3 * r], fx[r]);
  }
  EXPECT_EQ(f.attribute("/tires/1R/moment", "unit"), "N m");

  // bodies: the chassis' centre of mass moves as its velocity says (the
  // trapezoidal rule over one 20 ms row, to 1 mm, once the landing at the
  // start is over), its quaternion is a unit one
  ASSERT_TRUE(f.exists("/bodies/HMMWV chassis"));
  const std::vector<double> t = f.doubles("/channels/t"), p = f.doubles("/bodies/HMMWV chassis/position"),
                            v = f.doubles("/bodies/HMMWV chassis/velocity"),
                            q = f.doubles("/bodies/HMMWV chassis/orientation", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{csv.rows.size(), 4}));
  EXPECT_EQ(f.attribute("/bodies/HMMWV chassis/velocity", "unit"), "m/s");
  for (std::size_t r = 0; r + 1 < t.size(); ++r) {
    const double dt = t[r + 1] - t[r];
    for (int k = 0; k < 3 && t[r] >= 0.3; ++k)
      EXPECT_NEAR(p[3 * (r + 1) + k] - p[3 * r + k], 0.5 * dt * (v[3 * r + k] + v[3 * (r + 1) + k]), 1e-3)
          << "row " << r << " axis " << k;
    EXPECT_NEAR(std::sqrt(q[4 * r] * q[4 * r] + q[4 * r + 1] * q[4 * r + 1] + q[4 * r + 2] * q[4 * r + 2] + q[4 * r + 3] * q[4 * r + 3]), 1.0, 1e-12);
  }
  // at the end the chassis runs forward at the channel's forward speed (the
  // vehicle frame's origin and the centre of mass differ by the yaw rate
  // times the lever, small on a straight line here)
  const std::size_t last = t.size() - 1;
  EXPECT_NEAR(v[3 * last], f.doubles("/channels/forward_speed")[last], 0.05);
}

TEST(OutputHdf5, WritesHdf5OnlyUnlessAskedForCsv) {
  const fs::path dir = temp("hdf5_only");
  ASSERT_EQ(test::run_scenario(kConfigs / "scenarios" / "hmmwv_dlc.yaml", dir, "only.h5",
                               "--data-root " + kConfigs.string() + " --set \"Duration [s]=0.1\""),
            0)
      << test::slurp(dir / "only.h5.log");
  EXPECT_TRUE(fs::exists(dir / "only.h5"));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".csv";
  EXPECT_EQ(files, 0);
  const test::Hdf5File f((dir / "only.h5").string());
  EXPECT_EQ(f.doubles("/channels/t").size(), 6u);
  // --csv next to a CSV output is a usage error
  EXPECT_EQ(test::run_scenario(kConfigs / "scenarios" / "hmmwv_dlc.yaml", dir, "x.csv",
                               "--data-root " + kConfigs.string() + " --csv " + (dir / "y.csv").string()),
            2);
  EXPECT_NE(test::slurp(dir / "x.csv.log").find("--csv goes with an HDF5 output"), std::string::npos);
}

TEST(OutputHdf5, TheScenariosOutputFileChoosesHdf5ByItsExtension) {
  const fs::path dir = temp("hdf5_scenario_output");
  const fs::path file = dir / "from_scenario.hdf5";
  const std::string cmd = std::string(MOTIVE_CLI) + " run " + (kConfigs / "scenarios" / "hmmwv_dlc.yaml").string() +
                          " --data-root " + kConfigs.string() + " --set \"Duration [s]=0.1\" --set \"Output={File: " +
                          file.string() + "}\" > " + (dir / "log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0) << test::slurp(dir / "log");
  const test::Hdf5File f(file.string());
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f.doubles("/channels/t").size(), 6u);
}

// No clock in the file (HDF5 stamps objects with their times by default):
// the same run twice, a second apart, gives the same bytes.
TEST(OutputHdf5, EqualRunsWriteEqualFiles) {
  const fs::path dir = temp("hdf5_twice");
  std::string first;
  for (int k = 0; k < 2; ++k) {
    if (k) std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    ASSERT_EQ(test::run_scenario(kConfigs / "scenarios" / "hmmwv_dlc.yaml", dir, "twice.h5",
                                 "--data-root " + kConfigs.string() + " --set \"Duration [s]=0.1\""),
              0);
    const std::string bytes = test::slurp(dir / "twice.h5");
    ASSERT_GT(bytes.size(), 1000u);
    if (k) EXPECT_TRUE(bytes == first) << "the files differ";
    first = bytes;
  }
}

TEST(OutputHdf5, AnUnwritablePathExitsFour) {
  const fs::path dir = temp("hdf5_unwritable");
  const std::string cmd = std::string(MOTIVE_CLI) + " run " + (kConfigs / "scenarios" / "hmmwv_dlc.yaml").string() +
                          " --data-root " + kConfigs.string() + " --output " +
                          (dir / "no" / "such" / "folder" / "run.h5").string() + " > " + (dir / "log").string() +
                          " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 4);
  const std::string log = test::slurp(dir / "log");
  EXPECT_NE(log.find("cannot write '" + (dir / "no" / "such" / "folder" / "run.h5").string() + "'"),
            std::string::npos)
      << log;
}

// The HMMWV with dampers of negative damping past 0.3 m/s (a valid curve,
// an unstable car): the wheels' landing at t = 0.03 s sets the suspension
// off, and within 20 ms the kinetic energy passes the kernel's 1e12 J.
TEST(OutputHdf5, ADivergingRunKeepsAReadableFileCutAtItsLastGoodState) {
  const fs::path dir = temp("hdf5_diverging");
  const fs::path root = dir / "root";
  fs::create_directories(root / "vehicles");
  fs::copy(kConfigs / "vehicles" / "hmmwv", root / "vehicles" / "hmmwv", fs::copy_options::recursive);
  for (const char* side : {"Front", "Rear"}) {
    const fs::path file = root / "vehicles" / "hmmwv" / (std::string("HMMWV_DoubleWishbone") + side + ".yaml");
    const std::string text = test::slurp(file);
    const std::string unstable = std::regex_replace(
        text, std::regex("  Damping Coefficient: [0-9.]+"),
        "  Damping Curve Data: [[-10, 3000000], [-0.3, 0], [0.3, 0], [10, -3000000]]");
    ASSERT_NE(unstable, text);
    std::ofstream(file) << unstable;
  }
  const std::string args = "--data-root " + root.string() + " --data-root " + kConfigs.string() + " --csv " +
                           (dir / "run.csv").string();
  ASSERT_EQ(test::run_scenario(kConfigs / "scenarios" / "hmmwv_dlc.yaml", dir, "run.h5", args), 5)
      << test::slurp(dir / "run.h5.log");
  const std::string log = test::slurp(dir / "run.h5.log");
  EXPECT_NE(log.find("diverged"), std::string::npos) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(the last good state was at t = (\S+) s)"))) << log;
  const double last_good = std::stod(m[1]);
  EXPECT_TRUE(std::regex_search(log, std::regex(R"(the [0-9]+ rows after it ran away)"))) << log;

  // both files open and end at the last good state; every value kept is
  // physical (the chassis within 1 m of its start, below 1 m/s)
  const test::Hdf5File f((dir / "run.h5").string());
  ASSERT_TRUE(f.ok());
  const std::vector<double> t = f.doubles("/channels/t"), z = f.doubles("/channels/z"),
                            u = f.doubles("/channels/forward_speed");
  ASSERT_FALSE(t.empty());
  const std::string outcome = f.attribute("/metadata", "outcome");
  EXPECT_NE(outcome.find("failed: kinetic energy"), std::string::npos) << outcome;
  EXPECT_NE(outcome.find("rows after it were dropped"), std::string::npos) << outcome;
  EXPECT_NEAR(t.back(), last_good, 1e-6);  // the message prints 6 digits
  EXPECT_LT(last_good, 0.05);
  for (std::size_t r = 0; r < t.size(); ++r) {
    EXPECT_LT(std::abs(z[r] - 0.7), 1.0);
    EXPECT_LT(std::abs(u[r]), 1.0);
  }
  std::vector<hsize_t> dims;
  f.doubles("/bodies/HMMWV chassis/position", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{t.size(), 3}));
  const CsvText csv = read_csv_text(dir / "run.csv");
  ASSERT_EQ(csv.rows.size(), t.size());
  EXPECT_EQ(csv.rows.back()[0], csv_text(t.back()));
}

// The SCM soil's sinkage snapshots (its SoilNodesPort): one at each multiple
// of "Soil Snapshot Interval [s]" (0.5 s) at the row of that time, each
// holding more stored nodes than the one before (a node is stored from the
// first step a wheel touches it, and the HMMWV drives on); the last one, at
// the end of the run, equals the grid file the SCM plugin writes itself
// (its <prefix>_sinkage.csv, another writer), node by node to float32's
// precision.  With an interval of 0 the file has no /soil.
TEST(OutputHdf5, SoilSnapshotsEndAtTheSoilsOwnGridFile) {
  const fs::path dir = temp("soil");
  auto replace = [](std::string& text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  std::string terrain = test::slurp(kConfigs / "terrain" / "scm_50x50.yaml");
  replace(terrain, "Prefix: out/hmmwv_scm", "Prefix: " + (dir / "grid").string());
  std::ofstream(dir / "terrain.yaml") << terrain;
  std::string scenario = test::slurp(kConfigs / "scenarios" / "hmmwv_scm.yaml");
  replace(scenario, "Terrain Input File: terrain/scm_50x50.yaml", "Terrain Input File: " + (dir / "terrain.yaml").string());
  replace(scenario, "Duration [s]: 10", "Duration [s]: 2");
  replace(scenario, "Rate [Hz]: 50", "Rate [Hz]: 50\n  Soil Snapshot Interval [s]: 0.5");
  std::ofstream(dir / "scm.yaml") << scenario;
  ASSERT_EQ(test::run_scenario(dir / "scm.yaml", dir, "scm.h5", "--data-root " + kConfigs.string()), 0)
      << test::slurp(dir / "scm.h5.log");

  const test::Hdf5File f((dir / "scm.h5").string());
  ASSERT_TRUE(f.ok());
  const std::vector<double> time = f.doubles("/soil/time"), row = f.doubles("/soil/row"), first = f.doubles("/soil/first");
  const std::vector<double> t = f.doubles("/channels/t");
  ASSERT_EQ(time.size(), 5u);
  ASSERT_EQ(row.size(), 5u);
  for (std::size_t k = 0; k < time.size(); ++k) {
    EXPECT_NEAR(time[k], 0.5 * k, 1e-9);
    ASSERT_LT(row[k], t.size());
    EXPECT_EQ(t[static_cast<std::size_t>(row[k])], time[k]);
  }
  const std::vector<double> i = f.doubles("/soil/i"), j = f.doubles("/soil/j"), sinkage = f.doubles("/soil/sinkage");
  ASSERT_EQ(i.size(), sinkage.size());
  std::vector<double> count(first.size());
  for (std::size_t k = 0; k < first.size(); ++k)
    count[k] = (k + 1 < first.size() ? first[k + 1] : static_cast<double>(i.size())) - first[k];
  for (std::size_t k = 1; k < count.size(); ++k) EXPECT_GE(count[k], count[k - 1]) << "snapshot " << k;
  EXPECT_GT(static_cast<double>(i.size()) - first.back(), 100);

  // the grid file: i, j, x, y, sinkage, plastic sinkage, pressure
  std::map<std::pair<int, int>, double> grid;
  std::ifstream csv(dir / "grid_sinkage.csv");
  ASSERT_TRUE(csv) << "no grid file";
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::vector<double> v;
    for (std::string x; std::getline(fields, x, ',');) v.push_back(std::stod(x));
    ASSERT_GE(v.size(), 5u);
    grid[{static_cast<int>(v[0]), static_cast<int>(v[1])}] = v[4];
  }
  const auto begin = static_cast<std::size_t>(first.back());
  ASSERT_EQ(grid.size(), i.size() - begin);
  for (std::size_t k = begin; k < i.size(); ++k) {
    const auto it = grid.find({static_cast<int>(i[k]), static_cast<int>(j[k])});
    ASSERT_NE(it, grid.end()) << "node " << i[k] << ", " << j[k];
    EXPECT_NEAR(sinkage[k], it->second, 1e-7 * std::abs(it->second) + 1e-9);
  }

  replace(scenario, "Soil Snapshot Interval [s]: 0.5", "Soil Snapshot Interval [s]: 0");
  std::ofstream(dir / "none.yaml") << scenario;
  ASSERT_EQ(test::run_scenario(dir / "none.yaml", dir, "none.h5", "--data-root " + kConfigs.string()), 0);
  EXPECT_FALSE(test::Hdf5File((dir / "none.h5").string()).exists("/soil"));
}

}  // namespace
