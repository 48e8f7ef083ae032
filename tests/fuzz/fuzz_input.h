// What every fuzz target shares: the bytes libFuzzer hands over, as text, or
// as a file for the loaders that read a path (one file per process, named
// by the target and the process id, rewritten at each input and removed at
// exit).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace motive::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

class InputFile {
 public:
  // `stem`: the target's name; `extension` with its dot (".bmp")
  InputFile(const std::string& stem, const std::string& extension)
      : path_((std::filesystem::temp_directory_path() /
               ("motive_fuzz_" + stem + "_" + std::to_string(::getpid()) + extension))
                  .string()) {}
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // Replaces the file's content with the input and returns its path.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::fprintf(stderr, "cannot write the fuzz input file %s\n", path_.c_str());
      std::abort();
    }
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace motive::fuzz
