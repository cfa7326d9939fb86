// A small Foxglove WebSocket client for the tests (Boost.Beast): connects
// with or without the subprotocol, reads messages with a timeout (a read
// left pending by a timeout carries on into the next call), sends text.
#pragma once

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

namespace wns::dashboard::test {

struct WsMessage {
  bool binary = false;
  std::string data;
};

/// Fields of a Message Data frame.
struct DataFrame {
  std::uint32_t subscription_id = 0;
  std::uint64_t receive_time_ns = 0;
  std::string payload;
};

inline std::optional<DataFrame> parse_data_frame(const std::string& bytes) {
  if (bytes.size() < 13 || static_cast<unsigned char>(bytes[0]) != 0x01) return std::nullopt;
  DataFrame f;
  for (int i = 0; i < 4; ++i)
    f.subscription_id |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[1 + i])) << (8 * i);
  for (int i = 0; i < 8; ++i)
    f.receive_time_ns |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[5 + i])) << (8 * i);
  f.payload = bytes.substr(13);
  return f;
}

class FoxgloveClient {
 public:
  /// Throws boost::system::system_error when the connection or the handshake fails.
  FoxgloveClient(const std::string& host, unsigned short port, bool offer_subprotocol = true) : ws_(ioc_) {
    boost::asio::ip::tcp::resolver resolver(ioc_);
    boost::asio::connect(ws_.next_layer(), resolver.resolve(host, std::to_string(port)));
    ws_.set_option(boost::beast::websocket::stream_base::decorator(
        [offer_subprotocol](boost::beast::websocket::request_type& req) {
          if (offer_subprotocol) req.set(boost::beast::http::field::sec_websocket_protocol, "foxglove.websocket.v1");
        }));
    boost::beast::websocket::response_type response;
    ws_.handshake(response, host + ":" + std::to_string(port), "/");
    subprotocol_ = std::string(response[boost::beast::http::field::sec_websocket_protocol]);
  }

  const std::string& subprotocol() const { return subprotocol_; }

  std::optional<WsMessage> read(double timeout_s) {
    if (!reading_) {
      reading_ = true;
      ws_.async_read(buffer_, [this](boost::beast::error_code ec, std::size_t) {
        reading_ = false;
        if (ec) {
          error_ = ec;
          return;
        }
        ready_ = WsMessage{ws_.got_binary(), boost::beast::buffers_to_string(buffer_.data())};
        buffer_.consume(buffer_.size());
      });
    }
    const auto deadline =
        std::chrono::steady_clock::now() +
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_s));
    while (!ready_ && !error_ && std::chrono::steady_clock::now() < deadline) {
      ioc_.restart();
      ioc_.run_one_until(deadline);
    }
    if (error_) throw boost::system::system_error(error_);
    std::optional<WsMessage> out = std::move(ready_);
    ready_.reset();
    return out;
  }

  void send_text(const std::string& text) {
    ws_.text(true);
    ws_.write(boost::asio::buffer(text));
  }

 private:
  boost::asio::io_context ioc_;
  boost::beast::websocket::stream<boost::asio::ip::tcp::socket> ws_;
  boost::beast::flat_buffer buffer_;
  std::string subprotocol_;
  bool reading_ = false;
  std::optional<WsMessage> ready_;
  boost::beast::error_code error_;
};

}  // namespace wns::dashboard::test
