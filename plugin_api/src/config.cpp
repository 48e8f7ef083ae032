#include "motive/plugin_api/config.h"

#include <cmath>
#include <filesystem>
#include <cstdio>
#include <sstream>

namespace motive {

ConfigValue::ConfigValue() = default;
ConfigValue::~ConfigValue() = default;
ConfigValue::ConfigValue(const ConfigValue&) = default;
ConfigValue::ConfigValue(ConfigValue&&) noexcept = default;
ConfigValue& ConfigValue::operator=(const ConfigValue&) = default;
ConfigValue& ConfigValue::operator=(ConfigValue&&) noexcept = default;

namespace {

const std::string kNoFile;

void append_json(const ConfigValue& v, std::string& out, std::size_t max_chars) {
  if (out.size() > max_chars) return;
  switch (v.kind) {
    case ConfigValue::Kind::Null: out += "null"; break;
    case ConfigValue::Kind::Boolean: out += v.boolean ? "true" : "false"; break;
    case ConfigValue::Kind::Number: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", v.number);
      out += buf;
      break;
    }
    case ConfigValue::Kind::String: out += '"' + v.string + '"'; break;
    case ConfigValue::Kind::Array:
      out += '[';
      for (std::size_t i = 0; i < v.elements.size(); ++i) {
        if (i) out += ", ";
        append_json(v.elements[i], out, max_chars);
        if (out.size() > max_chars) break;
      }
      out += ']';
      break;
    case ConfigValue::Kind::Object:
      out += '{';
      for (std::size_t i = 0; i < v.members.size(); ++i) {
        if (i) out += ", ";
        out += '"' + v.members[i].first + "\": ";
        append_json(v.members[i].second, out, max_chars);
        if (out.size() > max_chars) break;
      }
      out += '}';
      break;
  }
}

[[noreturn]] void fail(const ConfigValue& v, const std::string& what) {
  throw ConfigError(v.where, what + ", got " + v.describe());
}

}  // namespace

const std::string& SourceLocation::file_name() const { return file ? *file : kNoFile; }

std::string SourceLocation::to_string() const {
  std::string s = file_name();
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
    s += ':';
    s += std::to_string(column);
  }
  if (!pointer.empty()) {
    if (!s.empty()) s += ' ';
    s += pointer;
  }
  return s;
}

const ConfigValue* ConfigValue::find(const std::string& key) const {
  if (kind != Kind::Object) return nullptr;
  for (const auto& m : members)
    if (m.first == key) return &m.second;
  return nullptr;
}

std::string ConfigValue::to_json(std::size_t max_chars) const {
  std::string s;
  append_json(*this, s, max_chars);
  if (s.size() > max_chars) s = s.substr(0, max_chars) + "...";
  return s;
}

std::string ConfigValue::describe() const {
  switch (kind) {
    case Kind::Null: return "null";
    case Kind::Boolean: return to_json();
    case Kind::Number: return to_json();
    case Kind::String: return to_json();
    case Kind::Array: return to_json();
    case Kind::Object: return "an object " + to_json();
  }
  return "?";
}

const char* kind_name(ConfigValue::Kind k) {
  switch (k) {
    case ConfigValue::Kind::Null: return "null";
    case ConfigValue::Kind::Boolean: return "boolean";
    case ConfigValue::Kind::Number: return "number";
    case ConfigValue::Kind::String: return "string";
    case ConfigValue::Kind::Array: return "array";
    case ConfigValue::Kind::Object: return "object";
  }
  return "?";
}

ConfigError::ConfigError(const SourceLocation& where, const std::string& message)
    : std::runtime_error(where.to_string() + ": " + message) {}

const ConfigValue& require(const ConfigValue& node, const std::string& key) {
  if (!node.is_object()) fail(node, "expected an object");
  if (const ConfigValue* v = node.find(key)) return *v;
  throw ConfigError(node.where, "missing required key \"" + key + "\"");
}

double read_number(const ConfigValue& node, const std::string& key) {
  const ConfigValue& v = require(node, key);
  if (!v.is_number()) fail(v, "expected a number");
  return v.number;
}

double read_number(const ConfigValue& node, const std::string& key, double fallback) {
  return node.find(key) ? read_number(node, key) : fallback;
}

bool read_bool(const ConfigValue& node, const std::string& key, bool fallback) {
  const ConfigValue* v = node.find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(*v, "expected true or false");
  return v->boolean;
}

std::string read_string(const ConfigValue& node, const std::string& key, const std::string& fallback) {
  const ConfigValue* v = node.find(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(*v, "expected a string");
  return v->string;
}

Vec3 as_vec3(const ConfigValue& v) {
  if (!v.is_array() || v.elements.size() != 3) fail(v, "expected a vector3 [x, y, z]");
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!v.elements[i].is_number()) fail(v, "expected a vector3 [x, y, z]");
    out[i] = v.elements[i].number;
  }
  return out;
}

Quat as_quat(const ConfigValue& v) {
  if (!v.is_array() || v.elements.size() != 4) fail(v, "expected a quaternion [e0, e1, e2, e3]");
  double e[4];
  for (int i = 0; i < 4; ++i) {
    if (!v.elements[i].is_number()) fail(v, "expected a quaternion [e0, e1, e2, e3]");
    e[i] = v.elements[i].number;
  }
  Quat q(e[0], e[1], e[2], e[3]);
  const double n = q.norm();
  if (!(n > 1e-12) || !std::isfinite(n)) fail(v, "expected a non-zero quaternion");
  q.normalize();
  return q;
}

Vec3 read_vec3(const ConfigValue& node, const std::string& key) { return as_vec3(require(node, key)); }

Vec3 read_vec3(const ConfigValue& node, const std::string& key, const Vec3& fallback) {
  const ConfigValue* v = node.find(key);
  return v ? as_vec3(*v) : fallback;
}

Quat read_quat(const ConfigValue& node, const std::string& key, const Quat& fallback) {
  const ConfigValue* v = node.find(key);
  return v ? as_quat(*v) : fallback;
}

std::vector<std::pair<double, double>> read_table(const ConfigValue& node, const std::string& key) {
  const ConfigValue& v = require(node, key);
  if (!v.is_array()) fail(v, "expected a table [[x, y], ...]");
  std::vector<std::pair<double, double>> out;
  for (const ConfigValue& row : v.elements) {
    if (!row.is_array() || row.elements.size() != 2 || !row.elements[0].is_number() ||
        !row.elements[1].is_number())
      fail(row, "expected a pair [x, y]");
    out.emplace_back(row.elements[0].number, row.elements[1].number);
  }
  return out;
}

std::string find_data_file(const std::string& name, const std::vector<std::string>& folders, bool by_file_name_too) {
  namespace fs = std::filesystem;
  if (fs::path(name).is_absolute()) return fs::is_regular_file(name) ? name : std::string{};
  for (const std::string& d : folders)
    if (fs::is_regular_file(fs::path(d) / name)) return (fs::path(d) / name).string();
  if (by_file_name_too) {
    const fs::path base = fs::path(name).filename();
    for (const std::string& d : folders)
      if (fs::is_regular_file(fs::path(d) / base)) return (fs::path(d) / base).string();
  }
  return {};
}

}  // namespace motive
