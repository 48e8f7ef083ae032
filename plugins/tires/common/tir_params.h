// What the readers of Magic Formula property sets (Pac02Tire's
// pac02_params.cpp, MFTire's mf_params.cpp) share beyond the .tir reader
// (tir_file.h): the problems of a set reported together, the side a tire
// was measured on (TYRESIDE) and the turn-slip keys of MF-Tyre.
#pragma once

#include "motive/plugin_api/plugin_api.h"

#include <optional>
#include <string>
#include <vector>

namespace motive::plugins::tire_common {

// The side of the vehicle a tire was measured on (TYRESIDE) or is mounted on.
enum class TireSide { Unknown, Left, Right };

// "LEFT", "RIGHT" or "UNKNOWN", in any case; nullopt otherwise.
std::optional<TireSide> tire_side_named(std::string text);

// Turn-slip coefficients of MF-Tyre (PDXP1, PKYP1, PHYP1, PECP1, QDTP1,
// QCRP1, QBRP1, QDRP1, ...): two letters after P or Q, then P and a digit.
bool turn_slip_key(const std::string& key);

// Every problem of a property set, reported together.
struct TirProblems {
  std::vector<std::string> lines;
  void add(std::string s) { lines.push_back(std::move(s)); }
  // ConfigError at `where`, or (no config node) a TirError of the lines alone
  void throw_if_any(const SourceLocation* where) const;
};

}  // namespace motive::plugins::tire_common
