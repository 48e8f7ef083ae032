// Chrono's corpus vehicles through `motive run`, parked and then driven
// straight: the scenario, the weight by hand from the files, and what the
// checks measure in the CSV.  Shared by the vehicle tests of each
// suspension family.
#pragma once

#include "support/chrono_data.h"
#include "cli_run.h"
#include "motive/registry/config_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace test {

inline const std::filesystem::path kCorpus =
    motive_test::chrono_data_dir();

// Every "Mass" below `v`.
inline double file_masses(const motive::ConfigValue& v) {
  double m = 0;
  for (const auto& [key, child] : v.members())
    m += (key == "Mass" || key == "Mass [kg]") && child.is_number() ? child.number : file_masses(child);
  for (const motive::ConfigValue& e : v.elements()) m += file_masses(e);
  return m;
}

// The objects of a suspension file that are single bodies on the centre
// line (every other object is a left-side body that Chrono mirrors).
using CentreBodies = std::function<std::set<std::string>(const motive::ConfigNode& suspension)>;

// The vehicle's mass by hand from its files: every "Mass" of every use of
// every file, a suspension's mirrored bodies twice, `extra` of each
// suspension node (masses a file gives once for two bodies), and
// `tire_mass` on each wheel (`wheels` counts them).
inline double vehicle_mass_by_hand(const std::string& file, double tire_mass, const CentreBodies& centre, int& wheels,
                                   const std::function<double(const motive::ConfigNode&)>& extra = {}) {
  using namespace motive;
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(file, DataPath::standard({kCorpus}, false), d);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  double m = 0;
  wheels = 0;
  for (const ConfigNode& n : tree.nodes()) {
    m += file_masses(n.value());
    if (n.type == "Suspension") {
      const std::set<std::string> single = centre(n);
      for (const auto& [key, child] : n.value().members())
        if (child.is_object() && !single.count(key)) m += file_masses(child);
      if (extra) m += extra(n);
    }
    wheels += n.type == "Wheel";
  }
  return m + wheels * tire_mass;
}

inline double tire_file_mass(const std::string& tire) {
  motive::Diagnostics d;
  const motive::ConfigTree tree = motive::ConfigTree::load(tire, motive::DataPath::standard({kCorpus}, false), d);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  return tree.nodes().empty() ? 0.0 : file_masses(tree.nodes().at(0).value());
}

// Braked-free parking for `park_s` (the DataDriver's zero inputs), then
// `throttle` from one second later to the end, on the 300 m flat patch.
struct ParkThenDrive {
  const char *vehicle, *tire, *engine, *transmission;
  double park_s = 2;
  double throttle = 0.4;
  double duration_s = 6;
  double initial_height_m = 0.7;
};

// Writes the driver and scenario into `dir` and runs them; the CSV, or
// nullopt (with a test failure naming the log) when the run fails.
inline std::optional<Csv> run_park_then_drive(const ParkThenDrive& r, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "drive.txt") << "0 0 0 0\n"
                                   << r.park_s << " 0 0 0\n"
                                   << r.park_s + 1 << " 0 " << r.throttle << " 0\n"
                                   << r.duration_s << " 0 " << r.throttle << " 0\n";
  std::ofstream(dir / "drive.json")
      << R"({"Name": "park, then straight", "Type": "Driver", "Template": "DataDriver", "Data File": "drive.txt"})";
  std::ofstream(dir / "scenario.yaml") << "Name: straight\n"
                                       << "Vehicle Input File: " << r.vehicle << "\n"
                                       << "Tire Input File: " << r.tire << "\n"
                                       << "Engine Input File: " << r.engine << "\n"
                                       << "Transmission Input File: " << r.transmission << "\n"
                                       << "Terrain Input File: terrain/flat_300x20.yaml\n"
                                       << "Driver Input File: " << (dir / "drive.json").string() << "\n"
                                       << "Initial Location [m]: [-100, 0, " << r.initial_height_m << "]\n"
                                       << "Duration [s]: " << r.duration_s << "\n"
                                       << "Vehicle Step [s]: 2.0e-3\n";
  const std::string roots =
      "--data-root " + kCorpus.string() + " --data-root " + (std::filesystem::path(MOTIVE_SOURCE_DIR) / "configs").string();
  const int rc = run_scenario(dir / "scenario.yaml", dir, "out.csv", roots);
  EXPECT_EQ(rc, 0) << slurp(dir / "out.csv.log");
  if (rc != 0) return std::nullopt;
  return read_csv(dir / "out.csv");
}

// The mean over [t0, t1] of the sum of the wheels' normal loads, N.
inline double mean_total_load(const Csv& csv, int wheels, double t0, double t1) {
  std::vector<int> fz;
  for (int axle = 0; axle < wheels / 2; ++axle)
    for (const char* side : {"L", "R"}) fz.push_back(csv.column("Fz_" + std::to_string(axle) + side));
  const int t = csv.column("t");
  double load = 0;
  int n = 0;
  for (const auto& row : csv.rows)
    if (row[t] >= t0 && row[t] <= t1) {
      for (int c : fz) load += row[c];
      ++n;
    }
  return n ? load / n : 0.0;
}

// From `t_start` to the end of the run.
struct Straightness {
  double end_speed;   // m/s
  double distance;    // along x, m
  double yaw_change;  // rad
  double sideways;    // along y, m
};

inline Straightness straightness_after(const Csv& csv, double t_start) {
  const int t = csv.column("t"), x = csv.column("x"), y = csv.column("y"), yaw = csv.column("yaw"),
            v = csv.column("forward_speed");
  std::vector<double> start = csv.rows.back();
  for (const auto& row : csv.rows)
    if (row[t] >= t_start - 1e-9) {
      start = row;
      break;
    }
  const std::vector<double>& end = csv.rows.back();
  return {end[v], end[x] - start[x], end[yaw] - start[yaw], end[y] - start[y]};
}

}  // namespace test
