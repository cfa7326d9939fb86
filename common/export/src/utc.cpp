#include "wns/export/utc.hpp"

#include "wns/gnss/gnss_time.hpp"
#include "wns/nav/time_constants.hpp"

#include "text.hpp"

#include <cmath>

namespace wns::exports {

int gps_utc_leap_seconds(int week, double tow_s) { return gnss::gps_utc_leap_seconds(gnss::GpsTime{week, tow_s}); }

UtcTime gps_to_utc(int week, double tow_s, int decimals) {
  std::int64_t unit = 1;
  for (int i = 0; i < decimals; ++i) unit *= 10;
  // Rounded once, in whole units since the GPS epoch, so that a carry
  // (59.9996 s to 3 decimals) reaches the minutes and the date.
  const auto leap = static_cast<std::int64_t>(gps_utc_leap_seconds(week, tow_s));
  const std::int64_t units = static_cast<std::int64_t>(week) * nav::kSecondsPerWeek * unit +
                             std::llround(tow_s * static_cast<double>(unit)) - leap * unit;
  const std::int64_t whole_s = units / unit;
  gnss::GpsTime t;
  t.week = static_cast<int>(whole_s / nav::kSecondsPerWeek);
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
