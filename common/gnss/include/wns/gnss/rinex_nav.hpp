// RINEX navigation files: version 2 (GPS) and 3.0x (mixed; GPS, Galileo,
// BeiDou and QZSS Keplerian records are decoded, GLONASS and SBAS records
// are skipped by their length), with the broadcast ionosphere parameters.
#pragma once

#include "wns/gnss/diagnostics.hpp"
#include "wns/gnss/ephemeris.hpp"

#include <array>
#include <istream>
#include <string>
#include <vector>

namespace wns::gnss {

/// GPS broadcast ionosphere (Klobuchar) coefficients, IS-GPS-200 20.3.3.5.1.7.
struct KlobucharParameters {
  bool valid = false;
  std::array<double, 4> alpha{};  ///< s, s/semicircle, s/semicircle^2, s/semicircle^3
  std::array<double, 4> beta{};   ///< s, s/semicircle, ...
};

struct NavFile {
  double version = 0.0;
  KlobucharParameters klobuchar_gps;
  KlobucharParameters klobuchar_bds;
  std::array<double, 3> nequick_gal{};  ///< ai0, ai1, ai2 (read, not used)
  int leap_seconds = 0;
  std::vector<Ephemeris> ephemerides;
  int skipped_records = 0;  ///< GLONASS, SBAS and other records not decoded
  std::vector<ParseError> errors;
};

NavFile parse_rinex_nav(std::istream& in, const std::string& file_name);
NavFile read_rinex_nav(const std::string& path);

}  // namespace wns::gnss
