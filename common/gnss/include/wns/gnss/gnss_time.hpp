// GPS time as week number and time of week. Galileo system time is kept in
// the same week count (RINEX 3 aligns the GAL week with the GPS week);
// BeiDou time is converted on input: GPST = BDT + 14 s, GPS week = BDT week + 1356.
// UTC enters through the leap second table of gnss_time.cpp (the project's
// only one): GPST - UTC, 18 s since 2017-01-01.
#pragma once

#include "wns/nav/time_constants.hpp"

namespace wns::gnss {

using nav::kSecondsPerWeek_s;
constexpr double kBdtMinusGpst_s = -14.0;  ///< BDT - GPST
constexpr int kBdtWeekOffset = 1356;       ///< GPS week of BDT week 0

struct GpsTime {
  int week = 0;        ///< continuous GPS week (no 1024 roll-over)
  double tow_s = 0.0;  ///< seconds of week, [0, 604800)
};

struct CalendarTime {
  int year = 1980;
  int month = 1;
  int day = 6;
  int hour = 0;
  int minute = 0;
  double second = 0.0;
};

/// A date and time a decoder may convert: year 1980-9999, month 1-12, day 1-31,
/// hour 0-23, minute 0-59, second in [0, 61). Outside it the conversions below
/// overflow; decoders reject such records.
bool is_valid_calendar(const CalendarTime& c);

/// Calendar date and time in the GPS time scale (no leap seconds) to week and time of week.
GpsTime gps_time_from_calendar(const CalendarTime& c);
CalendarTime calendar_from_gps_time(const GpsTime& t);

/// GPST - UTC in seconds at the GPS instant t: the leap seconds in force then
/// (0 before 1981-07-01; 18 from 2017-01-01 until a new entry is added to the
/// table). The inserted second itself has no reading of its own in UTC.
int gps_utc_leap_seconds(const GpsTime& t);

constexpr double kUnixAtGpsEpoch_s = 315964800.0;  ///< 1980-01-06 00:00:00 UTC as Unix time

/// Unix times gps_time_from_unix takes: finite, from the GPS epoch
/// (1980-01-06 00:00:00 UTC) to the end of the year 9999.
bool is_valid_unix_time(double unix_s);

/// Unix time (UTC seconds since 1970-01-01, no leap seconds counted) to GPS
/// week and time of week, adding the leap seconds in force at that UTC
/// instant. unix_s must pass is_valid_unix_time.
GpsTime gps_time_from_unix(double unix_s);

/// a - b in seconds.
double seconds_between(const GpsTime& a, const GpsTime& b);
/// t + dt_s, normalised to [0, 604800); dt_s and t.tow_s finite and the result's
/// week within int (decoders check the times they read; see is_valid_calendar).
GpsTime add_seconds(const GpsTime& t, double dt_s);

/// t moved by a whole week when that puts it within half a week of reference
/// (a broadcast time of week placed in the week of the transmission or of toc).
GpsTime within_half_week_of(GpsTime t, const GpsTime& reference);

/// BeiDou time (BDT week, seconds of the BDT week) in the GPS time scale:
/// GPST = BDT + 14 s, GPS week = BDT week + 1356 (BDS-SIS-ICD-B1I-3.0 3.3).
GpsTime gps_time_from_bdt(int bdt_week, double bdt_sow_s);

/// The full week number whose value modulo `modulus` is `truncated_week`,
/// nearest reference_week (a week of the data in the same week count, e.g.
/// from the receiver's measurements); truncated_week itself when
/// reference_week <= 0. For the 12-bit GST and 13-bit CNAV and BDT weeks.
int resolve_week(int truncated_week, int modulus, int reference_week);

/// A two-digit RINEX 2 year: 80-99 -> 19xx, 00-79 -> 20xx (RINEX 2.11, 6.5).
int full_year(int two_digit_year);

}  // namespace wns::gnss
