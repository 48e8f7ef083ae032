#include "data_driver.h"

#include "../common/text_table.h"

namespace motive::plugins {

namespace {

constexpr motive_param kParams[] = {
    param::file("Data File",
                "text file of lines \"time steering throttle braking [clutch [gear]]\" (gear: Motive's column, "
                "the manual gear to select, held between lines)"),
};

drivers::DriverData read_data(const ConfigValue& config, const CreateContext& context) {
  const ConfigValue& file = require(config, "Data File");
  try {
    const std::string path = drivers::resolve_data_file(file.string(), context.data_path);
    return drivers::read_driver_data(path, path);
  } catch (const std::exception& e) {
    throw ConfigError(file.where, e.what());
  }
}

}  // namespace

std::span<const motive_param> DataDriver::parameters() { return kParams; }

DataDriver::DataDriver(const ConfigValue& config, const CreateContext& context)
    : DriverSubsystem(read_string(config, "Name", "data_driver")), data_(read_data(config, context)) {
  inputs_ = data_.at(0);
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_data_driver", "0.1.0", motive::plugins::DataDriver)
