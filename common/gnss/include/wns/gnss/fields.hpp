// Fixed-column field parsing for RINEX (FORTRAN formats, 'D' exponents).
// The number parsers take views and allocate nothing: a 3 MB observation
// file has a million fields.
#pragma once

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

/// Removes trailing blanks and a carriage return.
std::string trim_right(const std::string& s);

}  // namespace wns::gnss
