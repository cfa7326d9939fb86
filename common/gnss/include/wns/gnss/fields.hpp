// Fixed-column field parsing for RINEX (FORTRAN formats, 'D' exponents).
// The number parsers take views and allocate nothing: a 3 MB observation
// file has a million fields.
#pragma once

#include "wns/gnss/gnss_time.hpp"

#include <istream>
#include <optional>
#include <string>
#include <string_view>

namespace wns::gnss {

/// The columns [start, start + width) of line (0-based), shorter when the line ends before.
std::string column(const std::string& line, std::size_t start, std::size_t width);

/// The same columns as a view into line (valid while line is).
std::string_view column_view(std::string_view line, std::size_t start, std::size_t width);

/// True when the field is empty or only blanks.
bool is_blank(std::string_view field);

/// A FORTRAN real (E or D exponent) filling the whole field apart from blanks;
/// nullopt when blank, not a number, or not finite ("nan", "inf" are damage, not values).
std::optional<double> parse_real(std::string_view field);

/// An integer filling the whole field apart from blanks; nullopt when blank or not an integer.
std::optional<int> parse_int(std::string_view field);

/// Where a record's date and time stand (0-based columns): the year, then
/// month, day, hour and minute as I2, then the seconds.
struct CalendarColumns {
  std::size_t year, year_width, month, day, hour, minute, second, second_width;
  bool two_digit_year;  ///< a RINEX 2 year, taken by full_year
  bool whole_second;    ///< the seconds an integer (I2), else a real
};

/// The date and time of a record, each field a number; nullopt when one is
/// not (whether the date exists is is_valid_calendar's to say).
std::optional<CalendarTime> parse_calendar(const std::string& line, const CalendarColumns& c);

/// Removes trailing blanks and a carriage return.
std::string trim_right(const std::string& s);

/// The lines of a text file (RINEX), numbered from 1, the CR of a CRLF end
/// removed, with one line of push-back for a parser that read one too far.
class LineReader {
 public:
  explicit LineReader(std::istream& in) : in_(in) {}
  /// The next line (the pushed-back one first); false at the end.
  bool next(std::string& line);
  /// Gives the line just read back: the next call returns it again.
  void push_back(const std::string& line);
  /// The number of the line just read (0 before the first).
  long line_no() const { return line_no_; }
  /// The line just read had no end of line: the file was cut inside it.
  bool unterminated() const { return !has_pushed_ && in_.eof(); }

 private:
  std::istream& in_;
  long line_no_ = 0;
  std::string pushed_;
  bool has_pushed_ = false;
};

}  // namespace wns::gnss
