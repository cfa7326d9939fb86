// IMU frames from a serial port (or a pseudo-terminal): delimited Protobuf
// frames or CSV text lines, as SerialOptions::payload says. When the port
// reports end of data or a read error, what is buffered is decoded (an
// incomplete last frame or line counts as truncated), a transport error is
// reported and on_end is called.
#pragma once

#include "wns/io/csv_line_decoder.hpp"
#include "wns/io/frame_decoder.hpp"
#include "wns/io/imu_source.hpp"
#include "wns/io/options.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>

#include <array>
#include <memory>

namespace wns::io {

class SerialSource final : public ImuSource {
 public:
  /// options must pass validate().
  SerialSource(boost::asio::io_context& io, SerialOptions options, Handlers handlers);
  ~SerialSource() override;

  void start() override;
  void stop() override;
  SourceCounters counters() const override { return outlet_.counters(); }

 private:
  void read();
  void close_stream(const std::string& why);

  SerialOptions options_;
  std::string place_;
  Outlet outlet_;
  boost::asio::serial_port port_;
  std::unique_ptr<FrameDecoder> frames_;
  std::unique_ptr<CsvLineDecoder> lines_;
  std::array<std::uint8_t, 4096> buffer_{};
  bool running_ = false;
  Liveness liveness_;
};

}  // namespace wns::io
