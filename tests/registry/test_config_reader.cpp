// Reading JSON (Chrono's dialect, with comments) and YAML into the located
// value tree, and the syntax errors with their positions.
#include "motive/registry/config_reader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace motive {
namespace {

TEST(ConfigReader, JsonWithCommentsKeepsPositionsAndPointers) {
  const std::string text = R"({
  // a line comment
  "Name": "HMMWV chassis", /* a block
  comment */
  "Upper Control Arm": {
    "Mass":   -5.8,
    "Location": [1, 2.5, -3e-1]
  },
  "Axles": [ {"Suspension Location": [1.6, 0, 0]}, {"Suspension Location": [-1.6, 0, 0]} ],
  "a/b~c": true
})";
  Diagnostics d;
  const auto root = parse_json(text, "Front.json", d);
  ASSERT_TRUE(root) << d.to_string();
  EXPECT_TRUE(d.empty());
  const ConfigValue* mass = root->find("Upper Control Arm")->find("Mass");
  ASSERT_TRUE(mass);
  EXPECT_DOUBLE_EQ(mass->number, -5.8);
  EXPECT_EQ(mass->where.line, 6);
  EXPECT_EQ(mass->where.column, 15);
  EXPECT_EQ(mass->where.pointer(), "/Upper Control Arm/Mass");
  EXPECT_EQ(mass->where.to_string(), "Front.json:6:15 /Upper Control Arm/Mass");
  const ConfigValue& loc = root->find("Axles")->elements()[1].members()[0].second;
  EXPECT_EQ(loc.where.pointer(), "/Axles/1/Suspension Location");
  EXPECT_EQ(loc.where.line, 9);
  EXPECT_EQ(root->find("a/b~c")->where.pointer(), "/a~1b~0c");
  EXPECT_DOUBLE_EQ(root->find("Upper Control Arm")->find("Location")->elements()[2].number, -0.3);
}

TEST(ConfigReader, MalformedJsonNamesLineAndColumn) {
  const std::string text = "{\n  \"Mass\": 5.8\n  \"Inertia\": [1, 2, 3]\n}\n";
  Diagnostics d;
  EXPECT_FALSE(parse_json(text, "chassis.json", d));
  ASSERT_EQ(d.num_errors(), 1);
  EXPECT_EQ(d.items()[0].to_string(),
            "chassis.json:3:3: JSON syntax error: expected ',' or '}' after the value of \"Mass\", got a string");
}

TEST(ConfigReader, TrailingDataAndCommasAreErrors) {
  Diagnostics d;
  EXPECT_FALSE(parse_json("{\"a\": [1, 2]} }", "x.json", d));
  EXPECT_TRUE(d.contains("x.json:1:15: JSON syntax error: expected the end of the document, got '}'"))
      << d.to_string();
  Diagnostics d2;
  EXPECT_FALSE(parse_json("{\"a\": [1, 2,]}", "y.json", d2));
  EXPECT_TRUE(d2.contains("y.json:1:13: JSON syntax error: trailing ',' before ']'")) << d2.to_string();
  Diagnostics d3;
  EXPECT_FALSE(parse_json("{\"a\": 1 /* open", "z.json", d3));
  EXPECT_TRUE(d3.contains("unterminated /* comment")) << d3.to_string();
}

// The wording and position of each kind of syntax error, as Motive's former
// recursive-descent reader gave them (this table is its output; the
// nlohmann-json reader was checked against it, and against it over all of
// Chrono's corpus, before it was removed).
TEST(ConfigReader, SyntaxErrorsKeepTheirWordingAndPosition) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"",
       "e.json:1:1: JSON syntax error: expected a value, got the end of the file"},
      {"   ",
       "e.json:1:4: JSON syntax error: expected a value, got the end of the file"},
      {"// only a comment\n",
       "e.json:2:1: JSON syntax error: expected a value, got the end of the file"},
      {"{",
       "e.json:1:2: JSON syntax error: expected a key in double quotes, got the end of the file"},
      {"[",
       "e.json:1:2: JSON syntax error: expected a value, got the end of the file"},
      {"}",
       "e.json:1:1: JSON syntax error: expected a value, got '}'"},
      {"]",
       "e.json:1:1: JSON syntax error: expected a value, got ']'"},
      {"{\"a\"}",
       "e.json:1:5: JSON syntax error: expected ':' after the key \"a\", got '}'"},
      {"{\"a\" 1}",
       "e.json:1:6: JSON syntax error: expected ':' after the key \"a\", got '1'"},
      {"{\"a\": }",
       "e.json:1:7: JSON syntax error: expected a value, got '}'"},
      {"{\"a\": 1,}",
       "e.json:1:9: JSON syntax error: trailing ',' before '}'"},
      {"[1,]",
       "e.json:1:4: JSON syntax error: trailing ',' before ']'"},
      {"[1 2]",
       "e.json:1:4: JSON syntax error: expected ',' or ']' in an array, got '2'"},
      {"{\"a\": 1 \"b\": 2}",
       "e.json:1:9: JSON syntax error: expected ',' or '}' after the value of \"a\", got a string"},
      {"{1: 2}",
       "e.json:1:2: JSON syntax error: expected a key in double quotes, got '1'"},
      {"{,}",
       "e.json:1:2: JSON syntax error: expected a key in double quotes, got ','"},
      {"[,]",
       "e.json:1:2: JSON syntax error: expected a value, got ','"},
      {"{\"a\": [1, 2]} }",
       "e.json:1:15: JSON syntax error: expected the end of the document, got '}'"},
      {"[1] x",
       "e.json:1:5: JSON syntax error: expected the end of the document, got 'x'"},
      {"{\"a\": tru}",
       "e.json:1:7: JSON syntax error: expected a value, got 't'"},
      {"{\"a\": nul}",
       "e.json:1:7: JSON syntax error: expected a value, got 'n'"},
      {"{\"a\": -}",
       "e.json:1:8: JSON syntax error: expected digits in a number, got '}'"},
      {"{\"a\": 1.}",
       "e.json:1:9: JSON syntax error: expected digits after '.', got '}'"},
      {"{\"a\": 1e}",
       "e.json:1:9: JSON syntax error: expected digits in an exponent, got '}'"},
      {"{\"a\": 1e+}",
       "e.json:1:10: JSON syntax error: expected digits in an exponent, got '}'"},
      {"{\"a\": .5}",
       "e.json:1:7: JSON syntax error: expected a value, got '.'"},
      {"{\"a\": +1}",
       "e.json:1:7: JSON syntax error: expected a value, got '+'"},
      {"[1e400]",
       "e.json:1:2: JSON syntax error: number out of range"},
      {"[-1e400]",
       "e.json:1:2: JSON syntax error: number out of range"},
      {"[1e-400]",
       "e.json:1:2: JSON syntax error: number out of range"},
      {"[\"abc",
       "e.json:1:2: JSON syntax error: unterminated string"},
      {"[\"ab\nc\"]",
       "e.json:1:2: JSON syntax error: unterminated string (new line inside)"},
      {"[\"a\\x\"]",
       "e.json:1:4: JSON syntax error: invalid escape \\x"},
      {"[\"\\u12\"]",
       "e.json:1:7: JSON syntax error: expected a hex digit after \\u"},
      {"[\"\\u12g4\"]",
       "e.json:1:7: JSON syntax error: expected a hex digit after \\u"},
      {"{\"a\": 1 /* open",
       "e.json:1:9: JSON syntax error: unterminated /* comment"},
      {"{\"a\": 1 / 2}",
       "e.json:1:9: JSON syntax error: expected ',' or '}' after the value of \"a\", got '/'"},
      {"\xEF" "\xBB" "\xBF" "{\"a\": x}",
       "e.json:1:8: JSON syntax error: expected a value, got 'x'"},
      {"{\"\xC3" "\xA9" "\": [1, \"\xC3" "\xBC" "\", x]}",
       "e.json:1:16: JSON syntax error: expected a value, got 'x'"},
      {"{\"a\": {\"b\": [1, {\"c\": }]}}",
       "e.json:1:23: JSON syntax error: expected a value, got '}'"},
      {"{\"a\":\n  [1,\n   2,\n   ]\n}",
       "e.json:4:4: JSON syntax error: trailing ',' before ']'"},
      {"{\"a\": 1, \"a\": 2, \"b\" 3}",
       "warning: e.json:1:10 /a: duplicate key \"a\"; the last one is used\ne.json:1:22: JSON syntax error: expected ':' after the key \"b\", got '3'"},
  };
  for (const auto& [text, expected] : cases) {
    Diagnostics d;
    EXPECT_FALSE(parse_json(text, "e.json", d)) << text;
    EXPECT_EQ(d.to_string(), expected + "\n") << text;
  }
}

// Values as RFC 8259 defines them; "integral" means written without
// fraction or exponent, also past 64 bits.
TEST(ConfigReader, JsonValuesAndEscapes) {
  Diagnostics d;
  const auto root = parse_json("\xEF\xBB\xBF{\"v\": [true, false, null, 0, -0, 1.5e3, 12345678901234567890123],\n"
                               " \"s\": \"\\ud83d\\ude00 \\u00e9\\t\\\"\"}",
                               "v.json", d);
  ASSERT_TRUE(root) << d.to_string();
  const auto& v = root->find("v")->elements();
  ASSERT_EQ(v.size(), 7u);
  EXPECT_TRUE(v[0].is_boolean() && v[0].boolean);
  EXPECT_TRUE(v[1].is_boolean() && !v[1].boolean);
  EXPECT_TRUE(v[2].is_null());
  EXPECT_TRUE(v[3].integral && v[4].integral && v[6].integral);
  EXPECT_FALSE(v[5].integral);
  EXPECT_EQ(v[5].number, 1500);
  EXPECT_EQ(v[6].number, 1.2345678901234567890123e22);
  // U+1F600 from its surrogate pair, U+00E9, a tab, a quote: UTF-8
  EXPECT_EQ(root->find("s")->string(), "\xF0\x9F\x98\x80 \xC3\xA9\t\"");
  // the byte order mark is no character of the document but takes a column
  // (as before); the string on line 2 starts at column 7
  EXPECT_EQ(root->where.column, 2);
  EXPECT_EQ(root->find("s")->where.line, 2);
  EXPECT_EQ(root->find("s")->where.column, 7);
}

// A leading zero, which the former reader read as 1: an error, as in
// RFC 8259 (section 6) and Chrono's RapidJSON.
TEST(ConfigReader, LeadingZeroIsAnError) {
  Diagnostics d;
  EXPECT_FALSE(parse_json("[01]", "z.json", d));
  EXPECT_EQ(d.to_string(), "z.json:1:3: JSON syntax error: expected ',' or ']' in an array, got '1'\n");
}

TEST(ConfigReader, DuplicateKeyIsAWarning) {
  Diagnostics d;
  const auto root = parse_json("{\"Mass\": 1,\n \"Mass\": 2}", "d.json", d);
  ASSERT_TRUE(root);
  EXPECT_DOUBLE_EQ(root->find("Mass")->number, 2);
  EXPECT_EQ(d.num_warnings(), 1);
  EXPECT_TRUE(d.contains("d.json:2:2 /Mass: duplicate key \"Mass\"")) << d.to_string();
}

TEST(ConfigReader, YamlMapsToTheSameTree) {
  const std::string text = R"(Name: HMMWV chassis
Type: Chassis
Components:
  - Mass: 2086.52
    Void: false
    Label: "12"
    Centroidal Frame:
      Location: [0.056, 0, 0.213]
Nothing: ~
)";
  Diagnostics d;
  const auto root = parse_yaml(text, "chassis.yaml", d);
  ASSERT_TRUE(root) << d.to_string();
  const ConfigValue& c = root->find("Components")->elements().at(0);
  EXPECT_TRUE(c.find("Mass")->is_number());
  EXPECT_DOUBLE_EQ(c.find("Mass")->number, 2086.52);
  EXPECT_TRUE(c.find("Void")->is_boolean());
  EXPECT_TRUE(c.find("Label")->is_string());  // quoted stays a string
  EXPECT_EQ(c.find("Label")->string(), "12");
  EXPECT_TRUE(root->find("Nothing")->is_null());
  EXPECT_EQ(root->find("Name")->string(), "HMMWV chassis");
  const ConfigValue& loc = *c.find("Centroidal Frame")->find("Location");
  EXPECT_EQ(loc.where.pointer(), "/Components/0/Centroidal Frame/Location");
  EXPECT_EQ(loc.where.line, 8);
  EXPECT_EQ(loc.where.column, 17);
}

TEST(ConfigReader, MalformedYamlNamesLineAndColumn) {
  const std::string text = "Name: x\nComponents: [1, 2\nMass: 3\n";
  Diagnostics d;
  EXPECT_FALSE(parse_yaml(text, "bad.yaml", d));
  ASSERT_EQ(d.num_errors(), 1);
  EXPECT_EQ(d.items()[0].to_string(), "bad.yaml:3:5: YAML syntax error: end of sequence flow not found");
  Diagnostics d2;
  EXPECT_FALSE(parse_yaml("Name: x\n  Mass: 3\n", "bad2.yaml", d2));
  EXPECT_TRUE(d2.contains("bad2.yaml:2:7: YAML syntax error: illegal map value")) << d2.to_string();
}

// Issue 17: nine levels of aliases, nine uses each ("billion laughs") stand
// for 9^9 values; the read stops at the budget instead of running out of
// memory, naming the file and where the budget ran out.
TEST(ConfigReader, NestedYamlAliasesStopAtTheValueBudget) {
  std::string text = "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (char level = 'b'; level <= 'i'; ++level) {
    text += std::string(1, level) + ": &" + level + " [";
    for (int i = 0; i < 9; ++i) text += std::string(i ? ", " : "") + "*" + static_cast<char>(level - 1);
    text += "]\n";
  }
  Diagnostics d;
  EXPECT_FALSE(parse_yaml(text, "laughs.yaml", d));
  ASSERT_EQ(d.num_errors(), 1) << d.to_string();
  // values counted in file order: root 1, a 10, b 91, c 820, d 7381, e 66430,
  // f 597871 (672604 in all), then g's own node; the 1000001st value is the
  // 327396th of g's first copy of f, which by the same sizes is
  // /g/0/4/8/3/1/7/0, the first "lol" of a (line 1, column 8)
  EXPECT_EQ(d.items()[0].to_string(),
            "laughs.yaml:1:8 /g/0/4/8/3/1/7/0: the YAML expands to more than 1000000 values, each use of an alias "
            "counted (the reader's limit)");
  // the same budget, smaller, in one place
  ReadLimits small;
  small.max_yaml_values = 20;
  Diagnostics d2;
  EXPECT_FALSE(parse_yaml(text, "laughs.yaml", d2, small));
  // root 1, a 1 + 9, b 1, b's first copy of a 1 + 9: the 21st value is that
  // copy's 8th "lol", at column 8 + 7 * 5 of line 1
  EXPECT_TRUE(d2.contains("laughs.yaml:1:43 /b/0/7: the YAML expands to more than 20 values")) << d2.to_string();
}

// Issue 17: a spring curve of one million points on one line (19 MB) reads,
// and its last point's column is its byte offset on the line (all ASCII).
TEST(ConfigReader, MillionPointCurveOnOneLineKeepsColumns) {
  std::string text = "{\"Name\": \"long curve\", \"Spring Curve Data\": [";
  const int n = 1000000;
  std::size_t last = 0;
  for (int i = 0; i < n; ++i) {
    if (i) text += ", ";
    last = text.size();
    char point[64];
    std::snprintf(point, sizeof point, "[%.6f, %.1f]", i * 1e-6, 1000.0 + i);
    text += point;
  }
  text += "]}\n";
  ASSERT_GT(text.size(), 18u << 20);
  Diagnostics d;
  const auto root = parse_json(text, "curve.json", d);
  ASSERT_TRUE(root) << d.to_string();
  const ConfigValue& curve = *root->find("Spring Curve Data");
  ASSERT_EQ(curve.elements().size(), static_cast<std::size_t>(n));
  const ConfigValue& point = curve.elements().back();
  EXPECT_EQ(point.where.line, 1);
  EXPECT_EQ(point.where.column, static_cast<int>(last) + 1);
  EXPECT_EQ(point.where.pointer(), "/Spring Curve Data/999999");
  EXPECT_DOUBLE_EQ(point.elements()[1].number, 1000.0 + (n - 1));
}

TEST(ConfigReader, LimitsNameTheFileAndPosition) {
  ReadLimits limits;
  limits.max_array_values = 3;
  ReadLimits shallow;
  shallow.max_depth = 2;
  Diagnostics d;
  EXPECT_FALSE(parse_json("{\"Curve\":\n  [[0, 1], [1, 2], [2, 3], [3, 4]]}", "c.json", d, limits));
  EXPECT_EQ(d.to_string(),
            "c.json:2:3 /Curve: more than 3 values in one array (the reader's limit on table and curve points)\n");
  Diagnostics d2;
  // the 1 is at depth 3 (root 0), column 19
  EXPECT_FALSE(parse_json("{\"a\": {\"b\": {\"c\": 1}}}", "deep.json", d2, shallow));
  EXPECT_EQ(d2.to_string(), "deep.json:1:19: JSON syntax error: nesting deeper than 2\n");
  Diagnostics d3;
  EXPECT_FALSE(parse_yaml("Curve: [[0, 1], [1, 2], [2, 3], [3, 4]]\n", "c.yaml", d3, limits));
  EXPECT_EQ(d3.to_string(),
            "c.yaml:1:8 /Curve: more than 3 values in one array (the reader's limit on table and curve points)\n");
  Diagnostics d4;
  EXPECT_FALSE(parse_yaml("a: {b: {c: 1}}\n", "deep.yaml", d4, shallow));
  EXPECT_EQ(d4.to_string(), "deep.yaml:1:12 /a/b/c: YAML nesting deeper than 2\n");
  // the default depth, as before
  Diagnostics d5;
  EXPECT_FALSE(parse_json(std::string(202, '[') + std::string(202, ']'), "d.json", d5));
  EXPECT_EQ(d5.to_string(), "d.json:1:202: JSON syntax error: nesting deeper than 200\n");
}

TEST(ConfigReader, FileSizeLimitNamesTheFile) {
  const auto path = std::filesystem::temp_directory_path() / "motive_size_limit_test.json";
  { std::ofstream(path) << "{\"Type\": \"Chassis\", \"Template\": \"RigidChassis\"}\n"; }
  ReadLimits limits;
  limits.max_file_bytes = 16;
  Diagnostics d;
  EXPECT_FALSE(read_config_file(path, "big.json", d, limits));
  EXPECT_EQ(d.to_string(), "big.json: the file is 48 bytes, more than the reader's limit of 16 bytes\n");
  Diagnostics d2;
  EXPECT_TRUE(read_config_file(path, "big.json", d2)) << d2.to_string();
  std::filesystem::remove(path);
}

// yaml-cpp's parser recurses and guards itself before the converter's own
// depth limit is reached; its refusal ("bad file") is reworded.
TEST(ConfigReader, DeepYamlNestingIsNamed) {
  Diagnostics d;
  EXPECT_FALSE(parse_yaml(std::string(1000, '[') + std::string(1000, ']'), "deep.yaml", d));
  EXPECT_TRUE(d.contains("deep.yaml:1:")) << d.to_string();
  EXPECT_TRUE(d.contains("YAML nesting deeper than the YAML parser's limit of ")) << d.to_string();
}

// A file of no known size (a device, a pipe) is read up to the same limit:
// "Input File": "/dev/zero" ends in an error, not in exhausted memory.
TEST(ConfigReader, EndlessFileStopsAtTheSizeLimit) {
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  ReadLimits limits;
  limits.max_file_bytes = 1 << 20;
  Diagnostics d;
  EXPECT_FALSE(read_config_file("/dev/zero", "zero.json", d, limits));
  EXPECT_EQ(d.to_string(), "zero.json: the file is more than the reader's limit of 1048576 bytes\n");
}

}  // namespace
}  // namespace motive
