// Reading one config file, JSON or YAML, into a ConfigValue tree that keeps
// each value's line, column and JSON pointer.
//
// JSON is read as Project Chrono's vehicle data writes it: `//` and `/* */`
// comments are allowed, keys may hold spaces, units and punctuation.  Trailing
// commas are not JSON and are errors (as in Chrono's RapidJSON reader).  JSON is
// read by nlohmann-json's SAX parser through an input that counts the bytes
// read, so every value keeps its line and column (found incrementally, in
// linear time); syntax errors are worded by Motive (json_syntax.h).
//
// YAML (yaml-cpp) maps to the same tree: plain scalars become null, booleans
// or numbers when they read as such, quoted scalars stay strings.
#pragma once

#include "motive/plugin_api/config.h"
#include "motive/registry/diagnostics.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace motive {

// What one read accepts: the one place these limits are set.  Past a limit
// the read stops with an error naming the file (and line where one exists)
// instead of exhausting memory or the stack.
struct ReadLimits {
  int max_depth = 200;                            // arrays and objects nested
  std::uintmax_t max_file_bytes = 256u << 20;     // 256 MB
  std::size_t max_yaml_values = 1'000'000;        // YAML nodes, each use of an alias counted again
  std::size_t max_array_values = 1'000'000;       // values in one array (curve and table points)
};

// `file` is the name used in messages.  On a syntax error or a limit passed:
// nullopt, and one error with the position of the problem added to
// `diagnostics`.  Duplicate keys are warnings.
std::optional<ConfigValue> parse_json(const std::string& text, const std::string& file,
                                      Diagnostics& diagnostics, const ReadLimits& limits = {});
std::optional<ConfigValue> parse_yaml(const std::string& text, const std::string& file,
                                      Diagnostics& diagnostics, const ReadLimits& limits = {});

// Reads `path` (YAML for .yaml/.yml, JSON otherwise), naming it `display` in
// messages.
std::optional<ConfigValue> read_config_file(const std::filesystem::path& path, const std::string& display,
                                            Diagnostics& diagnostics, const ReadLimits& limits = {});

// RFC 6901 escaping of one reference token ("~" -> "~0", "/" -> "~1").
std::string json_pointer_token(const std::string& key);

}  // namespace motive
