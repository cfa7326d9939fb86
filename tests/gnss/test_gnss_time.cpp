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

TEST(GpsTime, TwoDigitYearsFollowRinex2) {
  EXPECT_EQ(full_year(5), 2005);
  EXPECT_EQ(full_year(99), 1999);
  EXPECT_EQ(full_year(80), 1980);
}

}  // namespace wns::gnss
