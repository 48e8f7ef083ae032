// The live view's server (`motive run --live`): HTTP for the page and a
// WebSocket for the frames and the operator's messages (Boost.Beast), on a
// thread of its own.  The run's loop stays on the main thread and meets the
// server only in LiveExchange: the latest frame (overwritten, never queued,
// so a slow client skips frames instead of slowing the run) and a bounded
// inbox of checked messages (live_protocol.h).  A client that misbehaves
// (bad token, bad message, too slow to take a handshake) loses its
// connection, with the reason logged; the run never waits for a client.
#pragma once

#include "live_protocol.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace motive::cli::live {

// What the run and the server threads share, each member under `mutex`.
struct LiveExchange {
  std::mutex mutex;
  std::string token;           // required in the page's and the WebSocket's URL
  std::string page;            // the HTML page
  std::string scene;           // the scene message, sent first on each connection
  std::vector<float> frame;    // the latest frame (live_protocol.h's layout)
  std::uint64_t frame_version = 0;
  // a deformable soil's heights on the scene's terrain grid (m, NaN off the
  // soil; empty: no soil drawn live): as the scene message has them, and as
  // last sampled; each connection sends the nodes its page lacks
  // (live_protocol.h's soil messages)
  std::vector<float> soil_start, soil;
  std::uint64_t soil_version = 0;
  std::string status;          // the latest status note (JSON text message)
  std::uint64_t status_version = 0;
  std::deque<ClientMessage> inbox;  // checked messages, oldest first
  int operators = 0;           // open WebSocket connections
  std::uint64_t refused = 0;   // connections refused or closed for a reason

  static constexpr std::size_t kInboxLimit = 256;  // more pending: the oldest go
  static constexpr int kMaxConnections = 4;
};

class LiveServer {
 public:
  LiveServer();
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  // Binds to address:port (port 0: an ephemeral one) and starts serving;
  // false with `error` set when the address cannot be bound.
  bool start(const std::string& address, int port, std::string& error);
  int port() const { return port_; }
  LiveExchange& exchange() { return *exchange_; }
  // Stops serving, closing every connection; joins the thread.
  void stop();

 private:
  struct Impl;
  std::shared_ptr<LiveExchange> exchange_;
  std::unique_ptr<Impl> impl_;
  std::thread thread_;
  int port_ = 0;
};

}  // namespace motive::cli::live
