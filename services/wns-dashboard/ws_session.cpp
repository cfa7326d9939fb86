#include "ws_session.hpp"

#include "wns/service/log.hpp"

#include <boost/asio/post.hpp>

namespace wns::dashboard {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;

namespace {
constexpr std::size_t kMaxClientMessageBytes = 1 << 20;
constexpr std::uint64_t kErrorsLoggedPerClient = 10;  // then at debug level, still counted
}  // namespace

WsSession::WsSession(asio::ip::tcp::socket socket, std::shared_ptr<Server::Hub> hub)
    : ws_(std::move(socket)),
      hub_(std::move(hub)),
      queue_(hub_->options.client_queue_frames),
      subscriptions_(hub_->channel_ids()) {}

void WsSession::run(http::request<http::string_body> request) {
  upgrade_request_ = std::move(request);
  beast::error_code ec;
  const auto peer = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
  peer_ = ec ? std::string("?") : peer.address().to_string() + ":" + std::to_string(peer.port());
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
    res.set(http::field::sec_websocket_protocol, kSubprotocol);
    res.set(http::field::server, "wns-dashboard");
  }));
  ws_.read_message_max(kMaxClientMessageBytes);
  ws_.async_accept(upgrade_request_, beast::bind_front_handler(&WsSession::on_accept, shared_from_this()));
}

void WsSession::on_accept(beast::error_code ec) {
  if (ec) {
    service::log_debug("WebSocket handshake with " + peer_ + " failed: " + ec.message());
    return;
  }
  std::lock_guard<std::mutex> hub_lock(hub_->mutex);
  hub_->sessions.push_back(weak_from_this());
  ++hub_->clients;
  ++hub_->clients_total;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    queue_.push_control(server_info_json(hub_->options.name, hub_->session_id));
    queue_.push_control(advertise_json(hub_->channels));
    kick_writer();
  }
  service::log_info("client " + peer_ + " connected");
  read_next();
}

void WsSession::read_next() {
  ws_.async_read(read_buffer_, beast::bind_front_handler(&WsSession::on_read, shared_from_this()));
}

void WsSession::on_read(beast::error_code ec, std::size_t bytes) {
  if (ec) {
    close(ec == websocket::error::closed ? "closed" : ec.message());
    return;
  }
  const bool text = ws_.got_text();
  const std::string message = text ? beast::buffers_to_string(read_buffer_.data()) : std::string();
  read_buffer_.consume(read_buffer_.size());
  {
    std::lock_guard<std::mutex> hub_lock(hub_->mutex);  // the latest messages for new subscriptions
    std::lock_guard<std::mutex> lock(mutex_);
    ClientSubscriptions::Outcome out = text ? subscriptions_.handle_text(message) : subscriptions_.handle_binary(bytes);
    for (std::string& reply : out.replies) queue_.push_control(std::move(reply));
    for (std::uint32_t id : out.unsubscribed) queue_.remove_subscription(id);
    // A client that joins late gets each key's history before the latest frames and the live ones, so that
    // whatever it has drawn of a wearer already starts at the history's first point.
    for (const auto& [id, channel] : out.subscribed) {
      if (!hub_->is_history_channel(channel)) continue;
      for (const auto& [key, h] : hub_->history[channel]) {
        if (queue_.push_data(id, message_data_frame(id, h.receive_time_ns, history_frame_json(key, h))))
          ++hub_->frames_dropped;
      }
    }
    for (const auto& [id, channel] : out.subscribed) {
      if (hub_->is_history_channel(channel)) continue;
      const auto it = hub_->latest.find(channel);
      if (it == hub_->latest.end()) continue;
      for (const auto& [key, m] : it->second) {
        if (queue_.push_data(id, message_data_frame(id, m.receive_time_ns, m.payload))) ++hub_->frames_dropped;
      }
    }
    if (out.errors > 0) {
      hub_->bad_requests += out.errors;
      errors_logged_ += out.errors;
      const std::string line = "client " + peer_ + ": " + std::to_string(out.errors) + " bad request(s) in a " +
                               (text ? "text" : "binary") + " message of " + std::to_string(bytes) + " bytes";
      if (errors_logged_ <= kErrorsLoggedPerClient) {
        service::log_warn(line);
      } else {
        service::log_debug(line);
      }
    }
    kick_writer();
  }
  read_next();
}

void WsSession::offer(std::uint32_t channel_id, const std::string& payload, std::uint64_t receive_time_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!open_) return;
  const auto id = subscriptions_.subscription_of(channel_id);
  if (!id) return;
  if (queue_.push_data(*id, message_data_frame(*id, receive_time_ns, payload))) ++hub_->frames_dropped;
  kick_writer();
}

void WsSession::kick_writer() {
  if (writing_ || !open_ || queue_.size() == 0) return;
  writing_ = true;
  asio::post(ws_.get_executor(), beast::bind_front_handler(&WsSession::write_next, shared_from_this()));
}

void WsSession::write_next() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<OutFrame> next = open_ ? queue_.pop() : std::nullopt;
    if (!next) {
      writing_ = false;
      return;
    }
    current_ = std::move(*next);
  }
  ws_.binary(current_.binary);
  ws_.async_write(asio::buffer(current_.bytes), beast::bind_front_handler(&WsSession::on_write, shared_from_this()));
}

void WsSession::on_write(beast::error_code ec, std::size_t /*bytes*/) {
  if (ec) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      writing_ = false;
    }
    close("write failed: " + ec.message());
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);  // ends the pending read too
    return;
  }
  ++hub_->frames_sent;
  write_next();
}

void WsSession::close(const std::string& why) {
  std::uint64_t dropped = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!open_) return;
    open_ = false;
    dropped = queue_.dropped();
  }
  --hub_->clients;
  service::log_info("client " + peer_ + " left (" + why + "), " + std::to_string(dropped) +
                    " data frames dropped for it");
}

}  // namespace wns::dashboard
