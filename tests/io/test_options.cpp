// Every options struct names the bad key in its validation messages.
#include "wns/io/options.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wns::io {
namespace {

bool names(const std::vector<std::string>& messages, const std::string& key) {
  for (const std::string& m : messages)
    if (m.rfind(key + ":", 0) == 0) return true;
  return false;
}

TEST(Options, DefaultsNeedOnlyTheRequiredKeys) {
  SerialOptions serial;
  serial.device_path = "/dev/ttyUSB0";
  EXPECT_TRUE(serial.validate().empty());
  EXPECT_TRUE(UdpOptions{}.validate().empty());
  TcpOptions server;
  server.mode = TcpMode::kServer;
  EXPECT_TRUE(server.validate().empty());
  CsvReplayOptions replay;
  replay.path = "walk.csv";
  replay.device_id = "w1";
  EXPECT_TRUE(replay.validate().empty());
}

TEST(Options, SerialNamesEachBadKey) {
  SerialOptions o;
  o.baud_rate = 12345;
  o.character_size = 9;
  o.max_frame_bytes = 0;
  o.payload = SerialPayload::kCsv;
  o.csv.format = wns::pdr::io::ImuFormat::kNavigine;
  o.csv.batch_size = 0;
  const auto m = o.validate();
  EXPECT_TRUE(names(m, "serial.device_path"));
  EXPECT_TRUE(names(m, "serial.baud_rate"));
  EXPECT_TRUE(names(m, "serial.character_size"));
  EXPECT_TRUE(names(m, "serial.max_frame_bytes"));
  EXPECT_TRUE(names(m, "serial.csv.format"));
  EXPECT_TRUE(names(m, "serial.csv.device_id"));
  EXPECT_TRUE(names(m, "serial.csv.batch_size"));
  EXPECT_EQ(m.size(), 7u);
}

TEST(Options, UdpAndTcpNameBadAddressesAndPorts) {
  UdpOptions udp;
  udp.bind_address = "localhost";  // literals only
  udp.port = 70000;
  const auto u = udp.validate("inputs.udp");
  EXPECT_TRUE(names(u, "inputs.udp.bind_address"));
  EXPECT_TRUE(names(u, "inputs.udp.port"));

  TcpOptions client;  // port 0 is no peer
  client.reconnect_interval_s = std::nan("");
  const auto t = client.validate();
  EXPECT_TRUE(names(t, "tcp.port"));
  EXPECT_TRUE(names(t, "tcp.reconnect_interval_s"));

  TcpOptions server;
  server.mode = TcpMode::kServer;
  server.max_connections = 0;
  EXPECT_TRUE(names(server.validate(), "tcp.max_connections"));
}

TEST(Options, ReplayNamesBadRateBatchAndDevice) {
  CsvReplayOptions o;
  o.path = "walk.csv";
  o.device_id = "has space";
  o.rate_multiplier = 0.0;
  o.batch_size = 20000;
  const auto m = o.validate();
  EXPECT_TRUE(names(m, "csv_replay.device_id"));
  EXPECT_TRUE(names(m, "csv_replay.rate_multiplier"));
  EXPECT_TRUE(names(m, "csv_replay.batch_size"));
  EXPECT_EQ(m.size(), 3u);
}

TEST(Options, ParsesTheConfigNamesOfEveryEnum) {
  Parity p{};
  EXPECT_TRUE(parse_parity("even", p));
  EXPECT_EQ(p, Parity::kEven);
  StopBits s{};
  EXPECT_TRUE(parse_stop_bits("1.5", s));
  EXPECT_EQ(s, StopBits::kOnePointFive);
  FlowControl f{};
  EXPECT_TRUE(parse_flow_control("hardware", f));
  SerialPayload sp{};
  EXPECT_TRUE(parse_serial_payload("csv", sp));
  TcpMode m{};
  EXPECT_TRUE(parse_tcp_mode("server", m));
  ReplayPace r{};
  EXPECT_TRUE(parse_replay_pace("fast", r));
  TimeBase t{};
  EXPECT_TRUE(parse_time_base("gps-time-of-week", t));
  EXPECT_FALSE(parse_parity("mark", p));
  EXPECT_FALSE(parse_replay_pace("slow", r));
}

}  // namespace
}  // namespace wns::io
