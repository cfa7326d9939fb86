// IMU text lines on a byte stream: batched into frames, bad lines rejected
// and counted, the stream goes on.
#include "io_test_util.hpp"
#include "wns/io/csv_line_decoder.hpp"

#include <gtest/gtest.h>

namespace wns::io {
namespace {

using test::Collector;

CsvLineOptions generic_options(std::size_t batch_size) {
  CsvLineOptions o;
  o.device_id = "wrist-1";
  o.batch_size = batch_size;
  return o;
}

TEST(CsvLineDecoder, BatchesLinesIntoFramesWithIncreasingSequence) {
  Collector c;
  Outlet outlet(c.handlers());
  CsvLineDecoder decoder("serial /dev/x", generic_options(2), outlet);
  decoder.feed("t_s,ax,ay,az,gx,gy,gz\n1.00,0,0,9.8,0.1,0.2,0.3\n1.01,0,0,9.8,0.1,0.2,0.3\n1.02,1,2,3\n");
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].device_id, "wrist-1");
  EXPECT_EQ(c.frames[0].sequence, 0u);
  EXPECT_EQ(c.frames[0].time_base, TimeBase::kDeviceMonotonic);
  ASSERT_EQ(c.frames[0].samples.size(), 2u);
  EXPECT_TRUE(c.frames[0].samples[0].has_gyro);
  EXPECT_EQ(c.frames[0].samples[1].gyro_radps, Eigen::Vector3d(0.1, 0.2, 0.3));
  decoder.finish();  // the partial batch is delivered
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[1].sequence, 1u);
  ASSERT_EQ(c.frames[1].samples.size(), 1u);
  EXPECT_FALSE(c.frames[1].samples[0].has_gyro);
  EXPECT_EQ(c.frames[1].samples[0].accel_mps2, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(c.errors.empty());
}

TEST(CsvLineDecoder, RejectsBadNanAndBackwardsLinesByLineNumberAndGoesOn) {
  Collector c;
  Outlet outlet(c.handlers());
  CsvLineDecoder decoder("serial /dev/x", generic_options(1), outlet);
  decoder.feed("1.0,0,0,9.8\n");
  decoder.feed("1.1,zero,0,9.8\n");  // line 2: not a number
  decoder.feed("1.2,nan,0,9.8\n");   // line 3: NaN
  decoder.feed("0.9,0,0,9.8\n");     // line 4: back in time
  decoder.feed("1.3,0,0\n");         // line 5: too few fields
  decoder.feed("1.4,0,0,9.8\n");
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[1].samples[0].t_s, 1.4);
  const SourceCounters n = outlet.counters();
  EXPECT_EQ(n.count(ErrorKind::kBadCsvLine), 2u);
  EXPECT_EQ(n.count(ErrorKind::kNonFinite), 1u);
  EXPECT_EQ(n.count(ErrorKind::kTimeOrder), 1u);
  ASSERT_EQ(c.errors.size(), 4u);
  EXPECT_EQ(c.errors[0].place, "serial /dev/x line 2");
  EXPECT_EQ(c.errors[1].place, "serial /dev/x line 3");
  EXPECT_EQ(c.errors[2].place, "serial /dev/x line 4");
  EXPECT_EQ(c.errors[3].place, "serial /dev/x line 5");
}

TEST(CsvLineDecoder, SplitsLinesWhateverTheChunkingAndAcceptsCrLf) {
  Collector c;
  Outlet outlet(c.handlers());
  CsvLineDecoder decoder("tcp", generic_options(3), outlet);
  const std::string text = "1.0 0 0 9.8\r\n1.1;0;0;9.8\r\n1.2\t0\t0\t9.8\r\n";
  for (char ch : text) decoder.feed(std::string(1, ch));
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].samples.size(), 3u);
  EXPECT_TRUE(c.errors.empty());
}

TEST(CsvLineDecoder, AnUnterminatedLastLineIsTruncated) {
  Collector c;
  Outlet outlet(c.handlers());
  CsvLineDecoder decoder("serial /dev/x", generic_options(10), outlet);
  decoder.feed("1.0,0,0,9.8\n1.1,0,0,9.8\n1.2,0,0");
  decoder.finish();
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].samples.size(), 2u);
  EXPECT_EQ(outlet.counters().count(ErrorKind::kTruncated), 1u);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_EQ(c.errors[0].place, "serial /dev/x line 3");
}

TEST(CsvLineDecoder, AnOverlongLineIsRejectedAndTheNextLineStillCounts) {
  Collector c;
  Outlet outlet(c.handlers());
  CsvLineOptions o = generic_options(1);
  o.max_line_bytes = 32;
  CsvLineDecoder decoder("serial", o, outlet);
  decoder.feed(std::string(100, '1') + "\n2.0,0,0,9.8\n");
  EXPECT_EQ(outlet.counters().count(ErrorKind::kBadCsvLine), 1u);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].samples[0].t_s, 2.0);
}

TEST(CsvLineDecoder, ReadsLongmontLinesInGAndUnixTime) {
  Collector c;
  Outlet outlet(c.handlers());
  CsvLineOptions o = generic_options(1);
  o.format = wns::pdr::io::ImuFormat::kLongmontImu;
  o.time_base = TimeBase::kGpsTimeOfWeek;
  CsvLineDecoder decoder("serial", o, outlet);
  decoder.feed("1600000000.0,0,0,1,0.1,0.2,0.3\n");
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_NEAR(c.frames[0].samples[0].accel_mps2.z(), wns::pdr::kStandardGravity_mps2, 1e-12);
  EXPECT_NEAR(c.frames[0].samples[0].t_s, wns::pdr::io::unix_to_gps_tow_s(1600000000.0), 1e-9);
}

}  // namespace
}  // namespace wns::io
