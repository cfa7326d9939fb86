#include "wns/pdr/io/imu_readers.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace wns::pdr::io {
namespace {

ImuLog read(const std::string& text, ImuFormat f) {
  std::istringstream in(text);
  return read_imu_log(in, f);
}

TEST(ImuReaders, ParsesFormatNames) {
  ImuFormat f;
  EXPECT_TRUE(parse_format("longmont-imu", f));
  EXPECT_EQ(f, ImuFormat::kLongmontImu);
  EXPECT_FALSE(parse_format("csv", f));
}

TEST(ImuReaders, NavigineHeaderGivesTheTruthAndBatchesAreSpreadEvenly) {
  const ImuLog log = read("33 0.9\n1000 0 0 9.8\n1000 0 0 9.8\n1100 0 0 9.8\n1100 0 0 9.8\n1200 1 2 3\n1200 1 2 3\n",
                          ImuFormat::kNavigine);
  EXPECT_TRUE(log.has_true_steps);
  EXPECT_DOUBLE_EQ(log.true_steps, 33.0);
  EXPECT_DOUBLE_EQ(log.true_mean_step_length_m, 0.9);
  ASSERT_EQ(log.samples.size(), 6u);
  for (std::size_t i = 1; i < 6; ++i) EXPECT_NEAR(log.samples[i].t_s - log.samples[i - 1].t_s, 0.05, 1e-9);
  EXPECT_NEAR(log.samples.back().t_s, 1.2, 1e-12);
  EXPECT_EQ(log.lines.front(), 2u);
}

TEST(ImuReaders, OxfordTruthIsTheLastGroundTruthCount) {
  const ImuLog log = read("1000000000,0,0,9.8,0,0,0\n1010000000,0,0,9.8,1,2,0\n", ImuFormat::kOxford);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_NEAR(log.samples[1].t_s - log.samples[0].t_s, 0.01, 1e-9);
  EXPECT_DOUBLE_EQ(log.true_steps, 2.0);
}

TEST(ImuReaders, LongmontIsInGAndRadiansPerSecondOnGpsTime) {
  const ImuLog log = read("1756402240.961,-0.017,-0.007,1.0,0.001,-0.002,0.003,0,0,0,0\n", ImuFormat::kLongmontImu);
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_NEAR(log.samples[0].accel_mps2.z(), kStandardGravity_mps2, 1e-9);
  EXPECT_TRUE(log.samples[0].has_gyro);
  EXPECT_NEAR(log.samples[0].gyro_radps.z(), 0.003, 1e-12);
  // 2025-08-28 17:30:40.961 UTC is Thursday, 17:30:58.961 GPS time.
  EXPECT_NEAR(log.samples[0].t_s, 4 * 86400.0 + 17 * 3600 + 30 * 60 + 58.961, 1e-5);
}

TEST(ImuReaders, LongmontSamplesCarryTheirGpsWeekAndTakeTheOffsetBeforeTheWeekIsSplit) {
  const std::string line = "1756402240.961,-0.017,-0.007,1.0,0.001,-0.002,0.003,0,0,0,0\n";
  std::istringstream in(line);
  ImuTimeOptions time;
  time.offset_s = default_time_offset_s(ImuFormat::kLongmontImu);
  const ImuLog log = read_imu_log(in, ImuFormat::kLongmontImu, time);
  ASSERT_EQ(log.samples.size(), 1u);
  ASSERT_EQ(log.gps_weeks.size(), 1u);
  EXPECT_EQ(log.gps_weeks[0], 2381);
  // The file's clock is GPS time written as Unix time: 17:30:40.961 GPS time.
  EXPECT_NEAR(log.samples[0].t_s, 4 * 86400.0 + 17 * 3600 + 30 * 60 + 40.961, 1e-5);
  // An offset that crosses the start of the week moves the week too.
  std::istringstream in2(line);
  time.offset_s = -(4 * 86400.0 + 17 * 3600 + 30 * 60 + 60.0);
  const ImuLog back = read_imu_log(in2, ImuFormat::kLongmontImu, time);
  ASSERT_EQ(back.gps_weeks.size(), 1u);
  EXPECT_EQ(back.gps_weeks[0], 2380);
  EXPECT_NEAR(back.samples[0].t_s, 604800.0 - 1.039, 1e-5);
}

TEST(ImuReaders, OnlyLongmontTimesAreAbsoluteAndTakeAnOffsetOfTheirOwn) {
  EXPECT_TRUE(has_absolute_time(ImuFormat::kLongmontImu));
  EXPECT_FALSE(has_absolute_time(ImuFormat::kGeneric));
  EXPECT_FALSE(has_absolute_time(ImuFormat::kNavigine));
  EXPECT_DOUBLE_EQ(default_time_offset_s(ImuFormat::kLongmontImu), -18.0);
  EXPECT_DOUBLE_EQ(default_time_offset_s(ImuFormat::kGeneric), 0.0);
  const ImuLog log = read("0.5,0,0,9.8\n", ImuFormat::kGeneric);
  EXPECT_TRUE(log.gps_weeks.empty());
}

TEST(ImuReaders, ALongmontTimeThatIsNotAUnixTimeIsReportedWithItsLine) {
  const ImuLog log = read("1756402240.961,0,0,1,0,0,0\n12.5,0,0,1,0,0,0\nnan,0,0,1,0,0,0\n1756402241.0,0,0,1,0,0,0\n",
                          ImuFormat::kLongmontImu);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(log.gps_weeks.size(), 2u);
  ASSERT_EQ(log.issues.size(), 2u);
  EXPECT_EQ(log.issues[0].line, 2u);
  EXPECT_NE(log.issues[0].message.find("not a Unix time"), std::string::npos) << log.issues[0].message;
  EXPECT_EQ(log.issues[1].line, 3u);
}

TEST(ImuReaders, AMissingFieldIsReportedNotSkipped) {
  // Skipping the empty first field would read the x acceleration as the time.
  const ImuLog log = read(",-0.017,-0.007,1.0,0.001,-0.002,0.003,0,0,0,0\n"
                          "1756402240.961,,-0.007,1.0,0.001,-0.002,0.003,0\n"
                          "1756402240.97,-0.017,-0.007,1.0,0.001,-0.002,0.003,\n"
                          "1756402240.98 , -0.017 ,-0.007,1,0,0,0\n",
                          ImuFormat::kLongmontImu);
  ASSERT_EQ(log.issues.size(), 3u);
  EXPECT_EQ(log.issues[0].line, 1u);
  EXPECT_EQ(log.issues[0].message, "field 1 is empty");
  EXPECT_EQ(log.issues[1].message, "field 2 is empty");
  EXPECT_EQ(log.issues[2].message, "field 8 is empty");
  ASSERT_EQ(log.samples.size(), 1u);  // spaces around a comma are no field
  EXPECT_EQ(log.lines[0], 4u);
}

TEST(ImuReaders, GenericSkipsCommentsAndHeaderAndReportsBadLines) {
  const ImuLog log =
      read("# comment\nt_s,ax,ay,az\n0.0,0,0,9.8\n0.01;0;x;9.8\n0.02 0 0 9.8 0 0\n0.03\t0\t0\t9.8\t0\t0\t0.1\n",
           ImuFormat::kGeneric);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_FALSE(log.samples[0].has_gyro);
  EXPECT_TRUE(log.samples[1].has_gyro);
  ASSERT_EQ(log.issues.size(), 2u);
  EXPECT_EQ(log.issues[0].line, 4u);
  EXPECT_NE(log.issues[0].message.find("'x'"), std::string::npos);
  EXPECT_EQ(log.issues[1].line, 5u);
}

TEST(ImuReaders, NanFieldsParseAndAreLeftForTheValidator) {
  const ImuLog log = read("0.0,nan,0,9.8\n", ImuFormat::kGeneric);
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_FALSE(log.samples[0].accel_mps2.allFinite());
}

}  // namespace
}  // namespace wns::pdr::io
