// IMU frames over TCP byte streams of delimited frames. As a client it
// connects to options.address:port and reconnects every
// reconnect_interval_s after a failure or a close (a connection's
// incomplete last frame counts as truncated). As a server it accepts up to
// max_connections peers at once, each with its own decoder.
#pragma once

#include "wns/io/imu_source.hpp"
#include "wns/io/options.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <memory>

namespace wns::io {

class TcpSource final : public ImuSource {
 public:
  /// options must pass validate().
  TcpSource(boost::asio::io_context& io, TcpOptions options, Handlers handlers);
  ~TcpSource() override;

  void start() override;
  void stop() override;
  SourceCounters counters() const override;
  /// Server: the listening endpoint (ephemeral port when options.port is 0).
  /// Client: the peer's endpoint.
  boost::asio::ip::tcp::endpoint endpoint() const;
  /// Connections open now.
  std::size_t open_connections() const;

  class Mode;  // client or server, in src/

 private:
  std::unique_ptr<Mode> mode_;
};

}  // namespace wns::io
