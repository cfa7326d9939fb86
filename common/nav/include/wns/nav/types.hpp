// Plain input and output structs of the navigation core.
//
// Conventions (written once, used in every name of the core):
//   - frames: n = local NED at the start point P0, b = body (x forward,
//     y right, z down), ecef = WGS-84 Earth-centred Earth-fixed;
//   - a suffix names the unit: _m, _mps, _rad, _radps, _s, _hz, _deg;
//   - times are GPS time of week in seconds (t_s) unless named otherwise;
//   - the filter's error state is nominal minus truth, except the gyro bias
//     state which is the residual bias not yet compensated (see state_index.hpp).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace wns::nav {

/// One detected step, as the WNS front end delivers it to the filter.
struct StepEvent {
  double t_s = 0.0;                    ///< detection time (end of the step interval), GPS time of week
  std::uint64_t index = 0;             ///< running step number, 1 for the first step
  double frequency_hz = 0.0;           ///< step frequency from the step interval
  double length_m = 0.0;               ///< step length from the step-length model (uncorrected)
  double heading_increment_rad = 0.0;  ///< integral of the (tilt-compensated) yaw rate over the step, bias not removed
  double duration_s = 0.0;             ///< length of the interval the heading increment covers
  double quality = 1.0;                ///< detector confidence in [0, 1]
  // The front end's stated uncertainty of this step, 1-sigma; 0 means "not stated"
  // (an older writer), and the filter then takes its own configured noise.
  double length_sigma_m = 0.0;               ///< error of this step's length that does not persist to the next step
  double length_bias_sigma_m = 0.0;          ///< steady-state sigma of the length error that persists over many steps
  double heading_increment_sigma_rad = 0.0;  ///< error of heading_increment_rad from the gyro noise over the step
};

/// One satellite's measurement at a GNSS epoch, with the satellite state at
/// transmission time already computed (from the broadcast ephemeris or a simulator).
struct SatelliteMeasurement {
  int prn = 0;                 ///< PRN (or system-wide satellite number)
  char system = 'G';           ///< RINEX system letter: G, E, C, R, J
  double pseudorange_m = 0.0;  ///< measured pseudorange
  bool has_doppler = false;
  double pseudorange_rate_mps = 0.0;  ///< -lambda * Doppler, when has_doppler
  double cn0_dbhz = 0.0;              ///< carrier-to-noise density, 0 when unknown
  Eigen::Vector3d r_sat_ecef_m =
      Eigen::Vector3d::Zero();  ///< satellite position at transmission, ECEF at transmission time
  Eigen::Vector3d v_sat_ecef_mps = Eigen::Vector3d::Zero();  ///< satellite velocity, ECEF
  double sat_clock_m = 0.0;     ///< satellite clock correction times c (added to the satellite time)
  double elevation_rad = -1.0;  ///< elevation at the receiver if known (< 0 when unknown)
  double extra_delay_m = 0.0;   ///< modelled atmosphere delays to add to the predicted range
};

/// One satellite's carrier phase differenced in time (time-differenced
/// carrier phase) between an earlier epoch t0 and this one, on one signal
/// tracked without a slip in between: the ambiguity cancels, and what is
/// left is the change of range, of the clocks and of the atmosphere.
struct PhaseDifference {
  int prn = 0;
  char system = 'G';
  double delta_m = 0.0;  ///< phi(t) - phi(t0), in metres (cycles times the signal's wavelength)
  Eigen::Vector3d r_sat_ecef_m = Eigen::Vector3d::Zero();         ///< at transmission, now (as SatelliteMeasurement)
  Eigen::Vector3d r_sat_before_ecef_m = Eigen::Vector3d::Zero();  ///< at transmission, at t0
  double sat_clock_m = 0.0;         ///< c (dt_sv - group delay) now, as SatelliteMeasurement::sat_clock_m
  double sat_clock_before_m = 0.0;  ///< the same at t0, from the same ephemeris
  double delay_change_m = 0.0;      ///< modelled troposphere minus ionosphere on the carrier, now minus at t0
  double elevation_rad = -1.0;      ///< now (< 0 when unknown)
  double noise_factor = 1.0;        ///< its noise in units of one signal's (a combination of two bands: about 3)
};

/// The phase differences of one epoch against the epoch at t_before_s (the
/// same clock as the filter's epoch times).
struct PhaseDifferences {
  double t_before_s = 0.0;
  std::vector<PhaseDifference> satellites;
};

/// All satellites of one receiver epoch.
struct GnssEpoch {
  double t_s = 0.0;  ///< receiver time of the epoch, GPS time of week
  std::vector<SatelliteMeasurement> satellites;
  /// The receiver says its clock (bias and drift) is not continuous with its previous epoch's (the GNSS-only
  /// filter starts its clock states again; the WNS/GPS filter leaves a bias step to its jump rule).
  bool clock_reset = false;
  /// The carrier phase differenced against the receiver's previous epoch (none: no satellite);
  /// the WNS/GPS filter's use of it is in filter_phase.cpp.
  PhaseDifferences phase;
};

}  // namespace wns::nav
