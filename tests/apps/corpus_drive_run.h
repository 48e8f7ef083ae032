// What the corpus drive test and the bundle test share: `motive validate`'s
// listing of the files that fit a vehicle, and a run of
// configs/scenarios/straight_line.yaml with --set options, read back.
#pragma once

#include "vehicles/cli_run.h"

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace test {

// The first "  KEY: FILE (Template)" line of a validate listing, or "".
inline std::string first_listed(const std::string& listing, const std::string& key) {
  std::istringstream in(listing);
  const std::string prefix = "  " + key + ": ";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) {
      const std::string rest = line.substr(prefix.size());
      return rest.substr(0, rest.find(' '));
    }
  return {};
}

// `--set "KEY=VALUE"` options.
inline std::string sets(const std::vector<std::pair<std::string, std::string>>& kv) {
  std::string s;
  for (const auto& [k, v] : kv) s += " --set \"" + k + "=" + v + "\"";
  return s;
}

// The value of `column` at the last row with t <= `t` (+1e-6).
inline double at(const Csv& csv, const std::string& column, double t) {
  const int c = csv.column(column), tc = csv.column("t");
  double v = csv.rows.empty() ? 0.0 : csv.rows.front()[c];
  for (const auto& row : csv.rows)
    if (row[tc] <= t + 1e-6) v = row[c];
  return v;
}

// The "moving mass: M kg" line of a run's log, or 0.
inline double moving_mass(const std::string& log) {
  const std::size_t p = log.find("moving mass: ");
  return p == std::string::npos ? 0.0 : std::stod(log.substr(p + 13));
}

}  // namespace test
