// The serial source through a pseudo-terminal pair: the test writes to the
// master side as a device would; the source opens the slave by its name.
#include "io_test_util.hpp"
#include "wns/io/frame_encoder.hpp"
#include "wns/io/serial_source.hpp"

#include <gtest/gtest.h>

#include <pty.h>
#include <unistd.h>

#include <limits>

namespace wns::io {
namespace {

namespace asio = boost::asio;
using test::Collector;
using test::make_frame;
using test::run_until;

class PseudoTerminal {
 public:
  PseudoTerminal() {
    char name[256] = {};
    if (openpty(&master_, &slave_, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
    slave_name_ = name;
  }
  ~PseudoTerminal() {
    close_slave();
    close_master();
  }
  const std::string& slave_name() const { return slave_name_; }
  /// Once the source has the slave open, the test's own copy can go.
  void close_slave() {
    if (slave_ >= 0) ::close(slave_);
    slave_ = -1;
  }
  /// The device goes away: the slave side then reads end of data (EIO).
  void close_master() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }
  void write(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) throw std::runtime_error("write to pty master failed");
      done += static_cast<std::size_t>(n);
    }
  }

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string slave_name_;
};

SerialOptions options_for(const PseudoTerminal& pty) {
  SerialOptions o;
  o.device_path = pty.slave_name();
  o.baud_rate = 921600;
  return o;
}

TEST(SerialSource, DecodesProtobufFramesAndCountsATruncatedEnd) {
  asio::io_context io;
  PseudoTerminal pty;
  Collector c;
  SerialOptions o = options_for(pty);
  ASSERT_TRUE(o.validate().empty());
  SerialSource source(io, o, c.handlers());
  source.start();
  pty.close_slave();

  ImuFrame bad = make_frame("w", 1, 5, 101.0);
  bad.samples[4].gyro_radps.z() = std::numeric_limits<double>::infinity();
  const std::string last = encode_frame(make_frame("w", 3, 5, 103.0));
  pty.write(encode_frame(make_frame("w", 0, 5)) + encode_frame(bad) + encode_frame(make_frame("w", 2, 5, 102.0)) +
            last.substr(0, last.size() - 6));
  ASSERT_TRUE(run_until(io, [&] { return c.frames.size() == 2; }));
  EXPECT_EQ(c.sequences(), (std::vector<std::uint64_t>{0, 2}));

  pty.close_master();
  ASSERT_TRUE(run_until(io, [&] { return c.ends == 1; }));
  const SourceCounters n = source.counters();
  EXPECT_EQ(n.frames, 2u);
  EXPECT_EQ(n.count(ErrorKind::kNonFinite), 1u);
  EXPECT_EQ(n.count(ErrorKind::kTruncated), 1u);
  EXPECT_EQ(n.count(ErrorKind::kTransport), 1u);  // the read that ended the stream
  EXPECT_EQ(n.bytes_discarded, last.size() - 6);
  EXPECT_EQ(c.errors.at(0).place.rfind("serial " + pty.slave_name() + " frame 2", 0), 0u) << c.errors.at(0).text();
}

TEST(SerialSource, DecodesCsvLinesWhenThePayloadIsText) {
  asio::io_context io;
  PseudoTerminal pty;
  Collector c;
  SerialOptions o = options_for(pty);
  o.payload = SerialPayload::kCsv;
  o.csv.device_id = "belt-3";
  o.csv.batch_size = 2;
  ASSERT_TRUE(o.validate().empty());
  SerialSource source(io, o, c.handlers());
  source.start();
  pty.close_slave();
  pty.write("1.00,0,0,9.8\n1.01,0,0,inf\n1.02,0,0,9.8\n1.03,0,0,9.8\n1.04,0,");
  ASSERT_TRUE(run_until(io, [&] { return c.frames.size() == 1; }));
  pty.close_master();
  ASSERT_TRUE(run_until(io, [&] { return c.ends == 1; }));
  ASSERT_EQ(c.frames.size(), 2u);  // the partial batch arrives at the end
  EXPECT_EQ(c.frames[0].device_id, "belt-3");
  EXPECT_EQ(c.frames[0].samples.size(), 2u);
  EXPECT_EQ(c.frames[1].samples.size(), 1u);
  EXPECT_EQ(source.counters().count(ErrorKind::kNonFinite), 1u);
  EXPECT_EQ(source.counters().count(ErrorKind::kTruncated), 1u);
}

TEST(SerialSource, StopIsPromptAndCallsNoHandlerAfterwards) {
  asio::io_context io;
  PseudoTerminal pty;
  Collector c;
  SerialSource source(io, options_for(pty), c.handlers());
  source.start();
  source.stop();
  pty.write(encode_frame(make_frame("w", 0, 5)));
  test::drain(io);
  EXPECT_TRUE(io.stopped());
  EXPECT_TRUE(c.frames.empty());
  EXPECT_EQ(c.ends, 0);
}

TEST(SerialSource, ThrowsNamingTheDeviceWhenItCannotBeOpened) {
  asio::io_context io;
  Collector c;
  SerialOptions o;
  o.device_path = "/nonexistent/tty";
  SerialSource source(io, o, c.handlers());
  try {
    source.start();
    FAIL() << "opened a missing device";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("serial /nonexistent/tty: open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wns::io
