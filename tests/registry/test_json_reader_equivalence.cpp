// The nlohmann-json reader against Motive's former recursive-descent reader
// (legacy_json_reader.cpp): over every JSON file of Chrono's vehicle data and
// over a set of malformed documents, the same tree, the same positions and
// pointers, the same messages.  The former reader is the reference: it is
// what the messages and positions pinned elsewhere were written against.
#include "motive/registry/config_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace motive {

std::optional<ConfigValue> parse_json_legacy(const std::string& text, const std::string& file,
                                             Diagnostics& diagnostics);

namespace {

// The first difference between two trees, or "".
std::string difference(const ConfigValue& a, const ConfigValue& b) {
  const std::string at = a.where.to_string() + " vs " + b.where.to_string();
  if (a.kind != b.kind) return at + ": kind";
  if (a.where.line != b.where.line || a.where.column != b.where.column || a.where.pointer != b.where.pointer ||
      a.where.file_name() != b.where.file_name())
    return at + ": location";
  if (a.boolean != b.boolean || a.string != b.string || a.integral != b.integral) return at + ": value";
  if (!(a.number == b.number) && !(std::isnan(a.number) && std::isnan(b.number))) return at + ": number";
  if (a.elements.size() != b.elements.size() || a.members.size() != b.members.size()) return at + ": size";
  for (std::size_t i = 0; i < a.elements.size(); ++i)
    if (auto d = difference(a.elements[i], b.elements[i]); !d.empty()) return d;
  for (std::size_t i = 0; i < a.members.size(); ++i) {
    if (a.members[i].first != b.members[i].first) return at + ": key " + a.members[i].first;
    if (auto d = difference(a.members[i].second, b.members[i].second); !d.empty()) return d;
  }
  return "";
}

void expect_same(const std::string& text, const std::string& name) {
  Diagnostics old_d, new_d;
  const auto old_v = parse_json_legacy(text, name, old_d);
  const auto new_v = parse_json(text, name, new_d);
  EXPECT_EQ(new_d.to_string(), old_d.to_string()) << name;
  ASSERT_EQ(bool(new_v), bool(old_v)) << name << "\n" << new_d.to_string();
  if (old_v) {
    EXPECT_EQ(difference(*new_v, *old_v), "") << name;
  }
}

TEST(JsonReaderEquivalence, EveryCorpusFileGivesTheSameTreeAndMessages) {
  fs::path root = fs::path(MOTIVE_SOURCE_DIR) / ".." / "shared" / "chrono-vehicle-data";
  if (!fs::is_directory(root)) GTEST_SKIP() << "no Chrono vehicle data at " << root;
  int files = 0, malformed = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string name = e.path().lexically_relative(root).generic_string();
    Diagnostics d;
    if (!parse_json_legacy(text.str(), name, d)) ++malformed;
    expect_same(text.str(), name);
    ++files;
  }
  EXPECT_EQ(files, 526);
  EXPECT_EQ(malformed, 4);
}

TEST(JsonReaderEquivalence, MalformedDocumentsGiveTheSameMessages) {
  const std::vector<std::string> docs = {
      "", "   ", "// only a comment\n", "{", "[", "}", "]", "{\"a\"}", "{\"a\" 1}", "{\"a\": }", "{\"a\": 1,}",
      "[1,]", "[1 2]", "{\"a\": 1 \"b\": 2}", "{1: 2}", "{,}", "[,]", "{\"a\": [1, 2]} }", "[1] x",
      "{\"a\": tru}", "{\"a\": nul}", "{\"a\": -}", "{\"a\": 1.}", "{\"a\": 1e}", "{\"a\": 1e+}",
      "{\"a\": .5}", "{\"a\": +1}", "[1e400]", "[-1e400]", "[1e-400]", "[\"abc", "[\"ab\nc\"]", "[\"a\\x\"]",
      "[\"\\u12\"]", "[\"\\u12g4\"]", "{\"a\": 1 /* open", "{\"a\": 1 / 2}", "/* x */ [1, /* y */ 2] // z",
      "\xEF\xBB\xBF{\"a\": 1}", "\xEF\xBB\xBF{\"a\": x}", "{\"é\": [1, \"ü\", x]}", "{\"a\": {\"b\": [1, {\"c\": }]}}",
      "{\"a\":\n  [1,\n   2,\n   ]\n}", "{\"k\\\"q\": 1, \"k\\\"q\": 2}", "{\"a\": 1, \"a\": 2, \"b\" 3}",
      "[true, false, null, 0, -0, 1.5e3, 12345678901234567890123]", "{\"a\": \"\\ud83d\\ude00\"}",
      std::string(201, '[') + std::string(201, ']'), std::string(202, '[') + std::string(202, ']'),
      std::string(201, '[') + "1" + std::string(201, ']'),
  };
  for (std::size_t i = 0; i < docs.size(); ++i) {
    SCOPED_TRACE(docs[i].substr(0, 60));
    expect_same(docs[i], "doc" + std::to_string(i) + ".json");
  }
}

// The one deliberate difference: a leading zero, which RFC 8259 (section 6)
// and Chrono's RapidJSON reject and the former reader read as 1.
TEST(JsonReaderEquivalence, LeadingZeroIsNowAnError) {
  Diagnostics d;
  EXPECT_FALSE(parse_json("[01]", "z.json", d));
  EXPECT_EQ(d.to_string(), "z.json:1:3: JSON syntax error: expected ',' or ']' in an array, got '1'\n");
}

}  // namespace
}  // namespace motive
