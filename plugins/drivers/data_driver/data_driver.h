// Driver DataDriver: plays back Chrono's driver data files (driver_data.h:
// "time steering throttle braking [clutch [gear]]" per line, linearly
// interpolated (the gear held), first and last records held outside their times).  Motive's
// own keys (Chrono builds ChDataDriver in code, not from JSON):
//
//   "Type": "Driver", "Template": "DataDriver",
//   "Data File": "generic/driver/Sample_Maneuver.txt"
//
// The file resolves through the data search path; its errors (bad column
// counts, time not increasing, values out of range) are config errors
// naming the file and line.  No state: the commands are a function of time.
#pragma once

#include <span>

#include "../common/driver_data.h"
#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

class DataDriver final : public DriverSubsystem {
 public:
  static constexpr const char* kTemplate = "DataDriver";
  static constexpr const char* kMeaning = "driver commands from a time table, linearly interpolated";
  static std::span<const motive_param> parameters();

  DataDriver(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext&) noexcept override { return {}; }
  Status synchronize(double time, const DriverInputs&) noexcept override {
    inputs_ = data_.at(time);
    return {};
  }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }

  void observe(const VehicleState&) noexcept override {}
  DriverInputs inputs() const noexcept override { return inputs_; }

  const drivers::DriverData& data() const noexcept { return data_; }

 private:
  drivers::DriverData data_;
  DriverInputs inputs_;
};

}  // namespace motive::plugins
