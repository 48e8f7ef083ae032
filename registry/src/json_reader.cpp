// JSON into the located ConfigValue tree: nlohmann-json's SAX parser
// (json::sax_parse with ignore_comments) builds the tree event by event; an
// input that counts the bytes the parser has read gives each value's offset,
// and a cursor that only moves forward turns offsets into line and column.
#include "motive/registry/config_reader.h"

#include "json_syntax.h"
#include "motive/plugin_api/source_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <memory>
#include <unordered_map>

namespace motive {

namespace {

using json = nlohmann::json;
using json_syntax::Expect;

// The document's bytes as nlohmann-json reads them, recording how far it has
// read (the parser reads each byte once, and one byte past a number).
class CountedChars {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountedChars(const char* p, const char** read_to) : p_(p), read_to_(read_to) {}
  reference operator*() const { return *p_; }
  CountedChars& operator++() {
    *read_to_ = ++p_;
    return *this;
  }
  CountedChars operator++(int) {
    CountedChars before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CountedChars& o) const { return p_ == o.p_; }
  bool operator!=(const CountedChars& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char** read_to_;
};

// Line and column (1-based; columns count characters, not UTF-8
// continuation bytes) of byte offsets asked in increasing order.
class LineCursor {
 public:
  explicit LineCursor(const std::string& s) : s_(s) {}
  std::pair<int, int> at(std::size_t offset) {
    if (offset < offset_) offset_ = 0, line_ = 1, column_ = 1;  // only error messages look back
    for (const std::size_t end = std::min(offset, s_.size()); offset_ < end; ++offset_) {
      const unsigned char c = static_cast<unsigned char>(s_[offset_]);
      if (c == '\n') {
        ++line_;
        column_ = 1;
      } else if ((c & 0xC0) != 0x80) {
        ++column_;
      }
    }
    return {line_, column_};
  }

 private:
  const std::string& s_;
  std::size_t offset_ = 0;
  int line_ = 1, column_ = 1;
};

// Thrown out of the builder when a limit is passed (the message is already
// in the diagnostics).
struct LimitPassed {};

class TreeBuilder {
 public:
  TreeBuilder(const std::string& text, const std::string& file, Diagnostics& d, const ReadLimits& limits)
      : s_(text), file_(new SourceFile(file)), diagnostics_(d), limits_(limits), cursor_(text) {}

  std::optional<ConfigValue> run() {
    const char* begin = s_.data();
    read_to_ = begin;
    bool ok = false;
    try {
      ok = json::sax_parse(CountedChars(begin, &read_to_), CountedChars(begin + s_.size(), &read_to_), this,
                           json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true);
    } catch (const LimitPassed&) {
      return std::nullopt;
    }
    if (!ok || !root_) return std::nullopt;
    return std::move(root_);
  }

  // nlohmann-json's SAX interface
  bool null() { return scalar(ConfigValue{}, read() - 4); }
  bool boolean(bool b) {
    ConfigValue v;
    v.kind = ConfigValue::Kind::Boolean;
    v.boolean = b;
    return scalar(std::move(v), read() - (b ? 4 : 5));
  }
  bool number_integer(json::number_integer_t x) { return number(static_cast<double>(x)); }
  bool number_unsigned(json::number_unsigned_t x) { return number(static_cast<double>(x)); }
  bool number_float(json::number_float_t x, const json::string_t&) { return number(x); }
  bool string(json::string_t& text) {
    ConfigValue v;
    v.kind = ConfigValue::Kind::String;
    v.mutable_string() = std::move(text);
    return scalar(std::move(v), string_start(read() - 1));
  }
  bool binary(json::binary_t&) { return false; }  // not produced by the JSON format
  bool start_object(std::size_t) { return open(ConfigValue::Kind::Object); }
  bool start_array(std::size_t) { return open(ConfigValue::Kind::Array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    const std::size_t at = string_start(read() - 1);
    f.key = intern(std::move(k));
    f.replaces = find_member(f, f.key);
    if (f.replaces != kNone)
      diagnostics_.warning(location(at, f.container, f.key),
                           "duplicate key \"" + file_->key(f.key) + "\"; the last one is used");
    resume_ = read();
    next_ = Expect::Colon;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    std::string key;
    if (!frames_.empty() && frames_.back().value.is_object()) {
      const Frame& f = frames_.back();
      key = next_ == Expect::Colon ? file_->key(f.key).str()
                                   : (f.size ? member_scratch_[f.first + f.size - 1].first.str() : "");
    }
    if (auto p = json_syntax::find_problem(s_, resume_, next_, key)) {
      diagnostics_.error(location(p->offset), "JSON syntax error: " + p->message);
    } else {
      // a rule only nlohmann-json states (a control character or invalid
      // UTF-8 in a string): its own words, at the byte it stopped at
      std::string what = e.what();
      if (const std::size_t dash = what.find(" - "); dash != std::string::npos) what = what.substr(dash + 3);
      diagnostics_.error(location(position ? position - 1 : 0), "JSON syntax error: " + what);
    }
    return false;
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // objects with more members than this find keys by a hash index
  static constexpr std::size_t kIndexFrom = 16;

  // A container being read.  Its children wait in scratch_ / member_scratch_
  // (shared by all frames, from `first` on) and move to a vector of exactly
  // their number when it closes: one allocation per container, no spare
  // capacity kept (large tables are most of a file's memory).
  struct Frame {
    ConfigValue value;
    std::size_t first = 0;      // its first child's index in the scratch
    std::size_t size = 0;       // children so far
    std::uint32_t container = 0;  // its entry in the file's path table
    std::uint32_t key = 0;        // the member being read (objects): its key's id
    std::size_t replaces = kNone;  // index (from first) of the member of the same key, or kNone
    std::unique_ptr<std::unordered_map<std::uint32_t, std::size_t>> index;  // by key id
  };

  std::size_t read() const { return static_cast<std::size_t>(read_to_ - s_.data()); }

  // The location of the value at `offset` whose parent container is
  // `parent` (kRoot: the root, or no value) and token `token` there.
  SourceLocation location(std::size_t offset, std::uint32_t parent = SourceFile::kRoot, std::uint32_t token = 0) {
    const auto [line, column] = cursor_.at(offset);
    return SourceLocation(file_.get(), line, column, parent, token);
  }

  // The id of a key: one entry per distinct key in the file's table
  std::uint32_t intern(std::string&& k) {
    const auto it = key_ids_.find(k);
    if (it != key_ids_.end()) return it->second;
    const std::uint32_t id = file_->add_key(ConfigKey(k));
    key_ids_.emplace(std::move(k), id);
    return id;
  }

  // The opening quote of the string whose closing quote is at `close`: the
  // first quote before it that no backslash escapes.
  std::size_t string_start(std::size_t close) const {
    std::size_t i = close;
    while (i > 0) {
      --i;
      if (s_[i] != '"') continue;
      std::size_t slashes = 0;
      while (i > slashes && s_[i - 1 - slashes] == '\\') ++slashes;
      if (slashes % 2 == 0) return i;
    }
    return 0;
  }

  bool number(double x) {
    // the parser has read the number and the byte after it, if there is one
    auto is_number_char = [](char c) {
      return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
    };
    std::size_t end = read();
    if (end < s_.size() || (end > 0 && !is_number_char(s_[end - 1]))) --end;
    std::size_t start = end;
    while (start > 0 && is_number_char(s_[start - 1])) --start;
    const char* b = s_.data() + start;
    const char* e = s_.data() + end;
    // an underflow to zero or a subnormal is out of range, as before
    if ((x == 0 || !std::isnormal(x)) && !json_syntax::number_in_range(b, e)) {
      diagnostics_.error(location(start), "JSON syntax error: number out of range");
      throw LimitPassed{};
    }
    ConfigValue v;
    v.kind = ConfigValue::Kind::Number;
    v.number = x;
    // written without fraction or exponent (integers beyond 64 bits too)
    v.integral = std::find_if(b, e, [](char c) { return c == '.' || c == 'e' || c == 'E'; }) == e;
    const bool ok = scalar(std::move(v), start);
    resume_ = end;
    return ok;
  }

  // Where the next value goes: its parent container and token there, and
  // the depth check.
  std::pair<std::uint32_t, std::uint32_t> place(std::size_t at) {
    if (frames_.empty()) return {SourceFile::kRoot, 0};
    if (static_cast<int>(frames_.size()) > limits_.max_depth) {
      diagnostics_.error(location(at),
                         "JSON syntax error: nesting deeper than " + std::to_string(limits_.max_depth));
      throw LimitPassed{};
    }
    const Frame& f = frames_.back();
    if (f.value.is_object()) return {f.container, f.key};
    return {f.container, static_cast<std::uint32_t>(f.size)};
  }

  bool scalar(ConfigValue v, std::size_t at) {
    const auto [parent, token] = place(at);
    v.where = location(at, parent, token);
    add(std::move(v));
    resume_ = read();
    return true;
  }

  bool open(ConfigValue::Kind kind) {
    const std::size_t at = read() - 1;
    Frame f;
    f.value.kind = kind;
    const auto [parent, token] = place(at);
    f.value.where = location(at, parent, token);
    f.container = file_->add_container(parent, token, kind == ConfigValue::Kind::Array);
    f.first = kind == ConfigValue::Kind::Object ? member_scratch_.size() : scratch_.size();
    frames_.push_back(std::move(f));
    resume_ = read();
    next_ = kind == ConfigValue::Kind::Object ? Expect::KeyOrObjectEnd : Expect::ValueOrArrayEnd;
    return true;
  }

  bool close() {
    Frame& f = frames_.back();
    ConfigValue v = std::move(f.value);
    if (v.is_array()) {
      const auto first = scratch_.begin() + static_cast<std::ptrdiff_t>(f.first);
      v.mutable_elements().assign(std::make_move_iterator(first), std::make_move_iterator(scratch_.end()));
      scratch_.erase(first, scratch_.end());
    } else {
      const auto first = member_scratch_.begin() + static_cast<std::ptrdiff_t>(f.first);
      v.mutable_members().assign(std::make_move_iterator(first), std::make_move_iterator(member_scratch_.end()));
      member_scratch_.erase(first, member_scratch_.end());
    }
    frames_.pop_back();
    add(std::move(v));
    resume_ = read();
    return true;
  }

  std::size_t find_member(const Frame& f, std::uint32_t key) const {
    if (f.index) {
      const auto it = f.index->find(key);
      return it == f.index->end() ? kNone : it->second;
    }
    const ConfigKey& k = file_->key(key);  // interned: the same key is the same text object
    for (std::size_t i = 0; i < f.size; ++i)
      if (member_scratch_[f.first + i].first.shares_text_with(k)) return i;
    return kNone;
  }

  void add(ConfigValue v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      next_ = Expect::DocumentEnd;
      return;
    }
    Frame& f = frames_.back();
    if (f.value.is_array()) {
      if (f.size >= limits_.max_array_values) {
        diagnostics_.error(f.value.where, "more than " + std::to_string(limits_.max_array_values) +
                                              " values in one array (the reader's limit on table and curve points)");
        throw LimitPassed{};
      }
      scratch_.push_back(std::move(v));
      ++f.size;
      next_ = Expect::CommaOrArrayEnd;
      return;
    }
    if (f.replaces != kNone) {
      member_scratch_[f.first + f.replaces].second = std::move(v);
    } else {
      member_scratch_.emplace_back(file_->key(f.key), std::move(v));
      ++f.size;
      if (f.index) {
        f.index->emplace(f.key, f.size - 1);
      } else if (f.size > kIndexFrom) {
        f.index = std::make_unique<std::unordered_map<std::uint32_t, std::size_t>>();
        for (std::size_t i = 0; i < f.size; ++i) f.index->emplace(key_id(member_scratch_[f.first + i].first), i);
      }
    }
    next_ = Expect::CommaOrObjectEnd;
  }

  std::uint32_t key_id(const ConfigKey& k) const { return key_ids_.at(k.str()); }

  const std::string& s_;
  SourceFileRef file_;
  std::unordered_map<std::string, std::uint32_t> key_ids_;
  Diagnostics& diagnostics_;
  const ReadLimits& limits_;
  LineCursor cursor_;
  const char* read_to_ = nullptr;
  std::vector<Frame> frames_;
  std::vector<ConfigValue> scratch_;
  std::vector<ConfigValue::Member> member_scratch_;
  std::optional<ConfigValue> root_;
  // where the last accepted token ends and what may follow it (for the
  // wording of a syntax error)
  std::size_t resume_ = 0;
  Expect next_ = Expect::RootValue;
};

}  // namespace

std::optional<ConfigValue> parse_json(const std::string& text, const std::string& file, Diagnostics& diagnostics,
                                      const ReadLimits& limits) {
  return TreeBuilder(text, file, diagnostics, limits).run();
}

}  // namespace motive
