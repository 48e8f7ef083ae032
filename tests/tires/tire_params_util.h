// Helpers of the tire parameter tests (Fiala, TMsimple, TMeasy): parse a
// JSON text, edit it, catch the ConfigError of a reader, and visit every
// file of a template in Chrono's corpus (MOTIVE_CHRONO_DATA) when present.
#pragma once

#include "support/chrono_data.h"
#include "motive/registry/config_reader.h"
#include "motive/registry/validate.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <sstream>
#include <string>

namespace motive::tire_test {

inline ConfigValue parse(const std::string& text, const std::string& file = "tire.json") {
  Diagnostics d;
  std::optional<ConfigValue> v = parse_json(text, file, d);
  EXPECT_TRUE(v) << d.to_string();
  return v ? *v : ConfigValue{};
}

// The message of the ConfigError `read` throws on `text` parsed as `file`;
// empty when it throws none.
template <class Read>
std::string config_error_of(const Read& read, const std::string& text, const std::string& file = "bad_tire.json") {
  try {
    read(parse(text, file));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// `text` with the first `from` replaced by `to` (a failure if absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

inline std::filesystem::path corpus() { return motive_test::chrono_data_dir(); }

inline ConfigValue read_file(const std::filesystem::path& path, const std::string& display) {
  Diagnostics d;
  std::optional<ConfigValue> v = read_config_file(path, display, d);
  EXPECT_TRUE(v) << d.to_string();
  return v ? *v : ConfigValue{};
}

// Every .json file of the corpus that names "<template_name>": validated
// against `description` (no errors; no warnings when `no_warnings`), then
// handed to each(node, display); returns how many there were.
template <class Each>
int for_each_corpus_file(const std::string& template_name, std::span<const motive_param> description,
                         bool no_warnings, const Each& each) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(corpus())) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    if (text.str().find("\"" + template_name + "\"") == std::string::npos) continue;
    const std::string display = e.path().lexically_relative(corpus()).generic_string();
    const ConfigValue node = read_file(e.path(), display);
    Diagnostics d;
    validate_parameters(node, description, "Tire " + template_name, {}, d);
    EXPECT_EQ(d.num_errors(), 0) << d.to_string();
    if (no_warnings) EXPECT_EQ(d.num_warnings(), 0) << d.to_string();
    each(node, display);
    ++n;
  }
  return n;
}

}  // namespace motive::tire_test
