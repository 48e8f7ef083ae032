// YAML into the same ConfigValue tree as JSON, positions from yaml-cpp's marks.
#include "motive/registry/config_reader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <memory>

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
  v.string = s;
}

// Thrown when a limit is passed (the message is already in the diagnostics).
struct LimitPassed {};

// The node graph yaml-cpp builds shares an aliased node among its uses; the
// tree copies it at each use, so a few lines of nested aliases can stand for
// billions of values ("billion laughs").  Every value copied counts against
// a budget.
class Converter {
 public:
  Converter(std::shared_ptr<const std::string> file, Diagnostics& d, const ReadLimits& limits)
      : file_(std::move(file)), diagnostics_(d), limits_(limits) {}

  ConfigValue convert(const YAML::Node& node, const std::string& pointer, int depth) {
    ConfigValue v;
    const YAML::Mark mark = node.Mark();
    v.where = {file_, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0, pointer};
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
          v.string = node.Scalar();
        } else {
          plain_scalar(node.Scalar(), v);
        }
        break;
      case YAML::NodeType::Sequence:
        v.kind = ConfigValue::Kind::Array;
        if (node.size() > limits_.max_array_values)
          fail(v.where, "more than " + std::to_string(limits_.max_array_values) +
                            " values in one array (the reader's limit on table and curve points)");
        v.elements.reserve(node.size());
        for (const YAML::Node& e : node)
          v.elements.push_back(convert(e, pointer + "/" + std::to_string(v.elements.size()), depth + 1));
        break;
      case YAML::NodeType::Map:
        v.kind = ConfigValue::Kind::Object;
        v.members.reserve(node.size());
        for (const auto& kv : node) {
          const std::string key = kv.first.Scalar();
          v.members.emplace_back(key, convert(kv.second, pointer + "/" + json_pointer_token(key), depth + 1));
        }
        break;
    }
    return v;
  }

 private:
  [[noreturn]] void fail(const SourceLocation& where, const std::string& message) {
    diagnostics_.error(where, message);
    throw LimitPassed{};
  }

  std::shared_ptr<const std::string> file_;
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
    return Converter(name, diagnostics, limits).convert(root, "", 0);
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
