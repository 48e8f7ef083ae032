// The live server (live_server.h): one acceptor on its own io_context and
// thread; each connection is a session (live_session.h).
#include "live_server.h"

#include "live_session.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>

namespace motive::cli::live {

namespace net = boost::asio;
using tcp = net::ip::tcp;

struct LiveServer::Impl {
  net::io_context io{1};
  tcp::acceptor acceptor{io};
  std::shared_ptr<LiveExchange> exchange;

  void accept() {
    acceptor.async_accept([this](boost::system::error_code ec, tcp::socket socket) {
      if (!acceptor.is_open()) return;
      if (!ec) serve_connection(std::move(socket), exchange);
      accept();
    });
  }
};

LiveServer::LiveServer() : exchange_(std::make_shared<LiveExchange>()), impl_(std::make_unique<Impl>()) {
  impl_->exchange = exchange_;
}

LiveServer::~LiveServer() { stop(); }

bool LiveServer::start(const std::string& address, int port, std::string& error) {
  boost::system::error_code ec;
  const net::ip::address ip = net::ip::make_address(address, ec);
  if (ec) {
    error = "--listen: '" + address + "' is not an IP address";
    return false;
  }
  const tcp::endpoint endpoint(ip, static_cast<unsigned short>(port));
  tcp::acceptor& a = impl_->acceptor;
  if (a.open(endpoint.protocol(), ec), !ec) a.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(endpoint, ec);
  if (!ec) a.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    error = "cannot serve on " + address + ":" + std::to_string(port) + ": " + ec.message();
    return false;
  }
  port_ = a.local_endpoint().port();
  impl_->accept();
  thread_ = std::thread([this] { impl_->io.run(); });
  return true;
}

void LiveServer::stop() {
  if (!thread_.joinable()) return;
  net::post(impl_->io, [this] {
    boost::system::error_code ignored;
    impl_->acceptor.close(ignored);
  });
  impl_->io.stop();
  thread_.join();
}

}  // namespace motive::cli::live
