// IMU frames from UDP datagrams, each holding one or more whole delimited
// frames (a frame cut at the end of a datagram counts as truncated).
#pragma once

#include "wns/io/frame_decoder.hpp"
#include "wns/io/imu_source.hpp"
#include "wns/io/options.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include <vector>

namespace wns::io {

class UdpSource final : public ImuSource {
 public:
  /// options must pass validate().
  UdpSource(boost::asio::io_context& io, UdpOptions options, Handlers handlers);
  ~UdpSource() override;

  void start() override;
  void stop() override;
  SourceCounters counters() const override { return outlet_.counters(); }
  /// The bound endpoint (its port is the ephemeral one when options.port is 0).
  boost::asio::ip::udp::endpoint local_endpoint() const { return local_; }

 private:
  void receive();

  UdpOptions options_;
  Outlet outlet_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint local_;
  boost::asio::ip::udp::endpoint sender_;
  std::vector<std::uint8_t> buffer_;
  std::string place_;
  FrameDecoder decoder_;
  std::uint64_t datagrams_ = 0;
  bool running_ = false;
  Liveness liveness_;
};

}  // namespace wns::io
