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

TEST(ImuReaders, GenericSkipsCommentsAndHeaderAndReportsBadLines) {
  const ImuLog log = read("# comment\nt_s,ax,ay,az\n0.0,0,0,9.8\n0.01;0;x;9.8\n0.02 0 0 9.8 0 0\n0.03\t0\t0\t9.8\t0\t0\t0.1\n",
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
