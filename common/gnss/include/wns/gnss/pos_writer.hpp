// Solutions in RTKLIB's .pos text format (latitude/longitude/height,
// WGS-84 ellipsoidal, GPST), and accuracy statistics against a truth.
#pragma once

#include "wns/gnss/gnss_time.hpp"

#include <Eigen/Core>

#include <ostream>
#include <string>
#include <vector>

namespace wns::gnss {

struct PosRecord {
  GpsTime time;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_ned_m2 = Eigen::Matrix3d::Zero();
  int quality = 5;  ///< RTKLIB Q: 1 fix, 2 float, 5 single
  int satellites = 0;
};

struct PosHeader {
  std::string program = "wns-gnss";
  std::vector<std::string> inputs;
  std::string mode = "single";
  double elevation_mask_deg = 10.0;
  std::string ionosphere = "broadcast";
  std::string troposphere = "saastamoinen";
  std::string systems = "G";
};

void write_pos_header(std::ostream& out, const PosHeader& h);
/// "yyyy/mm/dd hh:mm:ss.sss lat lon h Q ns sdn sde sdu sdne sdeu sdun age ratio";
/// the off-diagonal columns are sign(c) sqrt(|c|) as RTKLIB writes them.
void write_pos_record(std::ostream& out, const PosRecord& r);

struct AccuracyStats {
  int epochs = 0;
  double horizontal_rms_m = 0.0;  ///< sqrt(mean(dN^2 + dE^2))
  double vertical_rms_m = 0.0;    ///< sqrt(mean(dU^2))
  double horizontal_median_m = 0.0;
  double horizontal_max_m = 0.0;
  double mean_north_m = 0.0;
  double mean_east_m = 0.0;
  double mean_up_m = 0.0;
};

AccuracyStats accuracy_against(const std::vector<Eigen::Vector3d>& r_ecef_m, const Eigen::Vector3d& truth_ecef_m);

}  // namespace wns::gnss
