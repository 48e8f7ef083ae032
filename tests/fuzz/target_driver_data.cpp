// Chrono's driver data files (plugins/drivers/common/driver_data.cpp): the
// bytes go to a file, read as DataDriver records, then sampled between and
// beyond them as the driver does each step.
#include "fuzz_targets.h"

#include "drivers/common/driver_data.h"
#include "fuzz_input.h"

#include <stdexcept>

namespace motive::fuzz {

std::string load_driver_data(const std::uint8_t* data, std::size_t size) {
  static InputFile file("driver_data", ".txt");
  try {
    const auto d = motive::plugins::drivers::read_driver_data(file.write(data, size), "fuzz_driver.txt");
    const double t0 = d.records.front().time, t1 = d.records.back().time;
    for (double t : {t0 - 1, t0, 0.5 * (t0 + t1), t1, t1 + 1}) (void)d.at(t);
    return {};
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

}  // namespace motive::fuzz

MOTIVE_FUZZ_ENTRY(load_driver_data)
