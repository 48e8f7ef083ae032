// Motive's wording of JSON syntax errors.
//
// nlohmann-json finds that a document is malformed; this says what is wrong
// in the words Motive has always used ("expected ',' or '}' after the value
// of \"Mass\", got a string") and where the offending token starts.  It reads
// on from the last value the parser accepted, knowing what the grammar
// expects there, so it only ever reads a few tokens.  The grammar is RFC 8259
// with `//` and `/* */` comments (as Chrono's RapidJSON reader with
// kParseCommentsFlag accepts).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace motive::json_syntax {

// What may come at a point of the document.
enum class Expect {
  RootValue,         // the document's value
  KeyOrObjectEnd,    // just after '{'
  Colon,             // just after a key
  CommaOrObjectEnd,  // after a member's value
  ValueOrArrayEnd,   // just after '['
  CommaOrArrayEnd,   // after an element
  DocumentEnd,       // after the document's value
};

struct Problem {
  std::size_t offset;   // byte offset of the offending token
  std::string message;  // without the "JSON syntax error: " prefix
};

// The first problem in `text` from byte `offset` on, where `next` is
// expected.  `key` is the key just read (Colon) or the key of the object's
// last member (CommaOrObjectEnd).  nullopt when these rules find none (the
// document breaks a rule of nlohmann-json's that they do not state).
std::optional<Problem> find_problem(const std::string& text, std::size_t offset, Expect next,
                                    const std::string& key);

// Whether `text` holds exactly one valid JSON number (RFC 8259 section 6)
// that is finite and representable as a double ("1e-400" is not).
bool number_in_range(const char* begin, const char* end);

}  // namespace motive::json_syntax
