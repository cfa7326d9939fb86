// Command line of wns-gnss, parsed in one function and validated there.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>

namespace wns::gnss::cli {

struct Options {
  std::string obs_path;
  std::string nav_path;
  std::string ubx_path;
  std::string android_path;  ///< GnssLogger text log (Raw records), with nav_path the RINEX navigation file
  std::string mode = "spp";
  std::string systems = "GECJ";  ///< every constellation with a broadcast orbit decoder
  int max_frequencies = 0;       ///< bands per satellite; 0: every band
  std::string out_path;
  std::string reference_path;  ///< RTKLIB .pos whose Q = 1 epochs are the truth, empty when none
  bool truth_from_header = false;
  bool has_truth = false;
  double truth_lat_deg = 0.0;
  double truth_lon_deg = 0.0;
  double truth_height_m = 0.0;
  double elevation_mask_deg = 10.0;
  bool keep_failed_chi2 = false;
};

/// Parses argv; on error returns nullopt and sets error to a message naming the option.
std::optional<Options> parse_options(int argc, char** argv, std::string& error);

std::string usage();

}  // namespace wns::gnss::cli
