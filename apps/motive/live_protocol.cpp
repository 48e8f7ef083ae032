// The live view's message checks (live_protocol.h).
#include "live_protocol.h"

#include <nlohmann/json.hpp>

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace motive::cli::live {

namespace {

Parsed refuse(std::string reason) {
  Parsed p;
  p.reason = std::move(reason);
  return p;
}

// a number in [lo, hi]; `why` says what was wrong otherwise
bool number_in(const nlohmann::json& v, const char* key, double lo, double hi, double& out, std::string& why) {
  if (!v.is_number()) {
    why = std::string("\"") + key + "\" must be a number, got " + v.type_name();
    return false;
  }
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "\"%s\" must be in [%g, %g], got %.6g", key, lo, hi, x);
    why = buf;
    return false;
  }
  out = x;
  return true;
}

}  // namespace

Parsed parse_client_message(std::string_view payload, bool binary) {
  if (binary) return refuse("binary messages are not accepted (send JSON text)");
  if (payload.size() > kMaxMessageBytes)
    return refuse("message of " + std::to_string(payload.size()) + " bytes, more than the " +
                  std::to_string(kMaxMessageBytes) + " allowed");
  // no exceptions from the parser: a malformed text is a discarded value
  const nlohmann::json j = nlohmann::json::parse(payload.begin(), payload.end(), nullptr, false);
  if (j.is_discarded()) return refuse("not valid JSON");
  if (!j.is_object()) return refuse(std::string("expected a JSON object, got ") + j.type_name());
  for (const auto& [key, value] : j.items())
    if (value.is_object() || value.is_array()) return refuse("\"" + key + "\": nested values are not accepted");
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string()) return refuse("missing \"type\" (a string)");
  const std::string t = type->get<std::string>();
  Parsed p;
  p.ok = true;
  if (t == "pause" || t == "resume" || t == "reset" || t == "stop") {
    if (j.size() != 1) return refuse("\"" + t + "\" takes no other keys");
    p.message.kind = t == "pause" ? MessageKind::Pause
                     : t == "resume" ? MessageKind::Resume
                     : t == "reset"  ? MessageKind::Reset
                                     : MessageKind::Stop;
    return p;
  }
  if (t != "input") return refuse("unknown type \"" + t + "\" (input, pause, resume, reset, stop)");
  DriverInputs& c = p.message.command;
  std::string why;
  for (const auto& [key, value] : j.items()) {
    if (key == "type") continue;
    bool good = true;
    if (key == "steering") good = number_in(value, "steering", -1, 1, c.steering, why);
    else if (key == "throttle") good = number_in(value, "throttle", 0, 1, c.throttle, why);
    else if (key == "braking") good = number_in(value, "braking", 0, 1, c.braking, why);
    else if (key == "clutch") good = number_in(value, "clutch", 0, 1, c.clutch, why);
    else if (key == "gear") {
      double g = 0;
      good = number_in(value, "gear", -1, kMaxGear, g, why);
      if (good && (!value.is_number_integer() || g != std::floor(g))) {
        why = "\"gear\" must be a whole number, got " + value.dump();
        good = false;
      }
      c.gear = static_cast<int>(g);
    } else {
      return refuse("unknown key \"" + key + "\" in an input message");
    }
    if (!good) return refuse(why);
  }
  for (const char* key : {"steering", "throttle", "braking"})
    if (!j.contains(key)) return refuse(std::string("an input message needs \"") + key + "\"");
  return p;
}

std::string_view target_path(std::string_view target) { return target.substr(0, target.find('?')); }

std::string query_token(std::string_view target) {
  const std::size_t q = target.find('?');
  if (q == std::string_view::npos) return {};
  std::string_view query = target.substr(q + 1);
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    if (pair.substr(0, 6) == "token=") return std::string(pair.substr(6));
    if (amp == std::string_view::npos) break;
    query = query.substr(amp + 1);
  }
  return {};
}

bool token_matches(std::string_view target, const std::string& expected) {
  const std::string got = query_token(target);
  if (expected.empty() || got.size() != expected.size()) return false;
  // every byte compared, so the time says nothing of where they differ
  unsigned diff = 0;
  for (std::size_t i = 0; i < got.size(); ++i) diff |= static_cast<unsigned char>(got[i] ^ expected[i]);
  return diff == 0;
}

std::size_t encode_soil_changes(const std::vector<float>& field, std::vector<float>& known, std::size_t cap,
                                std::vector<std::uint32_t>& message) {
  message.clear();
  if (known.size() != field.size()) known.assign(field.size(), std::numeric_limits<float>::quiet_NaN());
  std::vector<std::uint32_t> nodes;
  for (std::size_t n = 0; n < field.size() && nodes.size() < cap; ++n)
    if (std::bit_cast<std::uint32_t>(field[n]) != std::bit_cast<std::uint32_t>(known[n])) {
      nodes.push_back(static_cast<std::uint32_t>(n));
      known[n] = field[n];
    }
  if (nodes.empty()) return 0;
  message.reserve(2 + 2 * nodes.size());
  message.push_back(kSoilTag);
  message.push_back(static_cast<std::uint32_t>(nodes.size()));
  message.insert(message.end(), nodes.begin(), nodes.end());
  for (std::uint32_t n : nodes) message.push_back(std::bit_cast<std::uint32_t>(field[n]));
  return nodes.size();
}

std::string random_token() {
  std::random_device device;
  std::string token;
  for (int i = 0; i < 4; ++i) {
    char buf[9];
    std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(device()));
    token += buf;
  }
  return token;
}

}  // namespace motive::cli::live
