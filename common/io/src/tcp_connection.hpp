// One TCP byte stream read into its own frame decoder (internal).
#pragma once

#include "wns/io/frame_decoder.hpp"

#include <boost/asio/ip/tcp.hpp>

#include <array>
#include <functional>
#include <memory>

namespace wns::io {

class TcpConnection : public std::enable_shared_from_this<TcpConnection> {
 public:
  /// Called once when the peer closes or a read fails (not after close()).
  using Closed = std::function<void(TcpConnection& connection, const std::string& why)>;

  TcpConnection(boost::asio::ip::tcp::socket socket, std::string place, std::size_t max_frame_bytes, Outlet& outlet,
                std::weak_ptr<char> alive, Closed on_closed);
  void start();
  void close();
  const std::string& place() const { return place_; }

 private:
  void read();

  boost::asio::ip::tcp::socket socket_;
  std::string place_;
  Outlet& outlet_;
  FrameDecoder decoder_;
  std::weak_ptr<char> alive_;
  Closed on_closed_;
  std::array<std::uint8_t, 4096> buffer_{};
  bool open_ = true;
};

}  // namespace wns::io
