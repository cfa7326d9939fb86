// CSV replay paced on a fake clock: recorded pace releases each batch when
// its last sample's time has elapsed (divided by the rate multiplier); fast
// pace needs no time at all. No wall-clock speed is asserted.
#include "io_test_util.hpp"
#include "wns/io/csv_replay_source.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace wns::io {
namespace {

namespace asio = boost::asio;
using namespace std::chrono_literals;
using test::Collector;
using test::drain;

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    path_ = ::testing::TempDir() + "wns_io_replay_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++) +
            ".csv";
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::string path_;
};

// Ten samples, 0.1 s apart, from t = 100.0 s.
std::string ten_samples() {
  std::string s = "t_s,ax,ay,az\n";
  for (int i = 0; i < 10; ++i) s += std::to_string(100.0 + 0.1 * i) + ",0,0,9.8\n";
  return s;
}

CsvReplayOptions options_for(const TempFile& file, ReplayPace pace, double rate = 1.0) {
  CsvReplayOptions o;
  o.path = file.path();
  o.device_id = "replay-1";
  o.pace = pace;
  o.rate_multiplier = rate;
  o.batch_size = 2;
  return o;
}

TEST(CsvReplaySource, RecordedPaceReleasesEachBatchWhenItsLastSampleIsDue) {
  const TempFile file(ten_samples());
  asio::io_context io;
  FakeReplayClock clock(io, 5s);
  Collector c;
  CsvReplaySource source(io, options_for(file, ReplayPace::kRecorded), c.handlers(), &clock);
  source.start();
  EXPECT_EQ(source.batches_total(), 5u);
  // Batches end at 100.1, 100.3, ..., 100.9 s: due 0.1, 0.3, ..., 0.9 s after start.
  drain(io);
  EXPECT_EQ(c.frames.size(), 0u);
  clock.advance(99ms);
  drain(io);
  EXPECT_EQ(c.frames.size(), 0u);
  clock.advance(1ms);
  drain(io);
  EXPECT_EQ(c.frames.size(), 1u);
  clock.advance(150ms);  // 0.25 s
  drain(io);
  EXPECT_EQ(c.frames.size(), 1u);
  clock.advance(50ms);  // 0.30 s
  drain(io);
  EXPECT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.ends, 0);
  clock.advance(10s);
  drain(io);
  ASSERT_EQ(c.frames.size(), 5u);
  EXPECT_EQ(c.ends, 1);
  EXPECT_TRUE(source.finished());
  EXPECT_EQ(c.sequences(), (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(c.frames[0].device_id, "replay-1");
  EXPECT_EQ(c.frames[0].samples.size(), 2u);
  EXPECT_DOUBLE_EQ(c.frames[4].samples[1].t_s, 100.9);
  EXPECT_EQ(source.counters().samples, 10u);
}

TEST(CsvReplaySource, RateMultiplierDividesTheWaits) {
  const TempFile file(ten_samples());
  asio::io_context io;
  FakeReplayClock clock(io);
  Collector c;
  CsvReplaySource source(io, options_for(file, ReplayPace::kRecorded, 4.0), c.handlers(), &clock);
  source.start();
  clock.advance(74ms);  // the second batch is due at 0.3 / 4 = 75 ms
  drain(io);
  EXPECT_EQ(c.frames.size(), 1u);
  clock.advance(1ms);
  drain(io);
  EXPECT_EQ(c.frames.size(), 2u);
}

TEST(CsvReplaySource, FastPaceDeliversEverythingWithoutTheClockMoving) {
  const TempFile file(ten_samples());
  asio::io_context io;
  FakeReplayClock clock(io);
  Collector c;
  CsvReplaySource source(io, options_for(file, ReplayPace::kFast), c.handlers(), &clock);
  source.start();
  drain(io);
  EXPECT_EQ(c.frames.size(), 5u);
  EXPECT_EQ(c.ends, 1);
  EXPECT_FALSE(clock.waiting());
  EXPECT_EQ(clock.now(), ReplayClock::Duration::zero());
}

TEST(CsvReplaySource, StopFromAHandlerEndsTheReplayAtOnce) {
  const TempFile file(ten_samples());
  asio::io_context io;
  FakeReplayClock clock(io);
  std::size_t frames = 0;
  std::unique_ptr<CsvReplaySource> source;
  Handlers h;
  h.on_frame = [&](const ImuFrame&) {
    if (++frames == 2) source->stop();
  };
  source = std::make_unique<CsvReplaySource>(io, options_for(file, ReplayPace::kFast), h, &clock);
  source->start();
  drain(io);
  EXPECT_EQ(frames, 2u);
  EXPECT_TRUE(io.stopped());
}

TEST(CsvReplaySource, StopCancelsARecordedPaceWait) {
  const TempFile file(ten_samples());
  asio::io_context io;
  FakeReplayClock clock(io);
  Collector c;
  CsvReplaySource source(io, options_for(file, ReplayPace::kRecorded), c.handlers(), &clock);
  source.start();
  EXPECT_TRUE(clock.waiting());
  source.stop();
  EXPECT_FALSE(clock.waiting());
  clock.advance(10s);
  drain(io);
  EXPECT_TRUE(c.frames.empty());
}

TEST(CsvReplaySource, RejectsBadLinesNanAndBackwardsSamplesAndReplaysTheRest) {
  const TempFile file("1.0,0,0,9.8\n1.1,x,0,9.8\n1.2,0,nan,9.8\n0.5,0,0,9.8\n1.3,0,0,9.8\n");
  asio::io_context io;
  FakeReplayClock clock(io);
  Collector c;
  CsvReplaySource source(io, options_for(file, ReplayPace::kFast), c.handlers(), &clock);
  source.start();
  drain(io);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].samples.size(), 2u);
  const SourceCounters n = source.counters();
  EXPECT_EQ(n.count(ErrorKind::kBadCsvLine), 1u);
  EXPECT_EQ(n.count(ErrorKind::kNonFinite), 1u);
  EXPECT_EQ(n.count(ErrorKind::kTimeOrder), 1u);
  ASSERT_EQ(c.errors.size(), 3u);
  EXPECT_EQ(c.errors[0].place, "csv " + file.path() + " line 2");
  EXPECT_EQ(c.errors[2].place, "csv " + file.path() + " line 4");
}

TEST(CsvReplaySource, LongmontFramesCarryTheirGpsWeekAndABadTimeIsNamedWithItsLine) {
  // Unix times (UTC) on the last seconds of GPS week 2380 and into 2381, with the format's offset.
  const TempFile file("1755993598.0,0,0,1,0,0,0\n1755993599.0,0,0,1,0,0,0\n1755993600.0,0,0,1,0,0,0\n"
                      "oops,0,0,1,0,0,0\n1755993601.0,0,0,1,0,0,0\n");
  asio::io_context io;
  FakeReplayClock clock(io);
  Collector c;
  CsvReplayOptions o = options_for(file, ReplayPace::kFast);
  o.format = wns::pdr::io::ImuFormat::kLongmontImu;
  o.time.offset_s = wns::pdr::io::default_time_offset_s(o.format);
  o.batch_size = 10;
  CsvReplaySource source(io, o, c.handlers(), &clock);
  source.start();
  drain(io);
  // 2025-08-24 00:00:00 GPS time (Sunday) starts week 2381: a frame never spans two weeks.
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[0].gps_week, 2380);
  EXPECT_EQ(c.frames[0].samples.size(), 2u);
  EXPECT_DOUBLE_EQ(c.frames[0].samples[1].t_s, 604799.0);
  EXPECT_EQ(c.frames[1].gps_week, 2381);
  EXPECT_EQ(c.frames[1].samples.size(), 2u);
  EXPECT_DOUBLE_EQ(c.frames[1].samples[0].t_s, 0.0);
  EXPECT_EQ(source.counters().count(ErrorKind::kTimeOrder), 0u);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_EQ(c.errors[0].place, "csv " + file.path() + " line 4");
  EXPECT_EQ(source.counters().count(ErrorKind::kBadCsvLine), 1u);
}

TEST(CsvReplaySource, AFileWithoutAbsoluteTimesLeavesTheWeekToTheGateway) {
  const TempFile file(ten_samples());
  asio::io_context io;
  FakeReplayClock clock(io);
  Collector c;
  CsvReplaySource source(io, options_for(file, ReplayPace::kFast), c.handlers(), &clock);
  source.start();
  drain(io);
  ASSERT_FALSE(c.frames.empty());
  for (const ImuFrame& f : c.frames) EXPECT_EQ(f.gps_week, -1);
}

TEST(CsvReplaySource, ReplaysARealNavigineWalk) {
  asio::io_context io;
  FakeReplayClock clock(io);
  Collector c;
  CsvReplayOptions o;
  o.path = std::string(WNS_DATA_DIR) + "/steps-navigine/NexusShort3.log";
  o.format = wns::pdr::io::ImuFormat::kNavigine;
  o.device_id = "nexus";
  o.pace = ReplayPace::kFast;
  ASSERT_TRUE(o.validate().empty());
  CsvReplaySource source(io, o, c.handlers(), &clock);
  source.start();
  drain(io);
  ASSERT_GT(c.frames.size(), 10u);
  EXPECT_EQ(c.ends, 1);
  for (std::size_t k = 1; k < c.frames.size(); ++k)
    EXPECT_GT(c.frames[k].samples.front().t_s, c.frames[k - 1].samples.back().t_s);
}

TEST(CsvReplaySource, ThrowsNamingTheFileWhenItIsMissing) {
  asio::io_context io;
  Collector c;
  CsvReplayOptions o;
  o.path = "/nonexistent/walk.csv";
  o.device_id = "w";
  CsvReplaySource source(io, o, c.handlers());
  EXPECT_THROW(source.start(), std::runtime_error);
}

TEST(CsvReplaySource, SteadyClockRunsAShortRecordedReplayToTheEnd) {
  const TempFile file("0.000,0,0,9.8\n0.001,0,0,9.8\n0.002,0,0,9.8\n");
  asio::io_context io;
  Collector c;
  CsvReplayOptions o;
  o.path = file.path();
  o.device_id = "w";
  o.batch_size = 1;
  CsvReplaySource source(io, o, c.handlers());
  source.start();
  EXPECT_TRUE(test::run_until(io, [&] { return c.ends == 1; }));
  EXPECT_EQ(c.frames.size(), 3u);
}

}  // namespace
}  // namespace wns::io
