// One Foxglove WebSocket client: the handshake with the subprotocol, the
// read loop handing text ops to ClientSubscriptions, and a single writer
// draining the client's FrameQueue (all on the session's strand; offer() may
// be called from any thread).
#pragma once

#include "foxglove.hpp"
#include "frame_queue.hpp"
#include "hub.hpp"

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <memory>
#include <mutex>

namespace wns::dashboard {

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(boost::asio::ip::tcp::socket socket, std::shared_ptr<Server::Hub> hub);

  /// Accepts the upgrade request (already read) and starts the session.
  void run(boost::beast::http::request<boost::beast::http::string_body> request);

  /// A message on a channel; queued if this client subscribed to it. Called
  /// with the hub's mutex held.
  void offer(std::uint32_t channel_id, const std::string& payload, std::uint64_t receive_time_ns);

 private:
  void on_accept(boost::beast::error_code ec);
  void read_next();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void kick_writer();  // with mutex_ held
  void write_next();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void close(const std::string& why);

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer read_buffer_;
  boost::beast::http::request<boost::beast::http::string_body> upgrade_request_;
  std::shared_ptr<Server::Hub> hub_;
  std::string peer_;

  std::mutex mutex_;  // guards everything below
  FrameQueue queue_;
  ClientSubscriptions subscriptions_;
  bool writing_ = false;
  bool open_ = false;
  std::uint64_t errors_logged_ = 0;
  OutFrame current_;  // the frame being written (owned by the writer while writing_)
};

}  // namespace wns::dashboard
