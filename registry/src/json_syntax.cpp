#include "json_syntax.h"

#include <charconv>
#include <cmath>

namespace motive::json_syntax {

namespace {

struct Found {
  Problem problem;
};

class Reader {
 public:
  Reader(const std::string& s, std::size_t pos) : s_(s), pos_(pos) {}

  void run(Expect next, const std::string& key) {
    switch (next) {
      case Expect::RootValue:
        skip_space();
        value();
        break;
      case Expect::KeyOrObjectEnd:
        skip_space();
        if (at('}')) return;
        member_key();
        break;
      case Expect::Colon:
        colon_and_value(key);
        break;
      case Expect::CommaOrObjectEnd:
        skip_space();
        if (at(',')) {
          ++pos_;
          skip_space();
          if (at('}')) fail(pos_, "trailing ',' before '}'");
          member_key();
        } else if (!at('}')) {
          fail(pos_, "expected ',' or '}' after the value of \"" + key + "\", got " + token_here());
        }
        break;
      case Expect::ValueOrArrayEnd:
        skip_space();
        if (!at(']')) value();
        break;
      case Expect::CommaOrArrayEnd:
        skip_space();
        if (at(',')) {
          ++pos_;
          skip_space();
          if (at(']')) fail(pos_, "trailing ',' before ']'");
          value();
        } else if (!at(']')) {
          fail(pos_, "expected ',' or ']' in an array, got " + token_here());
        }
        break;
      case Expect::DocumentEnd:
        skip_space();
        if (pos_ < s_.size()) fail(pos_, "expected the end of the document, got " + token_here());
        break;
    }
  }

 private:
  [[noreturn]] void fail(std::size_t offset, std::string message) { throw Found{{offset, std::move(message)}}; }

  bool at(char c) const { return pos_ < s_.size() && s_[pos_] == c; }

  std::string token_here() const {
    if (pos_ >= s_.size()) return "the end of the file";
    const char c = s_[pos_];
    if (c == '"') return "a string";
    if (c == '\n') return "a new line";
    return "'" + std::string(1, c) + "'";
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
        if (end == std::string::npos) fail(pos_, "unterminated /* comment");
        pos_ = end + 2;
      } else {
        break;
      }
    }
  }

  void member_key() {
    if (!at('"')) fail(pos_, "expected a key in double quotes, got " + token_here());
    colon_and_value(string());
  }

  void colon_and_value(const std::string& key) {
    skip_space();
    if (!at(':')) fail(pos_, "expected ':' after the key \"" + key + "\", got " + token_here());
    ++pos_;
    skip_space();
    value();
  }

  // One value's first token; containers are the parser's to read.
  void value() {
    if (pos_ >= s_.size()) fail(pos_, "expected a value, got the end of the file");
    const char c = s_[pos_];
    if (c == '{' || c == '[') return;
    if (c == '"') {
      string();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      number();
    } else if (s_.compare(pos_, 4, "true") != 0 && s_.compare(pos_, 5, "false") != 0 &&
               s_.compare(pos_, 4, "null") != 0) {
      fail(pos_, "expected a value, got " + token_here());
    }
  }

  void number() {
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t d = pos_;
      while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
      return pos_ > d;
    };
    if (s_[pos_] == '-') ++pos_;
    if (!digits()) fail(pos_, "expected digits in a number, got " + token_here());
    if (at('.')) {
      ++pos_;
      if (!digits()) fail(pos_, "expected digits after '.', got " + token_here());
    }
    if (at('e') || at('E')) {
      ++pos_;
      if (at('+') || at('-')) ++pos_;
      if (!digits()) fail(pos_, "expected digits in an exponent, got " + token_here());
    }
    if (!number_in_range(s_.data() + start, s_.data() + pos_)) fail(start, "number out of range");
  }

  void hex4() {
    if (pos_ + 4 > s_.size()) fail(pos_, "expected 4 hex digits after \\u");
    for (int i = 0; i < 4; ++i) {
      const char c = s_[pos_++];
      if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F')))
        fail(pos_ - 1, "expected a hex digit after \\u");
    }
  }

  // The string's text, escapes left as written (only keys are quoted back).
  std::string string() {
    const std::size_t start = pos_;
    ++pos_;
    for (;;) {
      if (pos_ >= s_.size()) fail(start, "unterminated string");
      const char c = s_[pos_++];
      if (c == '"') return s_.substr(start + 1, pos_ - start - 2);
      if (c == '\n') fail(start, "unterminated string (new line inside)");
      if (c != '\\') continue;
      if (pos_ >= s_.size()) fail(start, "unterminated string");
      const char e = s_[pos_++];
      switch (e) {
        case '"': case '\\': case '/': case 'b': case 'f': case 'n': case 'r': case 't': break;
        case 'u': hex4(); break;
        default: fail(pos_ - 2, std::string("invalid escape \\") + e);
      }
    }
  }

  const std::string& s_;
  std::size_t pos_;
};

}  // namespace

std::optional<Problem> find_problem(const std::string& text, std::size_t offset, Expect next,
                                    const std::string& key) {
  try {
    Reader(text, offset).run(next, key);
  } catch (const Found& f) {
    return f.problem;
  }
  return std::nullopt;
}

bool number_in_range(const char* begin, const char* end) {
  double x = 0;
  const auto r = std::from_chars(begin, end, x);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(x);
}

}  // namespace motive::json_syntax
