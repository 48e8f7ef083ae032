// Chrono's driver data files (ChDataDriver's format), the pure piece of the
// DataDriver template: one record a line, "time steering throttle braking"
// with an optional fifth column, clutch.  Time in s, strictly increasing;
// steering in [-1, 1] (positive turns left), throttle, braking and clutch in
// [0, 1].  Between records every channel is interpolated linearly; before the
// first record the first holds, after the last the last holds.
// Motive's extension: an optional sixth column, the gear a manual
// transmission is to select (an integer >= -1: -1 reverse, 0 neutral), held
// from each record to the next (a gear is not interpolated); without it the
// driver asks for no gear (DriverInputs::kKeepGear).
#pragma once

#include <string>
#include <vector>

#include "motive/plugin_api/subsystem.h"

namespace motive::plugins::drivers {

struct DriverRecord {
  double time = 0;  // s
  DriverInputs inputs;
};

struct DriverData {
  std::vector<DriverRecord> records;  // time strictly increasing, >= 1 record
  DriverInputs at(double time) const;
};

// Throws std::runtime_error "DISPLAY_NAME:LINE: ..." on a line with fewer than
// 4 or more than 6 numbers, a column count that changes between lines, a
// time not above the previous line's, or a value out of its range.
DriverData read_driver_data(const std::string& path, const std::string& display_name);

}  // namespace motive::plugins::drivers
