// The live view's message checks (apps/motive/live_protocol.h): every kind
// of bad message refused with its reason, the good ones read as sent, and
// the token's parsing and comparison.  The references are the protocol's
// documented ranges and keys.
#include "live_protocol.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace motive::cli::live {
namespace {

::testing::AssertionResult refused_with(const std::string& text, const std::string& reason, bool binary = false) {
  const Parsed p = parse_client_message(text, binary);
  if (p.ok) return ::testing::AssertionFailure() << "accepted: " << text;
  if (p.reason.find(reason) == std::string::npos)
    return ::testing::AssertionFailure() << "refused with '" << p.reason << "', expected '" << reason << "'";
  return ::testing::AssertionSuccess();
}

TEST(LiveProtocol, ReadsAnInputAsSent) {
  const Parsed p = parse_client_message(
      R"({"type":"input","steering":-0.25,"throttle":0.5,"braking":0,"clutch":1,"gear":3})", false);
  ASSERT_TRUE(p.ok) << p.reason;
  EXPECT_EQ(p.message.kind, MessageKind::Input);
  EXPECT_EQ(p.message.command.steering, -0.25);
  EXPECT_EQ(p.message.command.throttle, 0.5);
  EXPECT_EQ(p.message.command.braking, 0.0);
  EXPECT_EQ(p.message.command.clutch, 1.0);
  EXPECT_EQ(p.message.command.gear, 3);
}

TEST(LiveProtocol, WithoutAGearTheGearIsKept) {
  const Parsed p = parse_client_message(R"({"type":"input","steering":1,"throttle":1,"braking":1})", false);
  ASSERT_TRUE(p.ok) << p.reason;
  EXPECT_EQ(p.message.command.gear, DriverInputs::kKeepGear);
  EXPECT_EQ(p.message.command.clutch, 0.0);
  // the range's ends are in it; reverse is gear -1
  EXPECT_TRUE(parse_client_message(R"({"type":"input","steering":-1,"throttle":0,"braking":0,"gear":-1})", false).ok);
}

TEST(LiveProtocol, ReadsTheControlMessages) {
  const std::pair<const char*, MessageKind> cases[] = {{R"({"type":"pause"})", MessageKind::Pause},
                                                       {R"({"type":"resume"})", MessageKind::Resume},
                                                       {R"({"type":"reset"})", MessageKind::Reset},
                                                       {R"( { "type" : "stop" } )", MessageKind::Stop}};
  for (const auto& [text, kind] : cases) {
    const Parsed p = parse_client_message(text, false);
    ASSERT_TRUE(p.ok) << text << ": " << p.reason;
    EXPECT_EQ(p.message.kind, kind) << text;
  }
}

TEST(LiveProtocol, RefusesOversizedMessages) {
  const std::string padded = R"({"type":"pause","pad":")" + std::string(kMaxMessageBytes, 'x') + "\"}";
  EXPECT_TRUE(refused_with(padded, "more than the 512 allowed"));
  // one byte under the limit is read (and then refused for its key, not its size)
  std::string at_limit = R"({"type":"stop")";
  at_limit += std::string(kMaxMessageBytes - at_limit.size() - 1, ' ') + "}";
  ASSERT_EQ(at_limit.size(), kMaxMessageBytes);
  EXPECT_TRUE(parse_client_message(at_limit, false).ok);
}

TEST(LiveProtocol, RefusesTheWrongTypes) {
  EXPECT_TRUE(refused_with(R"({"type":"pause"})", "binary messages are not accepted", true));
  EXPECT_TRUE(refused_with("steer left", "not valid JSON"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0.1)", "not valid JSON"));
  EXPECT_TRUE(refused_with("[1, 2]", "expected a JSON object, got array"));
  EXPECT_TRUE(refused_with("42", "expected a JSON object, got number"));
  EXPECT_TRUE(refused_with(R"({"steering":0})", "missing \"type\""));
  EXPECT_TRUE(refused_with(R"({"type":7})", "missing \"type\""));
  EXPECT_TRUE(refused_with(R"({"type":"launch"})", "unknown type \"launch\""));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":"left","throttle":0,"braking":0})",
                           "\"steering\" must be a number, got string"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"throttle":true,"braking":0})",
                           "\"throttle\" must be a number, got boolean"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"throttle":0,"braking":null})",
                           "\"braking\" must be a number, got null"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":{"x":1},"throttle":0,"braking":0})",
                           "\"steering\": nested values are not accepted"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"throttle":0,"braking":0,"nitro":1})",
                           "unknown key \"nitro\""));
  EXPECT_TRUE(refused_with(R"({"type":"pause","now":true})", "\"pause\" takes no other keys"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"braking":0})", "needs \"throttle\""));
}

TEST(LiveProtocol, RefusesValuesOutOfRange) {
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":1.5,"throttle":0,"braking":0})",
                           "\"steering\" must be in [-1, 1], got 1.5"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"throttle":-0.1,"braking":0})",
                           "\"throttle\" must be in [0, 1], got -0.1"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"throttle":0,"braking":2})",
                           "\"braking\" must be in [0, 1], got 2"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"throttle":0,"braking":0,"clutch":1.01})",
                           "\"clutch\" must be in [0, 1], got 1.01"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"throttle":0,"braking":0,"gear":17})",
                           "\"gear\" must be in [-1, 16], got 17"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":0,"throttle":0,"braking":0,"gear":2.5})",
                           "\"gear\" must be a whole number, got 2.5"));
  // JSON has no NaN or infinity; a number too large for a double is not JSON the parser takes
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":1e400,"throttle":0,"braking":0})", "not valid JSON"));
  EXPECT_TRUE(refused_with(R"({"type":"input","steering":NaN,"throttle":0,"braking":0})", "not valid JSON"));
}

TEST(LiveProtocol, TokenIsReadFromTheQuery) {
  EXPECT_EQ(query_token("/ws?token=abc123"), "abc123");
  EXPECT_EQ(query_token("/?x=1&token=abc123&y=2"), "abc123");
  EXPECT_EQ(query_token("/ws"), "");
  EXPECT_EQ(query_token("/ws?tokens=abc"), "");
  EXPECT_EQ(target_path("/ws?token=abc"), "/ws");
  EXPECT_EQ(target_path("/"), "/");
}

TEST(LiveProtocol, RefusesABadToken) {
  const std::string token = "0123456789abcdef0123456789abcdef";
  EXPECT_TRUE(token_matches("/ws?token=" + token, token));
  EXPECT_FALSE(token_matches("/ws", token));                                    // none
  EXPECT_FALSE(token_matches("/ws?token=", token));                             // empty
  EXPECT_FALSE(token_matches("/ws?token=0123456789abcdef0123456789abcdee", token));  // last digit
  EXPECT_FALSE(token_matches("/ws?token=" + token.substr(0, 31), token));       // a prefix
  EXPECT_FALSE(token_matches("/ws?token=" + token + "0", token));               // longer
  EXPECT_FALSE(token_matches("/ws?token=", ""));                                // no token set: nothing matches
}

TEST(LiveProtocol, RandomTokensAre128BitsOfHex) {
  std::set<std::string> seen;
  for (int i = 0; i < 50; ++i) {
    const std::string t = random_token();
    ASSERT_EQ(t.size(), 32u);
    EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos) << t;
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 50u);
}

// The soil messages: the changed nodes only, in node order, at most the cap
// a message, NaN (the grid outside the soil) equal to NaN; the references are
// the hand-made fields' differences.
TEST(LiveProtocol, SoilMessagesCarryTheChangedNodesOnly) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> known{0.0f, 0.0f, nan, 0.5f, 0.0f, 0.0f};
  std::vector<float> field = known;
  std::vector<std::uint32_t> m;
  EXPECT_EQ(encode_soil_changes(field, known, 10, m), 0u);
  EXPECT_TRUE(m.empty());
  field[1] = -0.03f, field[4] = -0.07f, field[5] = 0.01f;
  ASSERT_EQ(encode_soil_changes(field, known, 2, m), 2u);  // the cap: nodes 1 and 4 now, 5 next
  ASSERT_EQ(m.size(), 6u);
  EXPECT_EQ(m[0], kSoilTag);
  EXPECT_TRUE(std::isnan(std::bit_cast<float>(m[0])));  // never a frame's time
  EXPECT_EQ(m[1], 2u);
  EXPECT_EQ(m[2], 1u);
  EXPECT_EQ(m[3], 4u);
  EXPECT_EQ(std::bit_cast<float>(m[4]), -0.03f);
  EXPECT_EQ(std::bit_cast<float>(m[5]), -0.07f);
  ASSERT_EQ(encode_soil_changes(field, known, 2, m), 1u);
  EXPECT_EQ(m[1], 1u);
  EXPECT_EQ(m[2], 5u);
  EXPECT_EQ(std::bit_cast<float>(m[3]), 0.01f);
  EXPECT_EQ(encode_soil_changes(field, known, 2, m), 0u);  // up to date
  for (std::size_t n = 0; n < field.size(); ++n)
    EXPECT_EQ(std::bit_cast<std::uint32_t>(known[n]), std::bit_cast<std::uint32_t>(field[n])) << n;
}

TEST(LiveProtocol, ALatePageGetsTheWholeFieldOverSeveralMessages) {
  // a page that knows nothing yet (an empty `known`) is sent every node
  std::vector<float> field(10000);
  for (std::size_t n = 0; n < field.size(); ++n) field[n] = -0.001f * static_cast<float>(n % 97);
  std::vector<float> known;
  std::vector<std::uint32_t> m;
  std::size_t total = 0, messages = 0, taken = 0;
  while ((taken = encode_soil_changes(field, known, kMaxSoilNodesPerMessage, m)) > 0) {
    EXPECT_LE(taken, kMaxSoilNodesPerMessage);
    EXPECT_EQ(m.size(), 2 + 2 * taken);
    total += taken, ++messages;
  }
  EXPECT_EQ(total, field.size());
  EXPECT_EQ(messages, 3u);  // 4096 + 4096 + 1808
  EXPECT_EQ(known, field);
}

}  // namespace
}  // namespace motive::cli::live
