// YAML into the same ConfigValue tree as JSON, positions from yaml-cpp's marks.
#include "motive/registry/config_reader.h"

#include "motive/plugin_api/source_file.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <memory>
#include <unordered_map>

namespace motive {

namespace {

// The YAML 1.2 core schema's reading of a plain scalar.
void plain_scalar(const std::string& s, ConfigValue& v) {
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return;
  if (s == "true" || s == "True" || s == "TRUE") {
    v.kind = ConfigValue::Kind::Boolean;
    v.boolean = true;
    return;
  }
  if (s == "false" || s == "False" || s == "FALSE") {
    v.kind = ConfigValue::Kind::Boolean;
    return;
  }
  const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
  double x = 0;
  const auto r = std::from_chars(begin, s.data() + s.size(), x);
  if (r.ec == std::errc() && r.ptr == s.data() + s.size()) {
    v.kind = ConfigValue::Kind::Number;
    v.number = x;
    v.integral = s.find_first_of(".eE") == std::string::npos;
    return;
  }
  v.kind = ConfigValue::Kind::String;
  v.mutable_string() = s;
}

// Thrown when a limit is passed (the message is already in the diagnostics).
struct LimitPassed {};

// The node graph yaml-cpp builds shares an aliased node among its uses; the
// tree copies it at each use, so a few lines of nested aliases can stand for
// billions of values ("billion laughs").  Every value copied counts against
// a budget.
class Converter {
 public:
  Converter(const std::string& file, Diagnostics& d, const ReadLimits& limits)
      : file_(new SourceFile(file)), diagnostics_(d), limits_(limits) {}

  // `node`, whose parent container is `parent` (SourceFile::kRoot for the
  // root) and token there `token`
  ConfigValue convert(const YAML::Node& node, std::uint32_t parent, std::uint32_t token, int depth) {
    ConfigValue v;
    const YAML::Mark mark = node.Mark();
    v.where = SourceLocation(file_.get(), mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0,
                             parent, token);
    if (++values_ > limits_.max_yaml_values)
      fail(v.where, "the YAML expands to more than " + std::to_string(limits_.max_yaml_values) +
                        " values, each use of an alias counted (the reader's limit)");
    if (depth > limits_.max_depth)
      fail(v.where, "YAML nesting deeper than " + std::to_string(limits_.max_depth));
    switch (node.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        break;
      case YAML::NodeType::Scalar:
        if (node.Tag() == "!") {  // quoted: always a string
          v.kind = ConfigValue::Kind::String;
          v.mutable_string() = node.Scalar();
        } else {
          plain_scalar(node.Scalar(), v);
        }
        break;
      case YAML::NodeType::Sequence: {
        v.kind = ConfigValue::Kind::Array;
        if (node.size() > limits_.max_array_values)
          fail(v.where, "more than " + std::to_string(limits_.max_array_values) +
                            " values in one array (the reader's limit on table and curve points)");
        const std::uint32_t self = file_->add_container(parent, token, true);
        auto& elements = v.mutable_elements();
        elements.reserve(node.size());
        for (const YAML::Node& e : node)
          elements.push_back(convert(e, self, static_cast<std::uint32_t>(elements.size()), depth + 1));
        break;
      }
      case YAML::NodeType::Map: {
        v.kind = ConfigValue::Kind::Object;
        const std::uint32_t self = file_->add_container(parent, token, false);
        auto& members = v.mutable_members();
        members.reserve(node.size());
        for (const auto& kv : node) {
          const std::uint32_t key = intern(kv.first.Scalar());
          // the value first: its own keys may grow the file's key table,
          // which would leave a reference into it dangling (found by fuzz_yaml)
          ConfigValue value = convert(kv.second, self, key, depth + 1);
          members.emplace_back(file_->key(key), std::move(value));
        }
        break;
      }
    }
    return v;
  }

 private:
  [[noreturn]] void fail(const SourceLocation& where, const std::string& message) {
    diagnostics_.error(where, message);
    throw LimitPassed{};
  }

  // one entry per distinct key in the file's table
  std::uint32_t intern(const std::string& k) {
    const auto it = key_ids_.find(k);
    if (it != key_ids_.end()) return it->second;
    const std::uint32_t id = file_->add_key(ConfigKey(k));
    key_ids_.emplace(k, id);
    return id;
  }

  SourceFileRef file_;
  std::unordered_map<std::string, std::uint32_t> key_ids_;
  Diagnostics& diagnostics_;
  const ReadLimits& limits_;
  std::size_t values_ = 0;
};

}  // namespace

std::optional<ConfigValue> parse_yaml(const std::string& text, const std::string& file,
                                      Diagnostics& diagnostics, const ReadLimits& limits) {
  auto name = std::make_shared<const std::string>(file);
  try {
    const YAML::Node root = YAML::Load(text);
    return Converter(file, diagnostics, limits).convert(root, SourceFile::kRoot, 0, 0);
  } catch (const LimitPassed&) {
    return std::nullopt;
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own guard (its parser recurses) fires before the
    // converter's depth limit, with the words "bad file": say what it is
    diagnostics.error({name, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0, ""},
                      "YAML nesting deeper than the YAML parser's limit of " + std::to_string(e.depth()) + " levels");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    diagnostics.error({name, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0, ""},
                      "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
}

}  // namespace motive
