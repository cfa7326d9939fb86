#include <wns/gnss/gnss_time.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace wns::gnss {

// GPS week and time of week of known dates (the GEONET file's first epoch,
// the Nagoya file's first epoch, the GPS epoch itself).
TEST(GpsTime, CalendarDatesGiveTheirWeekAndTimeOfWeek) {
  const GpsTime geonet = gps_time_from_calendar({2005, 4, 2, 0, 0, 0.0});
  EXPECT_EQ(geonet.week, 1316);
  EXPECT_DOUBLE_EQ(geonet.tow_s, 518400.0);  // Saturday 00:00
  const GpsTime nagoya = gps_time_from_calendar({2024, 6, 24, 8, 20, 0.0});
  EXPECT_EQ(nagoya.week, 2320);
  EXPECT_DOUBLE_EQ(nagoya.tow_s, 116400.0);  // Monday 08:20
  const GpsTime epoch = gps_time_from_calendar({1980, 1, 6, 0, 0, 0.0});
  EXPECT_EQ(epoch.week, 0);
  EXPECT_DOUBLE_EQ(epoch.tow_s, 0.0);
}

TEST(GpsTime, CalendarRoundTripsThroughWeekAndTimeOfWeek) {
  const CalendarTime c = calendar_from_gps_time(gps_time_from_calendar({2021, 4, 28, 23, 59, 44.5}));
  EXPECT_EQ(c.year, 2021);
  EXPECT_EQ(c.month, 4);
  EXPECT_EQ(c.day, 28);
  EXPECT_EQ(c.hour, 23);
  EXPECT_EQ(c.minute, 59);
  EXPECT_NEAR(c.second, 44.5, 1e-9);
}

TEST(GpsTime, AddingSecondsCrossesTheWeekBoundary) {
  const GpsTime t = add_seconds(GpsTime{1316, 604790.0}, 20.0);
  EXPECT_EQ(t.week, 1317);
  EXPECT_NEAR(t.tow_s, 10.0, 1e-9);
  EXPECT_NEAR(seconds_between(t, GpsTime{1316, 604790.0}), 20.0, 1e-9);
}

TEST(GpsTime, OnlyDatesTheConversionsHoldAreValid) {
  EXPECT_TRUE(is_valid_calendar({2005, 4, 2, 0, 0, 0.0}));
  EXPECT_TRUE(is_valid_calendar({1980, 1, 6, 23, 59, 60.5}));  // a leap second
  EXPECT_FALSE(is_valid_calendar({1979, 12, 31, 0, 0, 0.0}));
  EXPECT_FALSE(is_valid_calendar({-2147483647, 1, 1, 0, 0, 0.0}));  // overflowed days_from_civil (fuzz_pos)
  EXPECT_FALSE(is_valid_calendar({2005, 13, 2, 0, 0, 0.0}));
  EXPECT_FALSE(is_valid_calendar({2005, 4, 0, 0, 0, 0.0}));
  EXPECT_FALSE(is_valid_calendar({2005, 4, 2, 24, 0, 0.0}));
  EXPECT_FALSE(is_valid_calendar({2005, 4, 2, 0, 60, 0.0}));
  EXPECT_FALSE(is_valid_calendar({2005, 4, 2, 0, 0, 1e300}));  // overflowed the week in add_seconds (fuzz_sp3)
  EXPECT_FALSE(is_valid_calendar({2005, 4, 2, 0, 0, std::nan("")}));
}

// IERS Bulletin C: GPST - UTC was 0 at the GPS epoch, 13 s in 2005, 17 s
// through 2016 and 18 s from 2017-01-01 00:00:00 UTC (GPS 18 s later).
TEST(GpsTime, LeapSecondsAreTheTablesAtEachGpsInstant) {
  EXPECT_EQ(gps_utc_leap_seconds(GpsTime{0, 0.0}), 0);
  EXPECT_EQ(gps_utc_leap_seconds(gps_time_from_calendar({2005, 6, 1, 0, 0, 0.0})), 13);
  const GpsTime new_year_2017 = gps_time_from_calendar({2017, 1, 1, 0, 0, 0.0});
  EXPECT_EQ(gps_utc_leap_seconds(add_seconds(new_year_2017, 17.0)), 17);  // 2016-12-31 23:59:60 UTC
  EXPECT_EQ(gps_utc_leap_seconds(add_seconds(new_year_2017, 18.0)), 18);  // 2017-01-01 00:00:00 UTC
  EXPECT_EQ(gps_utc_leap_seconds(gps_time_from_calendar({2025, 8, 28, 17, 30, 40.0})), 18);
}

// The Longmont IMU's first Unix time, 2025-08-28 17:30:40.961 UTC, a
// Thursday of GPS week 2381: 17:30:58.961 GPS time.
TEST(GpsTime, UnixTimeTakesTheLeapSecondsInForceThen) {
  const GpsTime t = gps_time_from_unix(1756402240.961);
  EXPECT_EQ(t.week, 2381);
  EXPECT_NEAR(t.tow_s, 4 * 86400.0 + 17 * 3600.0 + 30 * 60.0 + 58.961, 1e-6);
  const GpsTime epoch = gps_time_from_unix(kUnixAtGpsEpoch_s);
  EXPECT_EQ(epoch.week, 0);
  EXPECT_DOUBLE_EQ(epoch.tow_s, 0.0);
  // One second either side of the 2017 leap second: 2 s of GPS time.
  const GpsTime before = gps_time_from_unix(1483228799.0);  // 2016-12-31 23:59:59 UTC
  const GpsTime after = gps_time_from_unix(1483228800.0);   // 2017-01-01 00:00:00 UTC
  EXPECT_DOUBLE_EQ(seconds_between(after, before), 2.0);
  EXPECT_DOUBLE_EQ(seconds_between(after, gps_time_from_calendar({2017, 1, 1, 0, 0, 0.0})), 18.0);
}

TEST(GpsTime, OnlyUnixTimesFromTheGpsEpochOnConvert) {
  EXPECT_TRUE(is_valid_unix_time(1756402240.961));
  EXPECT_TRUE(is_valid_unix_time(kUnixAtGpsEpoch_s));
  EXPECT_FALSE(is_valid_unix_time(kUnixAtGpsEpoch_s - 1.0));  // 1980-01-05
  EXPECT_FALSE(is_valid_unix_time(12.5));                     // a time of day, not a Unix time
  EXPECT_FALSE(is_valid_unix_time(std::nan("")));
  EXPECT_FALSE(is_valid_unix_time(1e300));
}

TEST(GpsTime, TwoDigitYearsFollowRinex2) {
  EXPECT_EQ(full_year(5), 2005);
  EXPECT_EQ(full_year(99), 1999);
  EXPECT_EQ(full_year(80), 1980);
}

}  // namespace wns::gnss
