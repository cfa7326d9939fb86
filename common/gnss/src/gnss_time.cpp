#include "wns/gnss/gnss_time.hpp"

#include <cmath>

namespace wns::gnss {

namespace {
// Days from 1970-01-01 of a proleptic Gregorian date (the civil-from-days
// inverse pair, shifting the year to start in March so February is last).
long days_from_civil(int y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

void civil_from_days(long z, int& y, int& m, int& d) {
  z += 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const long doe = z - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (m <= 2 ? 1 : 0));
}

const long kGpsEpochDays = days_from_civil(1980, 1, 6);

// The UTC dates from which each leap second applies (IERS Bulletin C): on
// each, GPST - UTC grew by one second. The last, 2017-01-01, made it 18 s;
// none has been announced since as this is written; a new one goes here.
struct LeapDate {
  int year, month;
};
constexpr LeapDate kLeapDates[] = {{1981, 7}, {1982, 7}, {1983, 7}, {1985, 7}, {1988, 1}, {1990, 1},
                                   {1991, 1}, {1992, 7}, {1993, 7}, {1994, 7}, {1996, 1}, {1997, 7},
                                   {1999, 1}, {2006, 1}, {2009, 1}, {2012, 7}, {2015, 7}, {2017, 1}};

// Unix time of 00:00:00 UTC on the first day of the leap date's month.
double unix_at(const LeapDate& d) { return static_cast<double>(days_from_civil(d.year, d.month, 1)) * 86400.0; }

constexpr double kUnixEndOf9999_s = 253402300800.0;  // 10000-01-01 00:00:00 UTC
}  // namespace

int gps_utc_leap_seconds(const GpsTime& t) {
  // The instant of a leap date in GPS seconds, with n leap seconds in force
  // before it: its UTC reading taken as GPS calendar time, plus n + 1.
  const double s = static_cast<double>(t.week) * kSecondsPerWeek_s + t.tow_s;
  int n = 0;
  for (const LeapDate& d : kLeapDates) {
    if (s < unix_at(d) - kUnixAtGpsEpoch_s + (n + 1)) break;
    ++n;
  }
  return n;
}

bool is_valid_unix_time(double unix_s) {
  return std::isfinite(unix_s) && unix_s >= kUnixAtGpsEpoch_s && unix_s < kUnixEndOf9999_s;
}

GpsTime gps_time_from_unix(double unix_s) {
  int n = 0;
  for (const LeapDate& d : kLeapDates) {
    if (unix_s < unix_at(d)) break;
    ++n;
  }
  const double gps_s = unix_s - kUnixAtGpsEpoch_s + n;
  GpsTime t;
  const double weeks = std::floor(gps_s / kSecondsPerWeek_s);
  t.week = static_cast<int>(weeks);
  t.tow_s = gps_s - weeks * kSecondsPerWeek_s;
  return t;
}

bool is_valid_calendar(const CalendarTime& c) {
  return c.year >= 1980 && c.year <= 9999 && c.month >= 1 && c.month <= 12 && c.day >= 1 && c.day <= 31 &&
         c.hour >= 0 && c.hour <= 23 && c.minute >= 0 && c.minute <= 59 && c.second >= 0.0 && c.second < 61.0;
}

GpsTime gps_time_from_calendar(const CalendarTime& c) {
  const long days = days_from_civil(c.year, c.month, c.day) - kGpsEpochDays;
  GpsTime t;
  t.week = static_cast<int>(days / 7);
  t.tow_s = static_cast<double>(days % 7) * 86400.0 + c.hour * 3600.0 + c.minute * 60.0 + c.second;
  return add_seconds(t, 0.0);
}

CalendarTime calendar_from_gps_time(const GpsTime& t) {
  const long day_of_week = static_cast<long>(std::floor(t.tow_s / 86400.0));
  double sod = t.tow_s - static_cast<double>(day_of_week) * 86400.0;
  CalendarTime c;
  civil_from_days(kGpsEpochDays + static_cast<long>(t.week) * 7 + day_of_week, c.year, c.month, c.day);
  c.hour = static_cast<int>(sod / 3600.0);
  sod -= c.hour * 3600.0;
  c.minute = static_cast<int>(sod / 60.0);
  c.second = sod - c.minute * 60.0;
  return c;
}

double seconds_between(const GpsTime& a, const GpsTime& b) {
  return static_cast<double>(a.week - b.week) * kSecondsPerWeek_s + (a.tow_s - b.tow_s);
}

GpsTime add_seconds(const GpsTime& t, double dt_s) {
  GpsTime out = t;
  out.tow_s += dt_s;
  const double weeks = std::floor(out.tow_s / kSecondsPerWeek_s);
  out.week += static_cast<int>(weeks);
  out.tow_s -= weeks * kSecondsPerWeek_s;
  return out;
}

GpsTime gps_time_from_bdt(int bdt_week, double bdt_sow_s) {
  return add_seconds(GpsTime{bdt_week + kBdtWeekOffset, bdt_sow_s}, -kBdtMinusGpst_s);
}

int resolve_week(int truncated_week, int modulus, int reference_week) {
  int week = truncated_week;
  if (reference_week <= 0) return week;
  while (week - reference_week > modulus / 2) week -= modulus;
  while (reference_week - week > modulus / 2) week += modulus;
  return week;
}

int full_year(int two_digit_year) { return two_digit_year < 80 ? 2000 + two_digit_year : 1900 + two_digit_year; }

GpsTime within_half_week_of(GpsTime t, const GpsTime& reference) {
  const double d = seconds_between(t, reference);
  if (d > 302400.0) t.week -= 1;
  if (d < -302400.0) t.week += 1;
  return t;
}

}  // namespace wns::gnss
