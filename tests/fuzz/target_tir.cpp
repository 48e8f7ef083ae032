// TNO / ADAMS .tir property files (plugins/tires/common/tir_file.cpp):
// TirFile::parse on the bytes, then the reads a tire template makes (a
// dimensional number, a string, a load curve table, the unused keys).
#include "fuzz_targets.h"

#include "fuzz_input.h"
#include "tir_file.h"

namespace motive::fuzz {

std::string load_tir(const std::uint8_t* data, std::size_t size) {
  using namespace motive::plugins::tire_common;
  try {
    const TirFile f = TirFile::parse(as_text(data, size), "fuzz.tir");
    (void)f.number_or("UNLOADED_RADIUS", dim::length);
    (void)f.number_or("VERTICAL_STIFFNESS", dim::stiffness);
    (void)f.text("PROPERTY_FILE_FORMAT");
    (void)f.table("DEFLECTION_LOAD_CURVE", {dim::length, dim::force});
    (void)f.unused();
    (void)f.unused_tables();
    return {};
  } catch (const TirError& e) {
    return e.what();
  }
}

}  // namespace motive::fuzz

MOTIVE_FUZZ_ENTRY(load_tir)
