// UDP datagrams of delimited frames on 127.0.0.1, ephemeral port.
#include "io_test_util.hpp"
#include "wns/io/frame_encoder.hpp"
#include "wns/io/udp_source.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wns::io {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;
using test::Collector;
using test::make_frame;
using test::run_until;

TEST(UdpSource, DeliversEveryFrameOfEveryDatagramAndCountsTheBadOnes) {
  asio::io_context io;
  Collector c;
  UdpSource source(io, UdpOptions{}, c.handlers());
  source.start();
  const udp::endpoint target = source.local_endpoint();
  ASSERT_TRUE(target.address().is_loopback());
  ASSERT_NE(target.port(), 0);

  udp::socket sender(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  // Two frames in one datagram.
  sender.send_to(asio::buffer(encode_frame(make_frame("w", 0, 5)) + encode_frame(make_frame("w", 1, 5, 101.0))),
                 target);
  // A frame cut short at the end of its datagram.
  const std::string cut = encode_frame(make_frame("w", 2, 5, 102.0));
  sender.send_to(asio::buffer(cut.substr(0, cut.size() - 4)), target);
  // A NaN sample, then a good frame, in one datagram.
  ImuFrame bad = make_frame("w", 3, 5, 103.0);
  bad.samples[0].t_s = std::numeric_limits<double>::quiet_NaN();
  sender.send_to(asio::buffer(encode_frame(bad) + encode_frame(make_frame("w", 4, 5, 104.0))), target);

  ASSERT_TRUE(run_until(io, [&] { return c.frames.size() >= 3 && c.errors.size() >= 2; }));
  EXPECT_EQ(c.sequences(), (std::vector<std::uint64_t>{0, 1, 4}));
  const SourceCounters n = source.counters();
  EXPECT_EQ(n.frames, 3u);
  EXPECT_EQ(n.samples, 15u);
  EXPECT_EQ(n.count(ErrorKind::kTruncated), 1u);
  EXPECT_EQ(n.count(ErrorKind::kNonFinite), 1u);
  ASSERT_GE(c.errors.size(), 1u);
  EXPECT_EQ(
      c.errors[0].place.rfind("udp 127.0.0.1:" + std::to_string(target.port()) + " datagram 2 from 127.0.0.1:", 0), 0u)
      << c.errors[0].text();
}

TEST(UdpSource, StopsPromptlyAndIgnoresLaterDatagrams) {
  asio::io_context io;
  Collector c;
  UdpSource source(io, UdpOptions{}, c.handlers());
  source.start();
  const udp::endpoint target = source.local_endpoint();
  source.stop();
  test::drain(io);
  EXPECT_TRUE(io.stopped());  // nothing left to wait for
  udp::socket sender(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  boost::system::error_code ignored;
  sender.send_to(asio::buffer(encode_frame(make_frame("w", 0, 2))), target, 0, ignored);
  io.restart();
  io.run_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(c.frames.empty());
}

TEST(UdpSource, ThrowsNamingThePlaceWhenThePortIsTaken) {
  asio::io_context io;
  Collector c;
  UdpSource first(io, UdpOptions{}, c.handlers());
  first.start();
  UdpOptions same;
  same.port = first.local_endpoint().port();
  UdpSource second(io, same, c.handlers());
  try {
    second.start();
    FAIL() << "bind to a taken port succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("udp 127.0.0.1:" + std::to_string(same.port)), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wns::io
