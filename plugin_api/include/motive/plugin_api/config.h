// A parsed config node as a template sees it: the JSON (or YAML) value tree
// of its file, with where each value stands in its source.
//
// The registry builds these (registry/config_reader.h) and validates them
// against the template's parameter description before a factory sees one, so
// a factory may read the keys its description declares with the types it
// declares.  The read_* helpers below convert to SI where the key is read and
// throw ConfigError naming the node otherwise.
#pragma once

#include "motive/kernel/types.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace motive {

// Where a value stands: its file, 1-based line and column (0 when unknown)
// and its JSON pointer inside the file (RFC 6901, "" for the root).
struct SourceLocation {
  std::shared_ptr<const std::string> file;  // shared by all nodes of a file
  int line = 0;
  int column = 0;
  std::string pointer;

  const std::string& file_name() const;
  // "file:line:col /pointer" (parts left out when unknown).
  std::string to_string() const;
};

class ConfigValue {
 public:
  enum class Kind { Null, Boolean, Number, String, Array, Object };
  using Member = std::pair<std::string, ConfigValue>;

  // Defined out of line: clang with libstdc++ cannot instantiate the
  // implicit ones while Member (a pair holding this incomplete class) is
  // being defined.
  ConfigValue();
  ~ConfigValue();
  ConfigValue(const ConfigValue&);
  ConfigValue(ConfigValue&&) noexcept;
  ConfigValue& operator=(const ConfigValue&);
  ConfigValue& operator=(ConfigValue&&) noexcept;

  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0;
  bool integral = false;        // the number was written without fraction or exponent
  std::string string;           // String
  std::vector<ConfigValue> elements;  // Array
  std::vector<Member> members;        // Object, in file order
  SourceLocation where;

  bool is_null() const { return kind == Kind::Null; }
  bool is_boolean() const { return kind == Kind::Boolean; }
  bool is_number() const { return kind == Kind::Number; }
  bool is_string() const { return kind == Kind::String; }
  bool is_array() const { return kind == Kind::Array; }
  bool is_object() const { return kind == Kind::Object; }

  // The member named `key`, or nullptr (also when this is not an object).
  const ConfigValue* find(const std::string& key) const;
  // The value as found, for messages: -5.8, "abc", [1, 2], an object {...}.
  std::string describe() const;
  // Compact JSON text, truncated to about max_chars.
  std::string to_json(std::size_t max_chars = 60) const;
};

const char* kind_name(ConfigValue::Kind k);

// A value in a config that a template cannot use.  The message starts with
// the node's location.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const SourceLocation& where, const std::string& message);
};

// Readers for templates.  Each throws ConfigError when the key is missing (for
// the ones without a fallback) or has the wrong shape.
const ConfigValue& require(const ConfigValue& node, const std::string& key);
double read_number(const ConfigValue& node, const std::string& key);
double read_number(const ConfigValue& node, const std::string& key, double fallback);
bool read_bool(const ConfigValue& node, const std::string& key, bool fallback);
std::string read_string(const ConfigValue& node, const std::string& key, const std::string& fallback);
Vec3 read_vec3(const ConfigValue& node, const std::string& key);
Vec3 read_vec3(const ConfigValue& node, const std::string& key, const Vec3& fallback);
// [e0, e1, e2, e3] (scalar first, Chrono's order), normalized.
Quat read_quat(const ConfigValue& node, const std::string& key, const Quat& fallback);
// [[x, y], ...]
std::vector<std::pair<double, double>> read_table(const ConfigValue& node, const std::string& key);
Vec3 as_vec3(const ConfigValue& v);
Quat as_quat(const ConfigValue& v);

// A data file a config names (a mesh, an image, a .tir file): `name` itself
// when absolute, else the first of `folders` (CreateContext::data_path)
// holding it; with `by_file_name_too`, then the first holding its file name
// alone (Chrono's files name data by their place in Chrono's own tree).
// "" when none holds it.
std::string find_data_file(const std::string& name, const std::vector<std::string>& folders,
                           bool by_file_name_too = false);

}  // namespace motive
