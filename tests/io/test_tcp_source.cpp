// TCP on 127.0.0.1 with ephemeral ports: a server with several peers, each
// with its own decoder; a client that reconnects when its server comes back.
#include "io_test_util.hpp"
#include "wns/io/frame_encoder.hpp"
#include "wns/io/tcp_source.hpp"

#include <gtest/gtest.h>

#include <boost/asio/write.hpp>

namespace wns::io {
namespace {

namespace asio = boost::asio;
using asio::ip::tcp;
using test::Collector;
using test::make_frame;
using test::run_until;

const asio::ip::address kLoopback = asio::ip::make_address("127.0.0.1");

TcpOptions server_options() {
  TcpOptions o;
  o.mode = TcpMode::kServer;
  return o;
}

TEST(TcpSource, ServerDecodesEachPeerSeparately) {
  asio::io_context io;
  Collector c;
  TcpSource source(io, server_options(), c.handlers());
  source.start();
  const tcp::endpoint server = source.endpoint();
  ASSERT_NE(server.port(), 0);

  // Two peers; each sends half of a frame, then the other half, so only
  // per-peer decoders can reassemble them.
  tcp::socket a(io), b(io);
  a.connect(server);
  b.connect(server);
  const std::string fa = encode_frame(make_frame("wearer-a", 0, 8));
  const std::string fb = encode_frame(make_frame("wearer-b", 0, 8));
  asio::write(a, asio::buffer(fa.substr(0, 10)));
  asio::write(b, asio::buffer(fb.substr(0, 10)));
  ASSERT_TRUE(run_until(io, [&] { return source.counters().bytes >= 20; }));
  asio::write(a, asio::buffer(fa.substr(10)));
  asio::write(b, asio::buffer(fb.substr(10)));
  ASSERT_TRUE(run_until(io, [&] { return c.frames.size() >= 2; }));
  EXPECT_TRUE(c.errors.empty());
  EXPECT_EQ(source.counters().connections, 2u);
  EXPECT_EQ(source.open_connections(), 2u);

  // A peer that leaves inside a frame: truncated, counted, the other goes on.
  asio::write(a, asio::buffer(fa.substr(0, 7)));
  a.close();
  ASSERT_TRUE(run_until(io, [&] { return source.counters().count(ErrorKind::kTruncated) == 1; }));
  asio::write(b, asio::buffer(encode_frame(make_frame("wearer-b", 1, 8, 101.0))));
  ASSERT_TRUE(run_until(io, [&] { return c.frames.size() >= 3; }));
  EXPECT_EQ(c.frames[2].device_id, "wearer-b");
  EXPECT_EQ(source.open_connections(), 1u);
  source.stop();
  EXPECT_EQ(source.open_connections(), 0u);
}

TEST(TcpSource, ServerRefusesPeersBeyondMaxConnections) {
  asio::io_context io;
  Collector c;
  TcpOptions o = server_options();
  o.max_connections = 1;
  TcpSource source(io, o, c.handlers());
  source.start();
  tcp::socket a(io), b(io);
  a.connect(source.endpoint());
  ASSERT_TRUE(run_until(io, [&] { return source.open_connections() == 1; }));
  b.connect(source.endpoint());
  ASSERT_TRUE(run_until(io, [&] { return source.counters().count(ErrorKind::kTransport) == 1; }));
  EXPECT_EQ(source.open_connections(), 1u);
  EXPECT_NE(c.errors.at(0).message.find("max_connections"), std::string::npos);
}

// A minimal device: accepts one connection, writes frames, closes.
struct FakeDevice {
  explicit FakeDevice(asio::io_context& io, unsigned short port = 0) : acceptor(io) {
    const tcp::endpoint at(kLoopback, port);
    acceptor.open(at.protocol());
    acceptor.set_option(asio::socket_base::reuse_address(true));
    acceptor.bind(at);
    acceptor.listen();
  }
  void serve(std::string bytes) {
    acceptor.async_accept([this, bytes = std::move(bytes)](const boost::system::error_code& ec, tcp::socket s) {
      if (ec) return;
      peer = std::make_unique<tcp::socket>(std::move(s));
      asio::write(*peer, asio::buffer(bytes));
    });
  }
  unsigned short port() const { return acceptor.local_endpoint().port(); }
  tcp::acceptor acceptor;
  std::unique_ptr<tcp::socket> peer;
};

TEST(TcpSource, ClientReconnectsAfterTheServerGoesAwayAndComesBack) {
  asio::io_context io;
  Collector c;
  auto device = std::make_unique<FakeDevice>(io);
  const unsigned short port = device->port();
  device->serve(encode_frame(make_frame("w", 0, 4)) + encode_frame(make_frame("w", 1, 4, 101.0)));

  TcpOptions o;
  o.port = port;
  o.reconnect_interval_s = 0.02;
  TcpSource source(io, o, c.handlers());
  source.start();
  ASSERT_TRUE(run_until(io, [&] { return c.frames.size() == 2; }));
  EXPECT_EQ(source.counters().connections, 1u);

  // The server goes away: the client sees the close and fails to reconnect.
  device.reset();
  ASSERT_TRUE(run_until(
      io, [&] { return source.open_connections() == 0 && source.counters().count(ErrorKind::kTransport) >= 2; }));
  io.run_for(std::chrono::milliseconds(100));  // several refused attempts
  const std::uint64_t transport_errors = source.counters().count(ErrorKind::kTransport);
  EXPECT_EQ(transport_errors, 2u) << "one 'closed' and one 'connect' report per outage";

  // It comes back on the same port: the client reconnects and frames flow.
  device = std::make_unique<FakeDevice>(io, port);
  device->serve(encode_frame(make_frame("w", 2, 4, 102.0)));
  ASSERT_TRUE(run_until(io, [&] { return c.frames.size() == 3; }));
  EXPECT_EQ(c.sequences(), (std::vector<std::uint64_t>{0, 1, 2}));
  EXPECT_EQ(source.counters().connections, 2u);
  EXPECT_EQ(source.counters().reconnects, 1u);
  EXPECT_EQ(source.counters().rejected(), 0u);
}

TEST(TcpSource, StopCancelsAPendingReconnectAtOnce) {
  asio::io_context io;
  Collector c;
  unsigned short port = 0;
  {
    FakeDevice probe(io);  // find a free port, then free it
    port = probe.port();
  }
  TcpOptions o;
  o.port = port;
  o.reconnect_interval_s = 60.0;
  TcpSource source(io, o, c.handlers());
  source.start();
  ASSERT_TRUE(run_until(io, [&] { return source.counters().count(ErrorKind::kTransport) == 1; }));
  source.stop();
  test::drain(io);
  EXPECT_TRUE(io.stopped()) << "the 60 s reconnect timer is still pending";
}

}  // namespace
}  // namespace wns::io
