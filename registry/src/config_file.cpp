// One config file from disk, within the reader's size limit.
#include "motive/registry/config_reader.h"

#include <fstream>
#include <iterator>
#include <memory>
#include <system_error>

namespace motive {

std::string json_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::optional<ConfigValue> read_config_file(const std::filesystem::path& path, const std::string& display,
                                            Diagnostics& diagnostics, const ReadLimits& limits) {
  const SourceLocation file{std::make_shared<const std::string>(display), 0, 0, ""};
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error(file, "cannot open the file");
    return std::nullopt;
  }
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > limits.max_file_bytes) {
    diagnostics.error(file, "the file is " + std::to_string(size) + " bytes, more than the reader's limit of " +
                                std::to_string(limits.max_file_bytes) + " bytes");
    return std::nullopt;
  }
  std::string text;
  if (!ec) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
  } else {
    // no size known (a pipe, a device such as /dev/zero): read at most one
    // byte past the limit, so an endless source ends in the same error
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
      text.append(buffer, static_cast<std::size_t>(in.gcount()));
      if (text.size() > limits.max_file_bytes) {
        diagnostics.error(file, "the file is more than the reader's limit of " +
                                    std::to_string(limits.max_file_bytes) + " bytes");
        return std::nullopt;
      }
    }
  }
  const std::string ext = path.extension().string();
  if (ext == ".yaml" || ext == ".yml") return parse_yaml(text, display, diagnostics, limits);
  return parse_json(text, display, diagnostics, limits);
}

}  // namespace motive
