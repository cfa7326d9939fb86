#include "server.hpp"

#include "hub.hpp"
#include "ws_session.hpp"

#include "wns/service/log.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace wns::dashboard {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

std::vector<std::uint32_t> Server::Hub::channel_ids() const {
  std::vector<std::uint32_t> ids;
  for (const Channel& c : channels) ids.push_back(c.id);
  return ids;
}

ServerStats Server::Hub::stats() const {
  ServerStats s;
  s.clients = clients;
  s.clients_total = clients_total;
  s.published = published;
  s.frames_sent = frames_sent;
  s.frames_dropped = frames_dropped;
  s.bad_requests = bad_requests;
  s.http_requests = http_requests;
  return s;
}

namespace {

/// True when the comma-separated Sec-WebSocket-Protocol list offers ours.
bool offers_subprotocol(const http::request<http::string_body>& req) {
  const auto field = req[http::field::sec_websocket_protocol];
  std::string_view list(field.data(), field.size());
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    std::string_view token = list.substr(0, comma);
    while (!token.empty() && (token.front() == ' ' || token.front() == '\t')) token.remove_prefix(1);
    while (!token.empty() && (token.back() == ' ' || token.back() == '\t')) token.remove_suffix(1);
    if (token == kSubprotocol) return true;
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return false;
}

std::string stats_json(const ServerStats& s) {
  return nlohmann::json{{"clients", s.clients},
                        {"clients_total", s.clients_total},
                        {"published", s.published},
                        {"frames_sent", s.frames_sent},
                        {"frames_dropped", s.frames_dropped},
                        {"bad_requests", s.bad_requests},
                        {"http_requests", s.http_requests}}
      .dump();
}

/// One HTTP request: the page, the counters, or the WebSocket upgrade.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, std::shared_ptr<Server::Hub> hub)
      : stream_(std::move(socket)), hub_(std::move(hub)) {}

  void run() {
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, request_, beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

 private:
  void on_read(beast::error_code ec, std::size_t /*bytes*/) {
    if (ec) return;
    ++hub_->http_requests;
    if (websocket::is_upgrade(request_)) {
      if (!offers_subprotocol(request_)) {
        ++hub_->bad_requests;
        respond(http::status::bad_request, "text/plain",
                std::string("WebSocket clients must offer the subprotocol ") + kSubprotocol + "\n");
        return;
      }
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), hub_)->run(std::move(request_));
      return;
    }
    if (request_.method() != http::verb::get) {
      ++hub_->bad_requests;
      respond(http::status::method_not_allowed, "text/plain", "only GET\n");
      return;
    }
    std::string_view target(request_.target().data(), request_.target().size());
    target = target.substr(0, target.find('?'));
    if (target == "/" || target == "/index.html") {
      respond(http::status::ok, "text/html; charset=utf-8", hub_->page_html);
    } else if (target == "/stats") {
      respond(http::status::ok, "application/json", stats_json(hub_->stats()) + "\n");
    } else {
      respond(http::status::not_found, "text/plain", "not found\n");
    }
  }

  void respond(http::status status, const char* content_type, std::string body) {
    response_.result(status);
    response_.version(request_.version());
    response_.set(http::field::server, "wns-dashboard");
    response_.set(http::field::content_type, content_type);
    response_.set(http::field::cache_control, "no-store");
    response_.keep_alive(false);
    response_.body() = std::move(body);
    response_.prepare_payload();
    http::async_write(stream_, response_, [self = shared_from_this()](beast::error_code, std::size_t) {
      beast::error_code ignored;
      self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  http::response<http::string_body> response_;
  std::shared_ptr<Server::Hub> hub_;
};

}  // namespace

struct Server::Impl {
  std::shared_ptr<Hub> hub = std::make_shared<Hub>();
  asio::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::thread thread;
  unsigned short port = 0;

  void accept_next() {
    acceptor.async_accept(asio::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
      if (!ec) std::make_shared<HttpSession>(std::move(socket), hub)->run();
      if (acceptor.is_open()) accept_next();
    });
  }
};

Server::Server(ServerOptions options, std::vector<Channel> channels, std::string page_html)
    : impl_(std::make_unique<Impl>()) {
  impl_->hub->options = std::move(options);
  impl_->hub->channels = std::move(channels);
  impl_->hub->page_html = std::move(page_html);
  impl_->hub->session_id = std::to_string(
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

Server::~Server() { stop(); }

void Server::start() {
  const ServerOptions& o = impl_->hub->options;
  const std::string where = o.address + ":" + std::to_string(o.port);
  beast::error_code ec;
  const auto address = asio::ip::make_address(o.address, ec);
  if (ec) throw std::runtime_error("dashboard.address \"" + o.address + "\" is not an IP address");
  const tcp::endpoint endpoint(address, o.port);
  tcp::acceptor& a = impl_->acceptor;
  a.open(endpoint.protocol(), ec);
  if (!ec) a.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(endpoint, ec);
  if (!ec) a.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error("cannot listen on " + where + ": " + ec.message());
  impl_->port = a.local_endpoint().port();
  impl_->accept_next();
  impl_->thread = std::thread([this] { impl_->ioc.run(); });
}

void Server::stop() {
  if (!impl_->thread.joinable()) return;
  asio::post(impl_->ioc, [this] {
    beast::error_code ignored;
    impl_->acceptor.close(ignored);
  });
  impl_->ioc.stop();
  impl_->thread.join();
}

unsigned short Server::port() const { return impl_->port; }

void Server::publish(std::uint32_t channel_id, const std::string& key, const std::string& payload,
                     std::uint64_t receive_time_ns) {
  Hub& hub = *impl_->hub;
  ++hub.published;
  std::lock_guard<std::mutex> lock(hub.mutex);
  hub.latest[channel_id][key] = LatestMessage{payload, receive_time_ns};
  auto& sessions = hub.sessions;
  for (auto it = sessions.begin(); it != sessions.end();) {
    if (auto s = it->lock()) {
      s->offer(channel_id, payload, receive_time_ns);
      ++it;
    } else {
      it = sessions.erase(it);
    }
  }
}

void TrackHistory::add(const std::string& point_json, std::uint64_t t_ns, std::size_t limit) {
  const std::uint64_t index = seen++;
  receive_time_ns = t_ns;
  if (index % stride != 0) return;
  points.push_back(point_json);
  if (points.size() <= std::max<std::size_t>(limit, 2)) return;
  // Full: keep the points at even positions (every 2 stride-th since the first), double the stride.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); i += 2, ++kept) {
    if (kept != i) points[kept] = std::move(points[i]);
  }
  points.resize(kept);
  stride *= 2;
}

std::string history_frame_json(const std::string& key, const TrackHistory& h) {
  nlohmann::json head = {{"device_id", key}, {"points_seen", h.seen}, {"stride", h.stride}};
  std::string out = head.dump();
  out.pop_back();  // the closing brace: the points follow as they were given
  out += ",\"points\":[";
  for (std::size_t i = 0; i < h.points.size(); ++i) {
    if (i > 0) out += ',';
    out += h.points[i];
  }
  out += "]}";
  return out;
}

bool Server::Hub::is_history_channel(std::uint32_t channel_id) const {
  const auto& h = options.history_channels;
  return std::find(h.begin(), h.end(), channel_id) != h.end();
}

void Server::add_history(std::uint32_t channel_id, const std::string& key, const std::string& point_json,
                         std::uint64_t receive_time_ns) {
  Hub& hub = *impl_->hub;
  if (!hub.is_history_channel(channel_id) || hub.options.history_points == 0) return;
  std::lock_guard<std::mutex> lock(hub.mutex);
  hub.history[channel_id][key].add(point_json, receive_time_ns, hub.options.history_points);
}

ServerStats Server::stats() const { return impl_->hub->stats(); }

}  // namespace wns::dashboard
