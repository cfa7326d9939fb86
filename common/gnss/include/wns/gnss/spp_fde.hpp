// Single-point positioning on single-frequency code with a receiver clock
// per system, broadcast ionosphere, Saastamoinen troposphere, elevation
// mask, elevation and C/N0 weights, and fault detection and exclusion:
// a chi-square test of the weighted residuals and, while it fails and
// redundancy remains, exclusion of the satellite with the largest
// standardised residual.
#pragma once

#include "wns/gnss/corrections.hpp"
#include "wns/gnss/measurements.hpp"

#include <wns/nav/types.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wns::gnss {

struct SppFdeOptions {
  double elevation_mask_rad = 10.0 * 3.14159265358979323846 / 180.0;
  bool ionosphere = true;    ///< Klobuchar from the navigation file
  bool troposphere = true;   ///< Saastamoinen, standard atmosphere
  WeightModel weights;
  double false_alarm = 1e-3; ///< significance of the chi-square test of the weighted residuals
  int max_exclusions = 3;
  int max_iterations = 10;
  double convergence_m = 1e-4;
  double max_gdop = 30.0;
};

struct SatelliteResidual {
  char system = 'G';
  int prn = 0;
  double elevation_rad = 0.0;
  double azimuth_rad = 0.0;
  double iono_m = 0.0;
  double tropo_m = 0.0;
  double residual_m = 0.0;  ///< measured minus predicted at the solution
  double sigma_m = 0.0;
  bool used = false;
  std::string status;       ///< "used", "below mask", "excluded by FDE"
};

struct SppFdeResult {
  bool ok = false;
  std::string error;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  std::string clock_systems;          ///< the system of each clock parameter, in order
  Eigen::VectorXd clock_bias_m;       ///< receiver clock per system, m
  Eigen::MatrixXd covariance;         ///< of [x, y, z, clocks...], m^2
  Eigen::Matrix3d covariance_ned_m2 = Eigen::Matrix3d::Zero();
  int satellites_used = 0;
  double gdop = 0.0;
  double chi2 = 0.0;             ///< weighted sum of squared residuals
  double chi2_threshold = 0.0;   ///< at 1 - false_alarm with n - m degrees of freedom (0 when n = m)
  bool chi2_passed = false;      ///< false also when there is no redundancy to test
  std::vector<SatelliteResidual> residuals;  ///< one per candidate, in order
  wns::nav::GnssEpoch epoch;     ///< the used satellites with atmosphere delays, for the filter
};

/// Chi-square quantile for dof degrees of freedom at probability p
/// (Wilson-Hilferty; exact to ~1 % above 3 degrees of freedom, exact for 1 and 2).
double chi2_quantile(int dof, double p);

SppFdeResult solve_spp_fde(const CandidateSet& candidates, const KlobucharParameters& klobuchar,
                           const Eigen::Vector3d& r_guess_ecef_m, const SppFdeOptions& options);

}  // namespace wns::gnss
