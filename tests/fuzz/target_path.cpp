// Chrono's path files (plugins/drivers/common/bezier_path.cpp): the bytes go
// to a file, read into a Bezier path, then queried as the PathFollower does.
#include "fuzz_targets.h"

#include "drivers/common/bezier_path.h"
#include "fuzz_input.h"

#include <stdexcept>

namespace motive::fuzz {

std::string load_path(const std::uint8_t* data, std::size_t size) {
  static InputFile file("path", ".txt");
  try {
    const auto path = motive::plugins::drivers::read_path_file(file.write(data, size), "fuzz_path.txt");
    motive::plugins::drivers::PathTracker tracker(path);
    (void)tracker.closest(motive::Vec3(1, 2, 0));
    (void)tracker.closest(motive::Vec3(3, 2, 0));
    return {};
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

}  // namespace motive::fuzz

MOTIVE_FUZZ_ENTRY(load_path)
