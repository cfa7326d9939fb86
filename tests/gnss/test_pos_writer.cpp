#include <wns/gnss/pos_reader.hpp>
#include <wns/gnss/pos_writer.hpp>
#include <wns/nav/geodesy.hpp>

#include <gtest/gtest.h>

#include <sstream>

namespace wns::gnss {

TEST(PosWriter, RecordsFollowRtklibColumns) {
  PosRecord r;
  r.time = gps_time_from_calendar({2005, 4, 2, 0, 0, 30.0});
  r.r_ecef_m =
      wns::nav::ecef_from_geodetic(wns::nav::Geodetic{35.5 * wns::nav::kDegToRad, 139.25 * wns::nav::kDegToRad, 70.5});
  r.covariance_ned_m2 << 4.0, 1.0, 0.0, 1.0, 9.0, -0.25, 0.0, -0.25, 16.0;
  r.satellites = 8;
  std::ostringstream out;
  write_pos_record(out, r);
  EXPECT_EQ(out.str(),
            "2005/04/02 00:00:30.000   35.500000000  139.250000000    70.5000   5   8   2.0000   3.0000   4.0000"
            "   1.0000   0.5000   0.0000   0.00    0.0\n");
}

TEST(PosWriter, HeaderEndsWithTheColumnNames) {
  std::ostringstream out;
  write_pos_header(out, PosHeader());
  const std::string s = out.str();
  EXPECT_NE(s.find("%  GPST"), std::string::npos);
  EXPECT_NE(s.find("latitude(deg) longitude(deg)  height(m)   Q  ns"), std::string::npos);
}

// The reader (pos_reader.hpp) on the writer's lines and on damaged ones.
const char* kPosLine1 = "2025/08/28 17:30:40.000   40.096691600 -105.147166500  1601.4350   1  25\n";
const char* kPosLine2 = "2025/08/28 17:30:41.000   40.096701600 -105.147166500  1601.4350   1  25\n";

// Found by fuzz_pos: epochs_with_quality promised time order but kept file
// order, and interpolate_pos's binary search then missed bracketing epochs.
TEST(PosReader, EpochsOfOneQualityComeInTimeOrderWhateverTheFileOrder) {
  std::istringstream in(std::string(kPosLine2) + kPosLine1);
  const PosFile f = parse_pos(in, "test.pos");
  ASSERT_TRUE(f.errors.empty());
  const std::vector<PosEpoch> fixed = epochs_with_quality(f, 1);
  ASSERT_EQ(fixed.size(), 2u);
  EXPECT_LT(seconds_between(fixed[0].time, fixed[1].time), 0.0);
  const auto mid = interpolate_pos(fixed, add_seconds(fixed[0].time, 0.5), 2.0);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->lat_rad * wns::nav::kRadToDeg, 40.0966966, 1e-9);
}

// Found by fuzz_pos: a Q of 1e300 was cast to int, a year of -2147483648
// overflowed the date arithmetic (both undefined behaviour).
TEST(PosReader, ARecordWithAnImpossibleDateQOrSatelliteCountIsSkippedAndReported) {
  for (const char* bad : {"2025/08/28 17:30:40.000 40.0966916 -105.1471665 1601.435 1e300 25\n",
                          "2025/08/28 17:30:40.000 40.0966916 -105.1471665 1601.435 1 -3\n",
                          "-2147483648/08/28 17:30:40.000 40.0966916 -105.1471665 1601.435 1 25\n",
                          "2025/13/28 17:30:40.000 40.0966916 -105.1471665 1601.435 1 25\n"}) {
    std::istringstream in(std::string(kPosLine1) + bad + kPosLine2);
    const PosFile f = parse_pos(in, "test.pos");
    EXPECT_EQ(f.epochs.size(), 2u) << bad;
    ASSERT_EQ(f.errors.size(), 1u) << bad;
    EXPECT_EQ(f.errors[0].line, 2);
    EXPECT_NE(f.errors[0].message.find("line skipped"), std::string::npos);
  }
}

TEST(AccuracyStats, HorizontalAndVerticalRmsAgainstATruth) {
  const wns::nav::Geodetic g{0.6, 2.4, 100.0};
  const Eigen::Vector3d truth = wns::nav::ecef_from_geodetic(g);
  const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(g);
  std::vector<Eigen::Vector3d> p = {truth + ned.transpose() * Eigen::Vector3d(3.0, 4.0, 0.0),
                                    truth + ned.transpose() * Eigen::Vector3d(0.0, 0.0, -2.0)};
  const AccuracyStats s = accuracy_against(p, truth);
  EXPECT_NEAR(s.horizontal_rms_m, std::sqrt(25.0 / 2.0), 1e-6);
  EXPECT_NEAR(s.vertical_rms_m, std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(s.mean_up_m, 1.0, 1e-6);
  EXPECT_NEAR(s.horizontal_max_m, 5.0, 1e-6);
}

}  // namespace wns::gnss
