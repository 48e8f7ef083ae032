// The live view's WebSocket protocol (`motive run --live`, docs/cli.md):
// what a page may send and how each message is checked before it reaches
// the run.  Pure functions, so every rejection is unit-tested
// (tests/apps/test_live_protocol.cpp).
//
// Page -> run, text messages of one flat JSON object, at most
// kMaxMessageBytes:
//   {"type":"input","steering":s,"throttle":t,"braking":b[,"clutch":c][,"gear":g]}
//       s in [-1, 1] (positive left), t, b, c in [0, 1], g a whole number
//       in [-1, kMaxGear] (-1 reverse, 0 neutral) or absent (keep the gear)
//   {"type":"pause"} {"type":"resume"} {"type":"reset"} {"type":"stop"}
// Anything else (binary, too long, not JSON, nested values, unknown type or
// key, a value of the wrong type or out of its range) is refused with the
// reason; the server then closes that connection and logs the reason, and
// the run goes on.
//
// Run -> page: one text message {"type":"scene",...} on connect (the scene
// description, replay_html.h), then binary frames of little-endian float32
// (frame_layout below), binary soil messages (a deformable soil's changed
// heights, encode_soil_changes below) and text
// {"type":"status","message":...} notes.
#pragma once

#include "motive/plugin_api/subsystem.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace motive::cli::live {

inline constexpr std::size_t kMaxMessageBytes = 512;
inline constexpr int kMaxGear = 16;

enum class MessageKind { Input, Pause, Resume, Reset, Stop };

struct ClientMessage {
  MessageKind kind = MessageKind::Input;
  DriverInputs command;  // Input: the operator's command (driver_command.h)
};

// A message checked: ok with the message, or the reason it was refused.
struct Parsed {
  bool ok = false;
  ClientMessage message;
  std::string reason;
};

// Checks one WebSocket message (`binary`: its opcode was binary).
Parsed parse_client_message(std::string_view payload, bool binary);

// The token a request target carries in its query ("/ws?token=abc" ->
// "abc"), empty when none.
std::string query_token(std::string_view target);

// The target's path without its query ("/ws?token=abc" -> "/ws").
std::string_view target_path(std::string_view target);

// Whether the target carries the token; compares in constant time.  An
// empty expected token never matches.
bool token_matches(std::string_view target, const std::string& expected);

// A fresh random token: 32 hex digits (128 bits from std::random_device).
std::string random_token();

// The binary frame: float32 values
//   [0] time (s), [1] real-time factor over the last second (wall / sim),
//   [2] flags (1: paused), [3] connected operators, [4] the real-time
//   factor of the computing alone (its wall time over the simulated time,
//   the pacing's sleeps left out: above 1, the run cannot keep up),
//   then per scene body p_W (x y z, m) and q_WB (x y z w),
//   then the run's channels in the scene message's order.
inline constexpr int kFrameHeader = 5;

// A soil message: little-endian 32-bit words
//   [0] kSoilTag, [1] n, then n node indices (uint32, into the scene's
//   terrain grid: iy * nx + ix), then their n heights (float32, m in W).
// The tag read as a float32 is a NaN, which a frame's first word (the
// time) never is, so a page tells the two binary kinds apart by it.
inline constexpr std::uint32_t kSoilTag = 0x7fc05011u;
// Nodes a soil message carries at most (32 kB): a wide rut goes out over
// several messages, frames between them, instead of one that holds the socket.
inline constexpr std::size_t kMaxSoilNodesPerMessage = 4096;

// The grid's heights `field` that differ from what the page has, `known`
// (bit for bit: a NaN equals a NaN), in node order, at most `cap` of them:
// writes their message to `message` (cleared first; empty when none
// differ), copies them into `known` and says how many it took.  Taking
// fewer than `cap` means the page is then up to date.
std::size_t encode_soil_changes(const std::vector<float>& field, std::vector<float>& known, std::size_t cap,
                                std::vector<std::uint32_t>& message);

}  // namespace motive::cli::live
