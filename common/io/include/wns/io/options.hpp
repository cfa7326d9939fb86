// Options of every input source, with defaults and units. A config parser
// (in the service) fills them; validate() returns one message per bad key,
// each naming it, e.g. "serial.baud_rate: 12345 is not a standard rate".
// Tests build the structs by hand.
#pragma once

#include "wns/io/frame_decoder.hpp"
#include "wns/io/imu_frame.hpp"
#include "wns/pdr/io/imu_readers.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace wns::io {

/// Text lines of IMU samples on a byte stream, batched into frames.
struct CsvLineOptions {
  /// generic, oxford or longmont-imu (navigine needs a whole file).
  wns::pdr::io::ImuFormat format = wns::pdr::io::ImuFormat::kGeneric;
  std::string device_id;        ///< the lines carry none; must be set
  std::size_t batch_size = 10;  ///< samples per frame, 1..10000
  std::size_t max_line_bytes = 1024;
  TimeBase time_base = TimeBase::kDeviceMonotonic;  ///< clock of the line times
  wns::pdr::io::ImuTimeOptions time;                ///< offset added on GPS time (see imu_readers.hpp)
  std::vector<std::string> validate(const std::string& prefix) const;
};

enum class Parity { kNone, kOdd, kEven };
enum class StopBits { kOne, kOnePointFive, kTwo };
enum class FlowControl { kNone, kSoftware, kHardware };
enum class SerialPayload { kProtobuf, kCsv };

struct SerialOptions {
  std::string device_path;      ///< e.g. /dev/ttyUSB0
  unsigned baud_rate = 115200;  ///< bit/s, one of the POSIX rates
  unsigned character_size = 8;  ///< data bits, 5..8
  Parity parity = Parity::kNone;
  StopBits stop_bits = StopBits::kOne;
  FlowControl flow_control = FlowControl::kNone;
  SerialPayload payload = SerialPayload::kProtobuf;
  std::size_t max_frame_bytes = kDefaultMaxFrameBytes;  ///< protobuf payload, bytes
  CsvLineOptions csv;                                   ///< csv payload
  std::vector<std::string> validate(const std::string& prefix = "serial") const;
};

struct UdpOptions {
  std::string bind_address = "127.0.0.1";  ///< IPv4 or IPv6 literal
  int port = 0;                            ///< 0: an ephemeral port
  std::size_t max_frame_bytes = kDefaultMaxFrameBytes;
  std::vector<std::string> validate(const std::string& prefix = "udp") const;
};

enum class TcpMode { kClient, kServer };

struct TcpOptions {
  TcpMode mode = TcpMode::kClient;
  std::string address = "127.0.0.1";  ///< client: peer; server: bind (IP literal)
  int port = 0;                       ///< client: 1..65535; server: 0 = ephemeral
  double reconnect_interval_s = 1.0;  ///< client: wait after a failure or close, s
  std::size_t max_connections = 16;   ///< server: simultaneous peers
  std::size_t max_frame_bytes = kDefaultMaxFrameBytes;
  std::vector<std::string> validate(const std::string& prefix = "tcp") const;
};

enum class ReplayPace {
  kRecorded,  ///< batch due when its last sample's time has elapsed / rate
  kFast,      ///< as fast as possible (one batch per io_context turn)
};

struct CsvReplayOptions {
  std::string path;
  wns::pdr::io::ImuFormat format = wns::pdr::io::ImuFormat::kGeneric;
  std::string device_id;
  ReplayPace pace = ReplayPace::kRecorded;
  double rate_multiplier = 1.0;                     ///< recorded pace x this; > 0
  std::size_t batch_size = 10;                      ///< samples per frame, 1..10000
  TimeBase time_base = TimeBase::kDeviceMonotonic;  ///< clock of the file's times
  wns::pdr::io::ImuTimeOptions time;                ///< offset added on GPS time (see imu_readers.hpp)
  std::vector<std::string> validate(const std::string& prefix = "csv_replay") const;
};

// Names used in config files; false if unknown.
bool parse_parity(const std::string& name, Parity& out);                 ///< none, odd, even
bool parse_stop_bits(const std::string& name, StopBits& out);            ///< 1, 1.5, 2
bool parse_flow_control(const std::string& name, FlowControl& out);      ///< none, software, hardware
bool parse_serial_payload(const std::string& name, SerialPayload& out);  ///< protobuf, csv
bool parse_tcp_mode(const std::string& name, TcpMode& out);              ///< client, server
bool parse_replay_pace(const std::string& name, ReplayPace& out);        ///< recorded, fast
bool parse_time_base(const std::string& name, TimeBase& out);            ///< gps-time-of-week, device-monotonic

}  // namespace wns::io
