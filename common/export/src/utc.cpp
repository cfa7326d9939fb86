#include "wns/export/utc.hpp"

#include "wns/gnss/gnss_time.hpp"

#include "text.hpp"

#include <cmath>

namespace wns::exports {

namespace {

// The UTC dates from which each leap second applies (IERS Bulletin C): on
// each, GPST - UTC grew by one second. The last, 2017-01-01, made it 18 s;
// none has been announced since as this is written; a new one goes here.
struct LeapDate {
  int year, month;
};
constexpr LeapDate kLeapDates[] = {
    {1981, 7}, {1982, 7}, {1983, 7}, {1985, 7}, {1988, 1}, {1990, 1}, {1991, 1}, {1992, 7}, {1993, 7},
    {1994, 7}, {1996, 1}, {1997, 7}, {1999, 1}, {2006, 1}, {2009, 1}, {2012, 7}, {2015, 7}, {2017, 1}};

// Seconds since the GPS epoch of the instant with n leap seconds in force at
// 00:00:00 UTC of the first day of year-month: that UTC reading taken as
// GPS calendar time, plus n.
double gps_seconds_at(const LeapDate& d, int n) {
  const gnss::GpsTime t = gnss::gps_time_from_calendar(gnss::CalendarTime{d.year, d.month, 1, 0, 0, 0.0});
  return static_cast<double>(t.week) * gnss::kSecondsPerWeek_s + t.tow_s + n;
}

}  // namespace

int gps_utc_leap_seconds(int week, double tow_s) {
  const double s = static_cast<double>(week) * gnss::kSecondsPerWeek_s + tow_s;
  int n = 0;
  for (const LeapDate& d : kLeapDates) {
    if (s < gps_seconds_at(d, n + 1)) break;
    ++n;
  }
  return n;
}

UtcTime gps_to_utc(int week, double tow_s, int decimals) {
  std::int64_t unit = 1;
  for (int i = 0; i < decimals; ++i) unit *= 10;
  // Rounded once, in whole units since the GPS epoch, so that a carry
  // (59.9996 s to 3 decimals) reaches the minutes and the date.
  const auto leap = static_cast<std::int64_t>(gps_utc_leap_seconds(week, tow_s));
  const std::int64_t units = static_cast<std::int64_t>(week) * 604800 * unit +
                             std::llround(tow_s * static_cast<double>(unit)) - leap * unit;
  const std::int64_t whole_s = units / unit;
  gnss::GpsTime t;
  t.week = static_cast<int>(whole_s / 604800);
  t.tow_s = static_cast<double>(whole_s % 604800);  // whole seconds: exact in the calendar conversion
  const gnss::CalendarTime c = gnss::calendar_from_gps_time(t);
  UtcTime u;
  u.year = c.year;
  u.month = c.month;
  u.day = c.day;
  u.hour = c.hour;
  u.minute = c.minute;
  u.second = static_cast<int>(std::lround(c.second));
  u.fraction = units % unit;
  u.decimals = decimals;
  return u;
}

std::string iso8601(const UtcTime& t) {
  std::string s = text::format("%04d-%02d-%02dT%02d:%02d:%02d", t.year, t.month, t.day, t.hour, t.minute, t.second);
  if (t.decimals > 0) s += text::format(".%0*lld", t.decimals, static_cast<long long>(t.fraction));
  return s + "Z";
}

}  // namespace wns::exports
