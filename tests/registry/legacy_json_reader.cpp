// Motive's former recursive-descent JSON reader, kept only for the test that
// compares it with the nlohmann-json reader over Chrono's corpus
// (test_json_reader_equivalence.cpp).  Not part of any library.
#include "motive/registry/config_reader.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <memory>
#include <sstream>

namespace motive {

namespace {

constexpr int kMaxDepth = 200;

struct SyntaxError {
  std::size_t offset;
  std::string message;
};

class JsonParser {
 public:
  JsonParser(const std::string& text, std::shared_ptr<const std::string> file, Diagnostics& d)
      : s_(text), file_(std::move(file)), diagnostics_(d) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < s_.size(); ++i)
      if (s_[i] == '\n') line_starts_.push_back(i + 1);
    // a UTF-8 byte order mark is not part of the document
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
  }

  std::optional<ConfigValue> run() {
    try {
      skip_space();
      ConfigValue root = value("", 0);
      skip_space();
      if (pos_ < s_.size()) throw SyntaxError{pos_, "expected the end of the document, got " + token_here()};
      return root;
    } catch (const SyntaxError& e) {
      diagnostics_.error(location(e.offset, ""), "JSON syntax error: " + e.message);
      return std::nullopt;
    }
  }

 private:
  SourceLocation location(std::size_t offset, const std::string& pointer) const {
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());
    const std::size_t start = line_starts_[line - 1];
    // columns count characters, not UTF-8 continuation bytes
    int column = 1;
    for (std::size_t i = start; i < offset && i < s_.size(); ++i)
      if ((static_cast<unsigned char>(s_[i]) & 0xC0) != 0x80) ++column;
    return {file_, static_cast<int>(line), column, pointer};
  }

  std::string token_here() const {
    if (pos_ >= s_.size()) return "the end of the file";
    const char c = s_[pos_];
    if (c == '"') return "a string";
    if (c == '\n') return "a new line";
    std::string t(1, c);
    return "'" + t + "'";
  }

  void skip_space() {
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/') {
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
      } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '*') {
        const std::size_t end = s_.find("*/", pos_ + 2);
        if (end == std::string::npos) throw SyntaxError{pos_, "unterminated /* comment"};
        pos_ = end + 2;
      } else {
        break;
      }
    }
  }

  void expect(char c, const std::string& what) {
    if (pos_ >= s_.size() || s_[pos_] != c)
      throw SyntaxError{pos_, "expected " + what + ", got " + token_here()};
    ++pos_;
  }

  ConfigValue value(const std::string& pointer, int depth) {
    if (depth > kMaxDepth) throw SyntaxError{pos_, "nesting deeper than 200"};
    if (pos_ >= s_.size()) throw SyntaxError{pos_, "expected a value, got the end of the file"};
    ConfigValue v;
    v.where = location(pos_, pointer);
    const char c = s_[pos_];
    if (c == '{') {
      object(v, pointer, depth);
    } else if (c == '[') {
      array(v, pointer, depth);
    } else if (c == '"') {
      v.kind = ConfigValue::Kind::String;
      v.string = string();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      number(v);
    } else if (s_.compare(pos_, 4, "true") == 0) {
      v.kind = ConfigValue::Kind::Boolean;
      v.boolean = true;
      pos_ += 4;
    } else if (s_.compare(pos_, 5, "false") == 0) {
      v.kind = ConfigValue::Kind::Boolean;
      pos_ += 5;
    } else if (s_.compare(pos_, 4, "null") == 0) {
      pos_ += 4;
    } else {
      throw SyntaxError{pos_, "expected a value, got " + token_here()};
    }
    return v;
  }

  void object(ConfigValue& v, const std::string& pointer, int depth) {
    v.kind = ConfigValue::Kind::Object;
    ++pos_;
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == '}') {
      ++pos_;
      return;
    }
    for (;;) {
      skip_space();
      if (pos_ >= s_.size() || s_[pos_] != '"')
        throw SyntaxError{pos_, "expected a key in double quotes, got " + token_here()};
      const std::size_t key_offset = pos_;
      std::string key = string();
      skip_space();
      expect(':', "':' after the key \"" + key + "\"");
      skip_space();
      const std::string child_pointer = pointer + "/" + json_pointer_token(key);
      if (v.find(key))
        diagnostics_.warning(location(key_offset, child_pointer),
                             "duplicate key \"" + key + "\"; the last one is used");
      ConfigValue child = value(child_pointer, depth + 1);
      auto same = std::find_if(v.members.begin(), v.members.end(),
                               [&](const ConfigValue::Member& m) { return m.first == key; });
      if (same != v.members.end())
        same->second = std::move(child);
      else
        v.members.emplace_back(std::move(key), std::move(child));
      skip_space();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        skip_space();
        if (pos_ < s_.size() && s_[pos_] == '}') throw SyntaxError{pos_, "trailing ',' before '}'"};
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == '}') {
        ++pos_;
        return;
      }
      throw SyntaxError{pos_, "expected ',' or '}' after the value of \"" + v.members.back().first +
                                  "\", got " + token_here()};
    }
  }

  void array(ConfigValue& v, const std::string& pointer, int depth) {
    v.kind = ConfigValue::Kind::Array;
    ++pos_;
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == ']') {
      ++pos_;
      return;
    }
    for (;;) {
      skip_space();
      v.elements.push_back(value(pointer + "/" + std::to_string(v.elements.size()), depth + 1));
      skip_space();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        skip_space();
        if (pos_ < s_.size() && s_[pos_] == ']') throw SyntaxError{pos_, "trailing ',' before ']'"};
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == ']') {
        ++pos_;
        return;
      }
      throw SyntaxError{pos_, "expected ',' or ']' in an array, got " + token_here()};
    }
  }

  void number(ConfigValue& v) {
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t d = pos_;
      while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
      return pos_ > d;
    };
    if (s_[pos_] == '-') ++pos_;
    if (!digits()) throw SyntaxError{pos_, "expected digits in a number, got " + token_here()};
    bool integral = true;
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      integral = false;
      if (!digits()) throw SyntaxError{pos_, "expected digits after '.', got " + token_here()};
    }
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      integral = false;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (!digits()) throw SyntaxError{pos_, "expected digits in an exponent, got " + token_here()};
    }
    double x = 0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + pos_, x);
    if (r.ec != std::errc()) throw SyntaxError{start, "number out of range"};
    v.kind = ConfigValue::Kind::Number;
    v.number = x;
    v.integral = integral;
  }

  static void put_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  unsigned hex4() {
    if (pos_ + 4 > s_.size()) throw SyntaxError{pos_, "expected 4 hex digits after \\u"};
    unsigned cp = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = s_[pos_++];
      cp <<= 4;
      if (c >= '0' && c <= '9') cp |= c - '0';
      else if (c >= 'a' && c <= 'f') cp |= c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') cp |= c - 'A' + 10;
      else throw SyntaxError{pos_ - 1, "expected a hex digit after \\u"};
    }
    return cp;
  }

  std::string string() {
    const std::size_t start = pos_;
    ++pos_;
    std::string out;
    for (;;) {
      if (pos_ >= s_.size()) throw SyntaxError{start, "unterminated string"};
      const char c = s_[pos_++];
      if (c == '"') return out;
      if (c == '\n') throw SyntaxError{start, "unterminated string (new line inside)"};
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= s_.size()) throw SyntaxError{start, "unterminated string"};
      const char e = s_[pos_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00 && s_.compare(pos_, 2, "\\u") == 0) {
            pos_ += 2;
            const unsigned lo = hex4();
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          put_utf8(out, cp);
          break;
        }
        default: throw SyntaxError{pos_ - 2, std::string("invalid escape \\") + e};
      }
    }
  }

  const std::string& s_;
  std::shared_ptr<const std::string> file_;
  Diagnostics& diagnostics_;
  std::vector<std::size_t> line_starts_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<ConfigValue> parse_json_legacy(const std::string& text, const std::string& file,
                                             Diagnostics& diagnostics) {
  return JsonParser(text, std::make_shared<const std::string>(file), diagnostics).run();
}

}  // namespace motive
