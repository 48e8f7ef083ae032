// The loaders under fuzzing, one function per target: each reads one input
// through the real loader and returns its error message ("" when the input
// was accepted).  A loader's documented error (ConfigError, TirError,
// BmpError, ModelError, the drivers' runtime_error) is a clean refusal;
// anything else escapes: libFuzzer reports it as a crash, and the
// regression test (test_fuzz_regressions.cpp) as a failure.
//
// Each target_*.cpp defines one of these and, unless MOTIVE_FUZZ_NO_ENTRY is
// defined (the regression test links them all), LLVMFuzzerTestOneInput.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace motive::fuzz {

std::string load_json(const std::uint8_t* data, std::size_t size);
std::string load_yaml(const std::uint8_t* data, std::size_t size);
std::string load_tir(const std::uint8_t* data, std::size_t size);
std::string load_bmp(const std::uint8_t* data, std::size_t size);
std::string load_obj(const std::uint8_t* data, std::size_t size);
std::string load_driver_data(const std::uint8_t* data, std::size_t size);
std::string load_path(const std::uint8_t* data, std::size_t size);
std::string load_scenario(const std::uint8_t* data, std::size_t size);

}  // namespace motive::fuzz

#ifdef MOTIVE_FUZZ_NO_ENTRY
#define MOTIVE_FUZZ_ENTRY(loader)
#else
#define MOTIVE_FUZZ_ENTRY(loader)                                                     \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    motive::fuzz::loader(data, size);                                                 \
    return 0;                                                                         \
  }
#endif
