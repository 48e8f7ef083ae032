// What the located value tree costs (issue 17: a 20 MB config of ordinary
// content read with peak memory under 10 times the file's size), and the
// JSON pointers it builds on demand instead of storing, checked against an
// independent walk and against RFC 6901's own evaluation of each pointer.
#include "support/chrono_data.h"
#include "motive/registry/config_reader.h"

#include <gtest/gtest.h>

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>

// --- an allocation counter for this test program: the heap's bytes in use
// (each block's usable size plus glibc's 8-byte chunk header), and their peak

namespace {
std::atomic<long long> g_live{0};
std::atomic<long long> g_peak{0};

void* counted_new(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  const long long now = g_live += static_cast<long long>(malloc_usable_size(p) + 8);
  long long peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
  return p;
}

void counted_delete(void* p) noexcept {
  if (!p) return;
  g_live -= static_cast<long long>(malloc_usable_size(p) + 8);
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }

namespace motive {
namespace {

// One suspension-like object as Chrono's files write them: names, vectors,
// numbers, a short curve.  36 values: the object, 2 strings, and
// Spindle 1 + 1 + 4 + 4 + 1, Upper Control Arm 1 + 1 + 4 + 4, Spring 1 + 1 +
// (1 + 3 x 3).
constexpr long kValuesPerCopy = 36;
std::string ordinary_copy(long i) {
  return "    {\"Name\": \"Front suspension copy " + std::to_string(i) + R"(", "Template": "DoubleWishbone",
     "Spindle": {"Mass": 14.705, "COM": [-0.040, 0.910, -0.026], "Inertia": [0.04, 0.04, 0.04], "Radius": 0.15},
     "Upper Control Arm": {"Mass": 5.0, "Location Chassis Front": [0.033, 0.546, 0.126],
                           "Location Chassis Back": [-0.187, 0.581, 0.134]},
     "Spring": {"Free Length": 0.339, "Curve Data": [[-0.2, -36000], [0.0, 0.0], [0.2, 36000]]}})";
}

std::size_t count_values(const ConfigValue& v) {
  std::size_t n = 1;
  for (const ConfigValue& e : v.elements()) n += count_values(e);
  for (const auto& m : v.members()) n += count_values(m.second);
  return n;
}

// The whole read's peak heap (the text, held through the read as
// read_config_file holds it, plus the tree and the reader's scratch) against
// the text's size.  The target is 10 x in resident memory; the bound of 9 x
// leaves a tenth for what the heap's bytes miss of the resident pages
// (allocator arenas, fragmentation).  This content has more, shorter
// containers than bench_config_reader's (12 of 36 values): 8.1 x here (6.8 x
// kept after the read), where the bench's content measures 6.8 x resident.
// Before issue 17 (this counter and content against c0046dc's libraries):
// 21.9 x, 274 bytes a value (160 for the value, its pointer as a heap
// string of 40-60 characters, a 32-byte string per key); 20.3 x kept.
TEST(ConfigMemory, OrdinaryContentPeaksUnderNineTimesTheText) {
  constexpr long kCopies = 10000;
  std::string text = "{\"Name\": \"many copies\", \"Copies\": [\n";
  for (long i = 0; i < kCopies; ++i) text += (i ? ",\n" : "") + ordinary_copy(i);
  text += "\n]}\n";
  const double size = static_cast<double>(text.size());

  std::optional<ConfigValue> root;
  Diagnostics d;
  const long long before = g_live.load();
  g_peak = before;
  root = parse_json(text, "ordinary.json", d);
  const long long peak = g_peak.load() - before;
  ASSERT_TRUE(root) << d.to_string();
  const std::size_t values = count_values(*root);
  ASSERT_EQ(values, static_cast<std::size_t>(3 + kValuesPerCopy * kCopies));  // the root, "Name", "Copies", the copies

  const double ratio = (size + static_cast<double>(peak)) / size;
  std::cout << "text " << size / values << " bytes per value; peak heap of the read " << ratio
            << " x the text, " << (size + static_cast<double>(peak)) / values << " bytes per value\n";
  EXPECT_LT(ratio, 9.0);
  // what stays: the tree alone, without the text and the scratch
  const long long kept = g_live.load() - before;
  EXPECT_LT(static_cast<double>(kept) / size, 7.5);
}

// RFC 6901, section 3: "~" is written "~0" and "/" is written "~1".
std::string escaped(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

// RFC 6901, section 4: evaluate `pointer` from the root, each token's "~1"
// read as "/" and then "~0" as "~"; an array token is a decimal index.
const ConfigValue* evaluate(const ConfigValue& root, const std::string& pointer) {
  const ConfigValue* v = &root;
  std::size_t at = 0;
  while (at < pointer.size()) {
    if (pointer[at] != '/') return nullptr;
    const std::size_t end = std::min(pointer.find('/', at + 1), pointer.size());
    std::string token;  // one pass: the same as "~1" first, then "~0"
    for (std::size_t i = at + 1; i < end; ++i) {
      if (pointer[i] == '~' && i + 1 < end && (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
        token += pointer[++i] == '1' ? '/' : '~';
      } else {
        token += pointer[i];
      }
    }
    if (v->is_array()) {
      const std::size_t i = std::stoul(token);
      if (i >= v->elements().size()) return nullptr;
      v = &v->elements()[i];
    } else {
      v = v->find(token);
      if (!v) return nullptr;
    }
    at = end;
  }
  return v;
}

// Every value's pointer equals the one a walk from the root builds, and
// names that very value.  Returns the number of values checked; counts the
// keys holding "/" or "~" in `escapes`.
std::size_t expect_pointers(const ConfigValue& root, const ConfigValue& v, const std::string& expected,
                            std::size_t* escapes = nullptr) {
  EXPECT_EQ(v.where.pointer(), expected);
  EXPECT_EQ(evaluate(root, v.where.pointer()), &v) << v.where.pointer();
  std::size_t n = 1;
  for (std::size_t i = 0; i < v.elements().size(); ++i)
    n += expect_pointers(root, v.elements()[i], expected + "/" + std::to_string(i), escapes);
  for (const auto& [key, child] : v.members()) {
    if (escapes && key.str().find_first_of("/~") != std::string::npos) ++*escapes;
    n += expect_pointers(root, child, expected + "/" + escaped(key), escapes);
  }
  return n;
}

TEST(ConfigMemory, PointersOfKeysWithSlashAndTildeAndNestedArrays) {
  const std::string json = R"({"a/b": {"m~n": [0, {"x": 1, "~/": [[2]]}]}, "": {"": 3}, "~01": 4})";
  Diagnostics d;
  const auto root = parse_json(json, "k.json", d);
  ASSERT_TRUE(root) << d.to_string();
  EXPECT_EQ(expect_pointers(*root, *root, ""), 12u);
  // by hand, RFC 6901's own examples of escaping
  const ConfigValue& deep = root->find("a/b")->find("m~n")->elements()[1].find("~/")->elements()[0].elements()[0];
  EXPECT_EQ(deep.where.pointer(), "/a~1b/m~0n/1/~0~1/0/0");
  EXPECT_EQ(root->find("")->find("")->where.pointer(), "//");
  EXPECT_EQ(root->find("~01")->where.pointer(), "/~001");
  EXPECT_EQ(deep.where.to_string(), "k.json:1:38 /a~1b/m~0n/1/~0~1/0/0");

  const std::string yaml = "a/b:\n  m~n: [0, {x: 1, \"~/\": [[2]]}]\n\"\": {\"\": 3}\n\"~01\": 4\n";
  const auto from_yaml = parse_yaml(yaml, "k.yaml", d);
  ASSERT_TRUE(from_yaml) << d.to_string();
  EXPECT_EQ(expect_pointers(*from_yaml, *from_yaml, ""), 12u);
}

// Chrono's own files: all of the HMMWV's, and three whose keys hold "/"
// (units such as [N/m]).
TEST(ConfigMemory, PointersOfEveryValueOfCorpusFiles) {
  const std::filesystem::path corpus = motive_test::chrono_data_dir();
  if (!std::filesystem::is_directory(corpus)) GTEST_SKIP() << "no Chrono vehicle data at " << corpus;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(corpus / "hmmwv"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  for (const char* f : {"VW_microbus/json/van_Pac02Tire.json", "VW_microbus/json/van_TMsimpleTireFull.json",
                        "VW_microbus/json/van_TMeasyTireFull.json"})
    files.push_back(corpus / f);
  std::sort(files.begin(), files.end());
  std::size_t values = 0, escapes = 0;
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    Diagnostics d;
    const auto root = read_config_file(f, f.filename().string(), d);
    ASSERT_TRUE(root) << d.to_string();
    values += expect_pointers(*root, *root, "", &escapes);
  }
  EXPECT_GT(files.size(), 50u);
  EXPECT_GT(values, 3000u);
  EXPECT_GE(escapes, 5u);  // keys holding "/" ([N/m], dFx/dsx), written "~1"
}

// Locations made by hand keep their pointer text; set_pointer replaces a
// reader's pointer (the --set overrides), leaving file, line and column.
TEST(ConfigMemory, LocationsMadeByHandAndReplacedPointers) {
  const SourceLocation by_hand(std::make_shared<const std::string>("f.json"), 3, 4, "/x~1y");
  EXPECT_EQ(by_hand.to_string(), "f.json:3:4 /x~1y");
  EXPECT_EQ(SourceLocation(nullptr, 0, 0, "/p").to_string(), "/p");
  EXPECT_FALSE(SourceLocation(nullptr, 0, 0, "/p").has_file());
  EXPECT_EQ(SourceLocation(std::make_shared<const std::string>("g.json"), 0, 0).to_string(), "g.json");
  EXPECT_EQ(SourceLocation().to_string(), "");

  Diagnostics d;
  auto root = parse_json("{\"a\": [1, 2]}", "h.json", d);
  ASSERT_TRUE(root);
  ConfigValue second = root->find("a")->elements()[1];
  EXPECT_EQ(second.where.to_string(), "h.json:1:11 /a/1");
  std::string moved = "/b";
  moved += second.where.pointer();
  second.where.set_pointer(moved);
  EXPECT_EQ(second.where.to_string(), "h.json:1:11 /b/a/1");
  root.reset();  // the file's table goes; the copy keeps what it needs
  EXPECT_EQ(second.where.to_string(), "h.json:1:11 /b/a/1");
}

// The payload lives in shared storage: assigning a value its own child, a
// copy or a move, takes the child out before the payload it sits in goes.
TEST(ConfigMemory, AssigningAValueItsOwnChild) {
  Diagnostics d;
  auto root = parse_json(R"({"a": {"b": ["x", "y"]}, "n": 5})", "s.json", d);
  ASSERT_TRUE(root);
  ConfigValue v = *root;
  v = *v.find("a");  // a copy of a member of v
  ASSERT_TRUE(v.is_object());
  EXPECT_EQ(v.to_json(), R"({"b": ["x", "y"]})");
  v = std::move(v.mutable_members()[0].second);  // a move of a member of v
  ASSERT_TRUE(v.is_array());
  EXPECT_EQ(v.elements()[1].string(), "y");
  EXPECT_EQ(v.where.pointer(), "/a/b");
  v = v.elements()[0];
  EXPECT_EQ(v.string(), "x");
  EXPECT_TRUE(v.elements().empty());
  EXPECT_TRUE(v.members().empty());
  EXPECT_EQ(root->find("n")->string(), "");  // a number holds no string
}

}  // namespace
}  // namespace motive
