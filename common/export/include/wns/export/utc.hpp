// GPS time to UTC. GPS time has no leap seconds; UTC = GPST - (leap seconds
// in force at that instant), from the table of common/gnss gnss_time.cpp (every leap second
// from 1981 to the one at the end of 2016, which made GPST - UTC = 18 s;
// later instants take 18 s until a new entry is added there). The inserted
// second itself (23:59:60 UTC) has no reading of its own here: it reads as
// 00:00:00 of the next day, as the second after it does.
#pragma once

#include <cstdint>
#include <string>

namespace wns::exports {

/// A UTC date and time, the seconds' fraction in units of 10^-decimals s.
struct UtcTime {
  int year = 1980;
  int month = 1;
  int day = 6;
  int hour = 0;
  int minute = 0;
  int second = 0;
  std::int64_t fraction = 0;
  int decimals = 0;
};

/// GPST - UTC in seconds at the GPS instant week, tow_s (0 before 1981-07-01).
int gps_utc_leap_seconds(int week, double tow_s);

/// The UTC time of a GPS week and time of week, rounded to `decimals`
/// (0 to 6) decimal places of the second (the carry goes into the minutes,
/// hours and date). week >= 0, tow_s finite.
UtcTime gps_to_utc(int week, double tow_s, int decimals);

/// ISO 8601 as GPX, KML and GeoJSON use it: 2022-03-06T00:01:22.500Z
/// (no fraction when decimals is 0).
std::string iso8601(const UtcTime& t);

}  // namespace wns::exports
