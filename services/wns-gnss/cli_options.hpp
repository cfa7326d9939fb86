// Command line of wns-gnss: its flags and config keys (service::CliSpec and
// the config registry), read into Options and validated in one place.
#pragma once

#include <optional>
#include <string>

namespace wns::gnss_cli {

struct Options {
  std::string obs_path;
  std::string nav_path;
  std::string ubx_path;
  std::string android_path;  ///< GnssLogger text log (Raw records), with nav_path the RINEX navigation file
  std::string mode = "filter";
  bool smooth = false;            ///< --mode filter: the smoothed solutions
  bool phase_differences = true;  ///< --mode filter: time-differenced carrier phase where the input has it
  bool adapt_noise = false;       ///< --mode filter: the broadcast-model path learns its noise (solver.adapt_noise)
  std::string systems = "GECJ";   ///< every constellation with a broadcast orbit decoder
  int max_frequencies = 0;        ///< bands per satellite; 0: every band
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

/// Parses argv. nullopt with exit_status set when the tool should leave
/// (0 after --help or --version; 2 or 3 for a bad command line or
/// configuration, the reason printed naming the flag or key).
std::optional<Options> parse_options(int argc, char** argv, int& exit_status);

}  // namespace wns::gnss_cli
