// Gray-scale BMP height maps (plugins/terrain/rigid_terrain/bmp_reader.cpp):
// read_gray_bmp reads a path, so the bytes go to a file first.
#include "fuzz_targets.h"

#include "fuzz_input.h"
#include "terrain/rigid_terrain/bmp_reader.h"

namespace motive::fuzz {

std::string load_bmp(const std::uint8_t* data, std::size_t size) {
  static InputFile file("bmp", ".bmp");
  try {
    const auto image = motive::plugins::terrain::read_gray_bmp(file.write(data, size));
    if (image.gray.size() != static_cast<std::size_t>(image.width) * image.height) std::abort();
    return {};
  } catch (const motive::plugins::terrain::BmpError& e) {
    return e.what();
  }
}

}  // namespace motive::fuzz

MOTIVE_FUZZ_ENTRY(load_bmp)
