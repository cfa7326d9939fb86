// The wns-scenario/1 format (docs/scenario-format.md): one simulated walk
// and the error sources acting on it.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace wns::sim {

struct GaitPart {
  int steps = 0;
  double frequency_hz = 0.0;
  double length_m = 0.0;
};

struct Leg {
  int steps = 0;
  double heading_deg = 0.0;
  std::vector<int> visible;  ///< PRNs; empty is a full outage
};

struct SatelliteSpec {
  int prn = 0;
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  double azimuth_rate_dps = 0.0;
  double elevation_rate_dps = 0.0;
};

struct ErrorModel {
  double initial_heading_error_deg = 0.0;
  double gyro_bias_sigma_dps = 0.0;
  double gyro_white_noise_dps_rthz = 0.0;
  double gyro_rate_hz = 100.0;
  double step_length_bias_sigma_m = 0.0;
  double step_length_white_sigma_m = 0.0;
  double step_time_jitter_sigma_s = 0.0;
  double pseudorange_white_sigma_m = 0.0;
  double multipath_sigma_m = 0.0;
  double multipath_correlation_s = 1.0;
  double troposphere_residual_zenith_m = 0.0;
  double clock_initial_bias_sigma_m = 0.0;
  double clock_initial_drift_sigma_mps = 0.0;
  double clock_bias_psd_m2_per_s = 0.0;
  double clock_drift_psd_m2_per_s3 = 0.0;
  /// Carrier phase noise of one epoch at zenith, s: sigma^2 = s^2 (1 + 1 / sin^2 el), the WNS/GPS
  /// filter's model with a = b = s. 0 (the default): the epochs carry no phase.
  double carrier_phase_sigma_m = 0.0;
};

struct Scenario {
  std::string name;
  std::string description;
  int runs = 1;
  std::uint64_t seed = 0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height_m = 0.0;
  int gps_week = 0;
  double gps_tow_s = 0.0;
  std::vector<GaitPart> gait;
  std::vector<Leg> legs;
  std::vector<SatelliteSpec> satellites;
  ErrorModel errors;
  double epoch_interval_s = 1.0;

  int total_steps() const;
};

/// A scenario that does not parse or validate; the message names the field.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses and validates a wns-scenario/1 JSON text. Throws ScenarioError.
Scenario parse_scenario(const std::string& json_text);
/// Reads a file and parses it; the message names the file.
Scenario load_scenario(const std::string& path);

}  // namespace wns::sim
