#include "motive/plugin_api/config.h"

#include "motive/plugin_api/source_file.h"

#include <cmath>
#include <filesystem>
#include <cstdio>
#include <sstream>

namespace motive {

// --- the path table ---

std::string SourceFile::pointer(std::uint32_t parent, std::uint32_t token) const {
  if (parent == kRoot) return {};
  if (parent == kExplicit) return pointers_[token];
  // the tokens from the value up to the root, then written root first, each
  // escaped as RFC 6901 section 3 says ("~" as "~0", "/" as "~1")
  std::vector<std::pair<std::uint32_t, std::uint32_t>> steps;  // (parent, token)
  for (std::uint32_t p = parent, t = token; p != kRoot; t = containers_[p].token, p = containers_[p].parent)
    steps.emplace_back(p, t);
  std::string out;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    out += '/';
    if (containers_[it->first].is_array) {
      out += std::to_string(it->second);
      continue;
    }
    for (char c : keys_[it->second].str()) {
      if (c == '~') out += "~0";
      else if (c == '/') out += "~1";
      else out += c;
    }
  }
  return out;
}

void SourceFile::release() const {
  if (refs_.fetch_sub(1, std::memory_order_acq_rel) == 1) delete this;
}

// --- locations ---

SourceLocation::SourceLocation(std::shared_ptr<const std::string> file, int line_, int column_, std::string pointer)
    : line(line_), column(column_) {
  if (!file && pointer.empty()) return;
  auto* f = new SourceFile(file ? *file : std::string(), file != nullptr);
  f->add_ref();
  file_ = f;
  if (!pointer.empty()) {
    parent_ = SourceFile::kExplicit;
    token_ = f->add_pointer(std::move(pointer));
  }
}

SourceLocation::SourceLocation(SourceFile* file, int line_, int column_, std::uint32_t parent, std::uint32_t token)
    : line(line_), column(column_), file_(file), parent_(parent), token_(token) {
  if (file_) file_->add_ref();
}

SourceLocation::SourceLocation(const SourceLocation& o)
    : line(o.line), column(o.column), file_(o.file_), parent_(o.parent_), token_(o.token_) {
  if (file_) file_->add_ref();
}

SourceLocation::SourceLocation(SourceLocation&& o) noexcept
    : line(o.line), column(o.column), file_(o.file_), parent_(o.parent_), token_(o.token_) {
  o.file_ = nullptr;
  o.parent_ = SourceFile::kRoot;
}

SourceLocation& SourceLocation::operator=(const SourceLocation& o) {
  if (this == &o) return *this;
  if (o.file_) o.file_->add_ref();
  if (file_) file_->release();
  line = o.line;
  column = o.column;
  file_ = o.file_;
  parent_ = o.parent_;
  token_ = o.token_;
  return *this;
}

SourceLocation& SourceLocation::operator=(SourceLocation&& o) noexcept {
  if (this == &o) return *this;
  if (file_) file_->release();
  line = o.line;
  column = o.column;
  file_ = o.file_;
  parent_ = o.parent_;
  token_ = o.token_;
  o.file_ = nullptr;
  o.parent_ = SourceFile::kRoot;
  return *this;
}

SourceLocation::~SourceLocation() {
  if (file_) file_->release();
}

bool SourceLocation::has_file() const { return file_ && file_->named(); }

bool SourceLocation::has_pointer() const { return file_ && file_->has_pointer(parent_, token_); }

std::string SourceLocation::pointer() const { return file_ ? file_->pointer(parent_, token_) : std::string(); }

void SourceLocation::set_pointer(std::string pointer) {
  // a file of its own, holding the text (rare: overrides, values made by hand)
  auto* f = file_ ? new SourceFile(file_->name(), file_->named()) : new SourceFile(std::string(), false);
  f->add_ref();
  const std::uint32_t token = f->add_pointer(std::move(pointer));
  if (file_) file_->release();
  file_ = f;
  parent_ = SourceFile::kExplicit;
  token_ = token;
}

// --- keys ---

ConfigKey::Node* ConfigKey::empty_node() {
  static Node* node = new Node{};  // never freed: its count never falls to zero
  return node;
}

void ConfigKey::release() noexcept {
  if (node_->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) delete node_;
}

ConfigKey::ConfigKey() : node_(empty_node()) { node_->refs.fetch_add(1, std::memory_order_relaxed); }

ConfigKey::ConfigKey(std::string text) : node_(new Node{}) { node_->text = std::move(text); }

ConfigKey::ConfigKey(ConfigKey&& o) noexcept : node_(o.node_) {
  o.node_ = empty_node();
  o.node_->refs.fetch_add(1, std::memory_order_relaxed);
}

ConfigKey& ConfigKey::operator=(const ConfigKey& o) noexcept {
  o.node_->refs.fetch_add(1, std::memory_order_relaxed);
  release();
  node_ = o.node_;
  return *this;
}

ConfigKey& ConfigKey::operator=(ConfigKey&& o) noexcept {
  if (this != &o) std::swap(node_, o.node_);
  return *this;
}

ConfigKey::~ConfigKey() { release(); }

// --- values ---

ConfigValue::ConfigValue() = default;

ConfigValue::~ConfigValue() { drop(); }

ConfigValue::ConfigValue(const ConfigValue& o)
    : where(o.where), number(o.number), kind(o.kind), boolean(o.boolean), integral(o.integral) {
  copy(o);
}

ConfigValue::ConfigValue(ConfigValue&& o) noexcept
    : where(std::move(o.where)), number(o.number), kind(o.kind), boolean(o.boolean), integral(o.integral) {
  take(std::move(o));
}

ConfigValue& ConfigValue::operator=(const ConfigValue& o) {
  if (this == &o) return *this;
  ConfigValue c(o);  // o may be inside this value's payload
  return *this = std::move(c);
}

ConfigValue& ConfigValue::operator=(ConfigValue&& o) noexcept {
  if (this == &o) return *this;
  ConfigValue moved(std::move(o));  // o may be inside this value's payload
  drop();
  where = std::move(moved.where);
  number = moved.number;
  kind = moved.kind;
  boolean = moved.boolean;
  integral = moved.integral;
  take(std::move(moved));
  return *this;
}

void ConfigValue::drop() {
  switch (held_) {
    case Held::Nothing: break;
    case Held::String: payload_.string.~basic_string(); break;
    case Held::Elements: payload_.elements.~vector(); break;
    case Held::Members: payload_.members.~vector(); break;
  }
  held_ = Held::Nothing;
}

// this holds nothing; o's payload moves here and o holds nothing
void ConfigValue::take(ConfigValue&& o) noexcept {
  switch (o.held_) {
    case Held::Nothing: break;
    case Held::String: new (&payload_.string) std::string(std::move(o.payload_.string)); break;
    case Held::Elements: new (&payload_.elements) std::vector<ConfigValue>(std::move(o.payload_.elements)); break;
    case Held::Members: new (&payload_.members) std::vector<Member>(std::move(o.payload_.members)); break;
  }
  held_ = o.held_;
  o.drop();
}

// this holds nothing
void ConfigValue::copy(const ConfigValue& o) {
  switch (o.held_) {
    case Held::Nothing: break;
    case Held::String: new (&payload_.string) std::string(o.payload_.string); break;
    case Held::Elements: new (&payload_.elements) std::vector<ConfigValue>(o.payload_.elements); break;
    case Held::Members: new (&payload_.members) std::vector<Member>(o.payload_.members); break;
  }
  held_ = o.held_;
}

std::string& ConfigValue::mutable_string() {
  if (held_ != Held::String) {
    drop();
    new (&payload_.string) std::string();
    held_ = Held::String;
  }
  return payload_.string;
}

std::vector<ConfigValue>& ConfigValue::mutable_elements() {
  if (held_ != Held::Elements) {
    drop();
    new (&payload_.elements) std::vector<ConfigValue>();
    held_ = Held::Elements;
  }
  return payload_.elements;
}

std::vector<ConfigValue::Member>& ConfigValue::mutable_members() {
  if (held_ != Held::Members) {
    drop();
    new (&payload_.members) std::vector<Member>();
    held_ = Held::Members;
  }
  return payload_.members;
}

const std::string& ConfigValue::no_string() {
  static const std::string none;
  return none;
}

const std::vector<ConfigValue>& ConfigValue::no_elements() {
  static const std::vector<ConfigValue> none;
  return none;
}

const std::vector<ConfigValue::Member>& ConfigValue::no_members() {
  static const std::vector<Member> none;
  return none;
}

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
    case ConfigValue::Kind::String: out += '"' + v.string() + '"'; break;
    case ConfigValue::Kind::Array:
      out += '[';
      for (std::size_t i = 0; i < v.elements().size(); ++i) {
        if (i) out += ", ";
        append_json(v.elements()[i], out, max_chars);
        if (out.size() > max_chars) break;
      }
      out += ']';
      break;
    case ConfigValue::Kind::Object:
      out += '{';
      for (std::size_t i = 0; i < v.members().size(); ++i) {
        if (i) out += ", ";
        out += '"' + v.members()[i].first.str() + "\": ";
        append_json(v.members()[i].second, out, max_chars);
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

const std::string& SourceLocation::file_name() const { return file_ && file_->named() ? file_->name() : kNoFile; }

std::string SourceLocation::to_string() const {
  std::string s = file_name();
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
    s += ':';
    s += std::to_string(column);
  }
  if (has_pointer()) {
    if (!s.empty()) s += ' ';
    s += pointer();
  }
  return s;
}

const ConfigValue* ConfigValue::find(const std::string& key) const {
  if (kind != Kind::Object) return nullptr;
  for (const auto& m : members())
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
  return v->string();
}

Vec3 as_vec3(const ConfigValue& v) {
  if (!v.is_array() || v.elements().size() != 3) fail(v, "expected a vector3 [x, y, z]");
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!v.elements()[i].is_number()) fail(v, "expected a vector3 [x, y, z]");
    out[i] = v.elements()[i].number;
  }
  return out;
}

Quat as_quat(const ConfigValue& v) {
  if (!v.is_array() || v.elements().size() != 4) fail(v, "expected a quaternion [e0, e1, e2, e3]");
  double e[4];
  for (int i = 0; i < 4; ++i) {
    if (!v.elements()[i].is_number()) fail(v, "expected a quaternion [e0, e1, e2, e3]");
    e[i] = v.elements()[i].number;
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
  for (const ConfigValue& row : v.elements()) {
    if (!row.is_array() || row.elements().size() != 2 || !row.elements()[0].is_number() ||
        !row.elements()[1].is_number())
      fail(row, "expected a pair [x, y]");
    out.emplace_back(row.elements()[0].number, row.elements()[1].number);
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
