#include "wns/io/options.hpp"
#include "wns/nav/time_constants.hpp"

#include <boost/asio/ip/address.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace wns::io {
namespace {

constexpr std::size_t kMaxBatchSize = 10000;
constexpr std::size_t kMaxFrameBytesLimit = 64 * 1024 * 1024;

bool is_standard_baud(unsigned baud) {
  static constexpr std::array<unsigned, 30> kRates = {
      50,     75,     110,     134,     150,     200,     300,     600,     1200,    1800,
      2400,   4800,   9600,    19200,   38400,   57600,   115200,  230400,  460800,  500000,
      576000, 921600, 1000000, 1152000, 1500000, 2000000, 2500000, 3000000, 3500000, 4000000};
  return std::find(kRates.begin(), kRates.end(), baud) != kRates.end();
}

bool is_ip_literal(const std::string& text) {
  boost::system::error_code ec;
  boost::asio::ip::make_address(text, ec);
  return !ec;
}

void check_frame_bytes(std::size_t n, const std::string& key, std::vector<std::string>& out) {
  if (n == 0 || n > kMaxFrameBytesLimit)
    out.push_back(key + ": " + std::to_string(n) + " bytes is outside 1.." + std::to_string(kMaxFrameBytesLimit));
}

void check_batch_size(std::size_t n, const std::string& key, std::vector<std::string>& out) {
  if (n == 0 || n > kMaxBatchSize)
    out.push_back(key + ": " + std::to_string(n) + " is outside 1.." + std::to_string(kMaxBatchSize));
}

void check_time_offset(const wns::pdr::io::ImuTimeOptions& t, const std::string& key, std::vector<std::string>& out) {
  if (!(std::isfinite(t.offset_s) && std::abs(t.offset_s) <= nav::kSecondsPerWeek_s))
    out.push_back(key + ": " + std::to_string(t.offset_s) + " s is not a finite offset of at most a week");
}

void check_port(int port, int lowest, const std::string& key, std::vector<std::string>& out) {
  if (port < lowest || port > 65535)
    out.push_back(key + ": " + std::to_string(port) + " is outside " + std::to_string(lowest) + "..65535");
}

/// A config file's name of an enum value.
template <class Enum>
struct Named {
  const char* name;
  Enum value;
};

/// Sets out to the value called name in names; false, out untouched, when none is.
template <class Enum, std::size_t N>
bool parse_named(const std::string& name, const Named<Enum> (&names)[N], Enum& out) {
  for (const Named<Enum>& n : names) {
    if (name == n.name) {
      out = n.value;
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::string> CsvLineOptions::validate(const std::string& prefix) const {
  std::vector<std::string> out;
  if (format == wns::pdr::io::ImuFormat::kNavigine)
    out.push_back(prefix + ".format: navigine needs the whole file (batch spreading); use generic, oxford or "
                           "longmont-imu on a stream");
  if (!is_valid_device_id(device_id))
    out.push_back(prefix + ".device_id: '" + device_id + "' is not 1-64 of A-Z a-z 0-9 . _ : - (the lines carry none)");
  check_batch_size(batch_size, prefix + ".batch_size", out);
  if (max_line_bytes < 16)
    out.push_back(prefix + ".max_line_bytes: " + std::to_string(max_line_bytes) + " is below 16");
  check_time_offset(time, prefix + ".time_offset_s", out);
  return out;
}

std::vector<std::string> SerialOptions::validate(const std::string& prefix) const {
  std::vector<std::string> out;
  if (device_path.empty()) out.push_back(prefix + ".device_path: must be set");
  if (!is_standard_baud(baud_rate))
    out.push_back(prefix + ".baud_rate: " + std::to_string(baud_rate) + " is not a standard rate (e.g. 115200)");
  if (character_size < 5 || character_size > 8)
    out.push_back(prefix + ".character_size: " + std::to_string(character_size) + " is outside 5..8");
  check_frame_bytes(max_frame_bytes, prefix + ".max_frame_bytes", out);
  if (payload == SerialPayload::kCsv) {
    const std::vector<std::string> csv_out = csv.validate(prefix + ".csv");
    out.insert(out.end(), csv_out.begin(), csv_out.end());
  }
  return out;
}

std::vector<std::string> UdpOptions::validate(const std::string& prefix) const {
  std::vector<std::string> out;
  if (!is_ip_literal(bind_address))
    out.push_back(prefix + ".bind_address: '" + bind_address + "' is not an IP address");
  check_port(port, 0, prefix + ".port", out);
  check_frame_bytes(max_frame_bytes, prefix + ".max_frame_bytes", out);
  return out;
}

std::vector<std::string> TcpOptions::validate(const std::string& prefix) const {
  std::vector<std::string> out;
  if (!is_ip_literal(address)) out.push_back(prefix + ".address: '" + address + "' is not an IP address");
  check_port(port, mode == TcpMode::kClient ? 1 : 0, prefix + ".port", out);
  if (mode == TcpMode::kClient && !(std::isfinite(reconnect_interval_s) && reconnect_interval_s > 0.0))
    out.push_back(prefix + ".reconnect_interval_s: " + std::to_string(reconnect_interval_s) + " must be > 0");
  if (mode == TcpMode::kServer && max_connections == 0) out.push_back(prefix + ".max_connections: must be >= 1");
  check_frame_bytes(max_frame_bytes, prefix + ".max_frame_bytes", out);
  return out;
}

std::vector<std::string> CsvReplayOptions::validate(const std::string& prefix) const {
  std::vector<std::string> out;
  if (path.empty()) out.push_back(prefix + ".path: must be set");
  if (!is_valid_device_id(device_id))
    out.push_back(prefix + ".device_id: '" + device_id + "' is not 1-64 of A-Z a-z 0-9 . _ : -");
  if (!(std::isfinite(rate_multiplier) && rate_multiplier > 0.0))
    out.push_back(prefix + ".rate_multiplier: " + std::to_string(rate_multiplier) + " must be > 0");
  check_batch_size(batch_size, prefix + ".batch_size", out);
  check_time_offset(time, prefix + ".time_offset_s", out);
  return out;
}

bool parse_parity(const std::string& name, Parity& out) {
  static constexpr Named<Parity> kNames[] = {{"none", Parity::kNone}, {"odd", Parity::kOdd}, {"even", Parity::kEven}};
  return parse_named(name, kNames, out);
}

bool parse_stop_bits(const std::string& name, StopBits& out) {
  static constexpr Named<StopBits> kNames[] = {
      {"1", StopBits::kOne}, {"1.5", StopBits::kOnePointFive}, {"2", StopBits::kTwo}};
  return parse_named(name, kNames, out);
}

bool parse_flow_control(const std::string& name, FlowControl& out) {
  static constexpr Named<FlowControl> kNames[] = {
      {"none", FlowControl::kNone}, {"software", FlowControl::kSoftware}, {"hardware", FlowControl::kHardware}};
  return parse_named(name, kNames, out);
}

bool parse_serial_payload(const std::string& name, SerialPayload& out) {
  static constexpr Named<SerialPayload> kNames[] = {{"protobuf", SerialPayload::kProtobuf},
                                                    {"csv", SerialPayload::kCsv}};
  return parse_named(name, kNames, out);
}

bool parse_tcp_mode(const std::string& name, TcpMode& out) {
  static constexpr Named<TcpMode> kNames[] = {{"client", TcpMode::kClient}, {"server", TcpMode::kServer}};
  return parse_named(name, kNames, out);
}

bool parse_replay_pace(const std::string& name, ReplayPace& out) {
  static constexpr Named<ReplayPace> kNames[] = {{"recorded", ReplayPace::kRecorded}, {"fast", ReplayPace::kFast}};
  return parse_named(name, kNames, out);
}

bool parse_time_base(const std::string& name, TimeBase& out) {
  static constexpr Named<TimeBase> kNames[] = {{"gps-time-of-week", TimeBase::kGpsTimeOfWeek},
                                               {"device-monotonic", TimeBase::kDeviceMonotonic}};
  return parse_named(name, kNames, out);
}

}  // namespace wns::io
