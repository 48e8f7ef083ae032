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

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace motive {

class SourceFile;  // motive/plugin_api/source_file.h: what the values of one file share

// Where a value stands: its file, 1-based line and column (0 when unknown)
// and its JSON pointer inside the file (RFC 6901, "" for the root).
//
// The pointer is not stored as text: a reader gives each value its parent
// container's entry in the file's path table (shared by the file's values
// like its name) and its token there (an array index or an interned key),
// and pointer() builds the text when a message needs it.  A location made by
// hand (the constructor below, set_pointer) carries its pointer text.  24
// bytes, most of a large file's values being small (issue 17).
struct SourceLocation {
  SourceLocation() = default;
  // By hand: a file name (null for none), line, column and pointer text.
  SourceLocation(std::shared_ptr<const std::string> file, int line, int column, std::string pointer = {});
  // A reader's: the value's parent container (SourceFile::kRoot for the
  // file's root) and its token there.
  SourceLocation(SourceFile* file, int line, int column, std::uint32_t parent, std::uint32_t token);
  SourceLocation(const SourceLocation& o);
  SourceLocation(SourceLocation&& o) noexcept;
  SourceLocation& operator=(const SourceLocation& o);
  SourceLocation& operator=(SourceLocation&& o) noexcept;
  ~SourceLocation();

  const std::string& file_name() const;
  bool has_file() const;
  bool has_pointer() const;
  std::string pointer() const;
  // Replaces the pointer by `pointer` (RFC 6901 text).
  void set_pointer(std::string pointer);
  // "file:line:col /pointer" (parts left out when unknown).
  std::string to_string() const;

  int line = 0;
  int column = 0;

 private:
  const SourceFile* file_ = nullptr;  // counted reference
  std::uint32_t parent_ = 0xFFFFFFFFu;  // SourceFile::kRoot
  std::uint32_t token_ = 0;
};

// A member's key.  A reader interns the keys of a file (the same few names
// repeat in every object), so a key costs one counted reference (8 bytes);
// one made by hand holds its own copy.  Reads as a const std::string&.
class ConfigKey {
 public:
  ConfigKey();
  ConfigKey(std::string text);
  ConfigKey(const char* text) : ConfigKey(std::string(text)) {}
  ConfigKey(const ConfigKey& o) noexcept : node_(o.node_) { node_->refs.fetch_add(1, std::memory_order_relaxed); }
  ConfigKey(ConfigKey&& o) noexcept;
  ConfigKey& operator=(const ConfigKey& o) noexcept;
  ConfigKey& operator=(ConfigKey&& o) noexcept;
  ~ConfigKey();

  const std::string& str() const { return node_->text; }
  operator const std::string&() const { return node_->text; }
  bool empty() const { return node_->text.empty(); }
  std::size_t size() const { return node_->text.size(); }
  const char* c_str() const { return node_->text.c_str(); }
  // The same interned key (a reader's keys of one text are one).
  bool shares_text_with(const ConfigKey& o) const { return node_ == o.node_; }

  friend bool operator==(const ConfigKey& a, const ConfigKey& b) { return a.node_ == b.node_ || a.str() == b.str(); }
  friend bool operator==(const ConfigKey& a, const std::string& b) { return a.str() == b; }
  friend bool operator==(const ConfigKey& a, const char* b) { return a.str() == b; }
  friend bool operator<(const ConfigKey& a, const ConfigKey& b) { return a.str() < b.str(); }
  friend std::string operator+(const std::string& a, const ConfigKey& b) { return a + b.str(); }
  friend std::string operator+(std::string&& a, const ConfigKey& b) { return std::move(a) + b.str(); }
  friend std::string operator+(const char* a, const ConfigKey& b) { return a + b.str(); }
  friend std::string operator+(const ConfigKey& a, const std::string& b) { return a.str() + b; }
  friend std::string operator+(const ConfigKey& a, const char* b) { return a.str() + b; }

 private:
  struct Node {
    std::atomic<std::size_t> refs{1};
    std::string text;
  };
  static Node* empty_node();
  void release() noexcept;
  Node* node_;
};

class ConfigValue {
 public:
  enum class Kind : std::uint8_t { Null, Boolean, Number, String, Array, Object };
  using Member = std::pair<ConfigKey, ConfigValue>;

  // Defined out of line: clang with libstdc++ cannot instantiate the
  // implicit ones while Member (a pair holding this incomplete class) is
  // being defined; and the payload is a union.
  ConfigValue();
  ~ConfigValue();
  ConfigValue(const ConfigValue&);
  ConfigValue(ConfigValue&&) noexcept;
  ConfigValue& operator=(const ConfigValue&);
  ConfigValue& operator=(ConfigValue&&) noexcept;

  SourceLocation where;
  double number = 0;
  Kind kind = Kind::Null;
  bool boolean = false;
  bool integral = false;        // the number was written without fraction or exponent

  // The payload: a string, the elements of an array or the members of an
  // object (in file order), one at a time in shared storage; empty when the
  // value holds another one.
  const std::string& string() const { return held_ == Held::String ? payload_.string : no_string(); }
  const std::vector<ConfigValue>& elements() const {
    return held_ == Held::Elements ? payload_.elements : no_elements();
  }
  const std::vector<Member>& members() const { return held_ == Held::Members ? payload_.members : no_members(); }
  // The payload to fill: what the value held before (another payload) is
  // dropped.  `kind` is set apart.
  std::string& mutable_string();
  std::vector<ConfigValue>& mutable_elements();
  std::vector<Member>& mutable_members();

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

 private:
  enum class Held : std::uint8_t { Nothing, String, Elements, Members };
  union Payload {
    Payload() {}
    ~Payload() {}
    std::string string;
    std::vector<ConfigValue> elements;
    std::vector<Member> members;
  };
  static const std::string& no_string();
  static const std::vector<ConfigValue>& no_elements();
  static const std::vector<Member>& no_members();
  void drop();
  void take(ConfigValue&& o) noexcept;
  void copy(const ConfigValue& o);

  Held held_ = Held::Nothing;
  Payload payload_;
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
