// The live server's connections (live_session.h), with Boost.Beast.
#include "live_session.h"

#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <iostream>

namespace motive::cli::live {

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using namespace std::chrono_literals;

void log(const std::string& what) { std::cerr << "\nmotive run --live: " << what << "\n"; }

std::string peer(const tcp::socket& s) {
  boost::system::error_code ec;
  const tcp::endpoint e = s.remote_endpoint(ec);
  return ec ? std::string("a client") : e.address().to_string() + ":" + std::to_string(e.port());
}

// A WebSocket connection: the scene, then frames at up to 60 Hz (the
// newest one each time, frames a slow client has not taken are skipped),
// the soil's nodes its page lacks (at most kMaxSoilNodesPerMessage a
// message, taking turns with the frames), and the operator's messages into
// the inbox.
class Operator : public std::enable_shared_from_this<Operator> {
 public:
  Operator(tcp::socket socket, std::shared_ptr<LiveExchange> exchange)
      : who_(peer(socket)), ws_(std::move(socket)), timer_(ws_.get_executor()), exchange_(std::move(exchange)) {}

  ~Operator() {
    if (!counted_) return;
    std::lock_guard lock(exchange_->mutex);
    --exchange_->operators;
  }

  void accept(http::request<http::string_body> request) {
    beast::get_lowest_layer(ws_).expires_never();
    // a handshake and pings with timeouts: a client that stops answering is dropped
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(kMaxMessageBytes);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return log("WebSocket handshake with " + who_ + " failed: " + ec.message());
    {
      std::lock_guard lock(exchange_->mutex);
      ++exchange_->operators;
      text_ = exchange_->scene;
      soil_known_ = exchange_->soil_start;  // the page starts from the scene's heights
    }
    counted_ = true;
    log("operator connected from " + who_);
    write_text();
    read();
    tick();
  }

  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == websocket::error::message_too_big) {
      // Beast has closed the connection itself (1009, message too big)
      return refuse("message longer than " + std::to_string(kMaxMessageBytes) + " bytes");
    }
    if (ec) {
      log(ec == websocket::error::closed ? "operator " + who_ + " left"
                                         : "connection to " + who_ + " lost: " + ec.message());
      return release();
    }
    const std::string payload = beast::buffers_to_string(in_.data());
    in_.consume(in_.size());
    const Parsed p = parse_client_message(payload, !ws_.got_text());
    if (!p.ok) return refuse(p.reason);
    {
      std::lock_guard lock(exchange_->mutex);
      auto& inbox = exchange_->inbox;
      if (inbox.size() >= LiveExchange::kInboxLimit) inbox.pop_front();
      inbox.push_back(p.message);
    }
    read();
  }

  // closes this connection (policy violation, with the reason), logs why
  void refuse(const std::string& reason) {
    log("closing the connection of " + who_ + ": " + reason);
    {
      std::lock_guard lock(exchange_->mutex);
      ++exchange_->refused;
    }
    closing_ = true;
    close_reason_ = reason.substr(0, 120);  // a close frame's reason: at most 123 bytes
    timer_.cancel();
    if (!writing_) close();
  }

  // no more writes: the timer lets go, and the session ends (the operator
  // count with it) once the handlers still pending have run
  void release() {
    closing_ = true;
    timer_.cancel();
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    ws_.async_close(websocket::close_reason(websocket::close_code::policy_error, close_reason_),
                    [self = shared_from_this()](beast::error_code) {});
  }

  void tick() {
    timer_.expires_after(16ms);
    timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (ec || self->closing_) return;
      if (!self->writing_) self->write_next();
      self->tick();
    });
  }

  // the newest status note, else the soil's nodes the page lacks and the
  // newest frame in turns, if not sent yet
  void write_next() {
    {
      std::lock_guard lock(exchange_->mutex);
      const bool frame_due = exchange_->frame_version != frame_sent_;
      const bool soil_due = exchange_->soil_version != soil_synced_ && (!frame_due || !soil_last_);
      soil_.clear();
      if (exchange_->status_version != status_sent_) {
        status_sent_ = exchange_->status_version;
        text_ = exchange_->status;
      } else if (soil_due && encode_soil_changes(exchange_->soil, soil_known_, kMaxSoilNodesPerMessage, soil_) <
                                 kMaxSoilNodesPerMessage) {
        soil_synced_ = exchange_->soil_version;  // the page is up to date (or will be with this message)
      }
      if (text_.empty() && soil_.empty()) {
        if (!frame_due) return;
        frame_sent_ = exchange_->frame_version;
        frame_ = exchange_->frame;
      }
    }
    if (!text_.empty()) return write_text();
    writing_ = true;
    ws_.binary(true);
    soil_last_ = !soil_.empty();
    const auto buffer = soil_last_ ? net::buffer(soil_.data(), soil_.size() * sizeof(std::uint32_t))
                                   : net::buffer(frame_.data(), frame_.size() * sizeof(float));
    ws_.async_write(buffer, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_write(ec); });
  }

  void write_text() {
    writing_ = true;
    ws_.text(true);
    ws_.async_write(net::buffer(text_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->on_write(ec);
    });
  }

  void on_write(beast::error_code ec) {
    writing_ = false;
    text_.clear();
    if (ec) return release();
    if (closing_ && !close_reason_.empty()) close();
  }

  std::string who_;
  websocket::stream<beast::tcp_stream> ws_;
  net::steady_timer timer_;
  std::shared_ptr<LiveExchange> exchange_;
  beast::flat_buffer in_;
  std::string text_;
  std::vector<float> frame_;
  std::vector<float> soil_known_;       // the heights the page has
  std::vector<std::uint32_t> soil_;     // the soil message being written
  bool soil_last_ = false;              // the last binary message was a soil one
  std::uint64_t frame_sent_ = 0, status_sent_ = 0, soil_synced_ = 0;
  bool counted_ = false, writing_ = false, closing_ = false, closed_ = false;
  std::string close_reason_;
};

// The HTTP request of a new connection: the page, or the WebSocket upgrade.
class Request : public std::enable_shared_from_this<Request> {
 public:
  Request(tcp::socket socket, std::shared_ptr<LiveExchange> exchange)
      : who_(peer(socket)), stream_(std::move(socket)), exchange_(std::move(exchange)) {
    parser_.header_limit(8 * 1024);
    parser_.body_limit(1024);
  }

  void run() {
    // a client that sends no request in time is dropped
    stream_.expires_after(10s);
    http::async_read(stream_, buffer_, parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec) return;
    http::request<http::string_body> req = parser_.release();
    std::string token, page;
    int operators = 0;
    {
      std::lock_guard lock(exchange_->mutex);
      token = exchange_->token;
      operators = exchange_->operators;
    }
    const std::string target(req.target().data(), req.target().size());
    const bool authorised = token_matches(target, token);
    const std::string_view path = target_path(target);
    if (websocket::is_upgrade(req)) {
      if (path != "/ws" || !authorised)
        return deny(http::status::forbidden, "WebSocket refused to " + who_ + ": missing or wrong token");
      if (operators >= LiveExchange::kMaxConnections)
        return deny(http::status::service_unavailable,
                    "WebSocket refused to " + who_ + ": " + std::to_string(operators) + " connections open already");
      std::make_shared<Operator>(stream_.release_socket(), exchange_)->accept(std::move(req));
      return;
    }
    if (req.method() != http::verb::get) return deny(http::status::method_not_allowed, "");
    // no icon: said so without a console error
    if (path == "/favicon.ico") return respond(http::status::no_content, "image/x-icon", "");
    if (path != "/") return deny(http::status::not_found, "");
    if (!authorised) return deny(http::status::forbidden, "page refused to " + who_ + ": missing or wrong token");
    {
      std::lock_guard lock(exchange_->mutex);
      page = exchange_->page;
    }
    respond(http::status::ok, "text/html; charset=utf-8", std::move(page));
  }

  void deny(http::status status, const std::string& why) {
    if (!why.empty()) {
      log(why);
      std::lock_guard lock(exchange_->mutex);
      ++exchange_->refused;
    }
    respond(status, "text/plain", std::string(http::obsolete_reason(status)) + "\n");
  }

  void respond(http::status status, const char* type, std::string body) {
    auto res = std::make_shared<http::response<http::string_body>>(status, 11);
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(false);
    res->body() = std::move(body);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code, std::size_t) {
      beast::error_code ignored;
      self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  std::string who_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request_parser<http::string_body> parser_;
  std::shared_ptr<LiveExchange> exchange_;
};

}  // namespace

void serve_connection(tcp::socket socket, std::shared_ptr<LiveExchange> exchange) {
  std::make_shared<Request>(std::move(socket), std::move(exchange))->run();
}

}  // namespace motive::cli::live
