// SP3-c/d precise orbit files: satellite positions (centre of mass) and clocks.
#pragma once

#include "wns/gnss/diagnostics.hpp"
#include "wns/gnss/gnss_time.hpp"

#include <Eigen/Core>

#include <istream>
#include <string>
#include <vector>

namespace wns::gnss {

struct Sp3Record {
  GpsTime time;
  char system = 'G';
  int prn = 0;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  bool has_clock = false;  ///< false for the 999999.999999 "no value" clock
  double clock_s = 0.0;
};

struct Sp3File {
  std::string time_system = "GPS";
  std::vector<Sp3Record> records;
  std::vector<ParseError> errors;
};

Sp3File parse_sp3(std::istream& in, const std::string& file_name);
Sp3File read_sp3(const std::string& path);

}  // namespace wns::gnss
