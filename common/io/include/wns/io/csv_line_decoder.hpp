// Streaming decoder of IMU text lines (one sample per line, formats of
// wns_pdr's readers) into frames of batch_size samples. A line that does not
// parse, holds a non-finite value or goes back in time is rejected and
// counted; the next line goes on. Formats with absolute times (longmont-imu)
// give each frame its GPS week, a frame never spanning two. finish()
// delivers the last partial batch and reports an unterminated last line as
// truncated.
#pragma once

#include "wns/io/csv_batcher.hpp"
#include "wns/io/options.hpp"
#include "wns/io/outlet.hpp"

#include <cstdint>
#include <string>

namespace wns::io {

class CsvLineDecoder {
 public:
  /// options must pass validate(); place prefixes errors ("serial /dev/ttyUSB0").
  CsvLineDecoder(std::string place, CsvLineOptions options, Outlet& outlet);

  void feed(const std::uint8_t* data, std::size_t size);
  void feed(const std::string& bytes);
  void finish();

 private:
  void line(const std::string& text);
  void reject(std::uint64_t line_number, ErrorKind kind, const std::string& message);
  void flush();
  /// Hands the batcher's frames to the outlet.
  CsvBatcher::Sink to_outlet();

  std::string place_;
  CsvLineOptions options_;
  Outlet& outlet_;
  std::string partial_;
  bool overlong_ = false;  ///< dropping the rest of a too-long line
  std::uint64_t line_number_ = 0;
  CsvBatcher batcher_;
};

}  // namespace wns::io
