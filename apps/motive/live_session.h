// One connection of the live server (live_server.h): an HTTP request (the
// page, or the upgrade to a WebSocket, both only with the token), then for a
// WebSocket the scene, the frames as the run publishes them and the
// operator's messages, checked (live_protocol.h).  Everything runs on the
// server's one thread, so a session needs no lock but the exchange's.
#pragma once

#include "live_server.h"

#include <boost/asio/ip/tcp.hpp>

#include <memory>

namespace motive::cli::live {

// Serves one accepted connection until it closes.
void serve_connection(boost::asio::ip::tcp::socket socket, std::shared_ptr<LiveExchange> exchange);

}  // namespace motive::cli::live
