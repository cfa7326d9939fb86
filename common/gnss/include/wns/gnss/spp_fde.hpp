// Single-point positioning of a receiver epoch: the candidates' codes on
// every band they carry through the one point solver
// (wns/nav/point_solver.hpp) with a receiver clock per system and a
// receiver bias per further band, the slant ionosphere of each satellite
// estimated with the broadcast Klobuchar model as its prior, Saastamoinen
// troposphere, elevation mask, elevation and C/N0 weights, and fault
// detection and exclusion (chi-square test of the whitened residuals,
// exclusion of the satellite with the largest standardised residual).
//
// The ionosphere (point_solver.hpp (S4)): every satellite's slant delay on
// L1 is
//
//   I_i = K_i + K_i q_0 + F_i (d_N,i q_N + d_E,i q_E) + r_i     with a broadcast Klobuchar model K_i
//   I_i = F_i (q_0 + d_N,i q_N + d_E,i q_E) + r_i               without one (q_0 the vertical delay)
//
// F_i the model's obliquity factor, d_i the north and east distance (km) of
// the satellite's pierce point from the user's (IS-GPS-200 Figure 20-4),
// q_0 the model's scale error, q_N and q_E the horizontal gradients of the
// vertical delay (m/km) and r_i the satellite's own residual. The same model
// holds for one band or several: the solver weighs each satellite's
// dual-frequency code against the model by their variances. Every sigma is a
// published error budget, none is fitted to a test file:
//   sigma_q0 = 0.5 with the model: IS-GPS-200 20.3.3.5.2.5, the model is
//     designed to remove at least about 50 % of the RMS delay.
//   sigma_q0 = 15 m without one: about 90 TECU, a solar-maximum daytime
//     vertical delay.
//   sigma_qN = sigma_qE = 4 mm/km: the nominal vertical ionospheric gradient
//     sigma_vig of GBAS (RTCA DO-253, the LAAS ionosphere model). A gradient
//     acts on a single-frequency range like a horizontal position shift, so
//     the gradients are estimated only in epochs with at least
//     min_dual_frequency_for_gradients satellites of two or more bands
//     (the band pairs' receiver bias and the three q need four).
//   sigma_r = 0.5 K_i with the model: the same 50 % of IS-GPS-200 read per
//     satellite, as RTKLIB does (ERR_BRDCI), so that a single-frequency
//     epoch is weighed as the broadcast-model single point always was (the
//     shared q_0 adds a common part that mostly goes into the clocks). The
//     alternative reading, RTCA DO-229 Appendix J.2.3's T_iono / 5 term
//     (0.2 K_i), was measured too: Nagoya defaults 0.981 m, GEONET 0.827 m,
//     but the single-frequency figures regress (Nagoya G+E L1 2.909 m against
//     2.752 m, Android median 9.950 m against 9.385 m). The model's night-time
//     term (5 ns vertical) keeps K_i, so sigma_r, above about 0.75 m x F_i.
//   sigma_r = F_i x 4.5 m without a model: DO-229 J.2.3's vertical error
//     tau_vert at 20-55 deg magnetic latitude.
// Code noise per signal: elevation and C/N0 (WeightModel), and the
// inter-signal bias a broadcast group delay leaves when it is not the
// signal's own (group_delay_broadcast()): sigma 0.28 m, the RMS over the
// GPS satellites of the IGS-recommended P1-C1 biases of January 2005
// (IGS Mail 5078, from CODE's monthly estimates: 0.92 ns).
#pragma once

#include "wns/gnss/corrections.hpp"
#include "wns/gnss/measurements.hpp"

#include <wns/nav/point_solver.hpp>
#include <wns/nav/types.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wns::gnss {

struct SppFdeOptions {
  double elevation_mask_rad = 10.0 * 3.14159265358979323846 / 180.0;
  bool ionosphere = true;   ///< Klobuchar from the navigation file
  bool troposphere = true;  ///< Saastamoinen, standard atmosphere
  WeightModel weights;
  double inter_signal_bias_sigma_m = 0.28;
  double iono_scale_sigma = 0.5;        ///< sigma_q of the model's scale error (see above)
  double iono_residual_fraction = 0.5;  ///< sigma_r / K_i (see above)
  double iono_gradient_sigma_m_per_km = 0.004;
  int min_dual_frequency_for_gradients = 4;
  double iono_vertical_sigma_without_model_m = 15.0;
  double iono_vertical_residual_without_model_m = 4.5;  ///< sigma_r / F_i
  /// (S3) rows of the carrier-levelled ionosphere in the solution (off by default: see
  /// tests/gnss/test_acceptance.cpp for their measured effect).
  bool levelled_rows = false;
  double false_alarm = 1e-3;  ///< significance of the chi-square test of the weighted residuals
  int max_exclusions = 3;
  int max_iterations = 10;
  double convergence_m = 1e-4;
  double max_gdop = 30.0;
};

/// Empty when usable, else what is wrong, naming the field.
std::string validate(const SppFdeOptions& o);

struct SatelliteResidual {
  char system = 'G';
  int prn = 0;
  double elevation_rad = 0.0;
  double azimuth_rad = 0.0;
  double iono_m = 0.0;  ///< slant ionosphere on the first band: the estimate, (S4)
  double tropo_m = 0.0;
  double residual_m = 0.0;  ///< first band: measured minus predicted at the solution (model ionosphere)
  double sigma_m = 0.0;     ///< first band
  int codes = 0;            ///< bands used
  bool used = false;
  std::string status;  ///< "used", "below mask", "excluded by FDE"
};

struct SppFdeResult {
  bool ok = false;
  std::string error;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  std::string clock_systems;     ///< the system of each clock parameter, in order
  Eigen::VectorXd clock_bias_m;  ///< receiver clock per system, m
  Eigen::MatrixXd covariance;    ///< of [x, y, z, clocks...], m^2
  Eigen::Matrix3d covariance_ned_m2 = Eigen::Matrix3d::Zero();
  std::vector<wns::nav::BandBias> band_biases;  ///< receiver bias of each further band (band: the Band enumerator)
  int satellites_used = 0;
  int codes_used = 0;
  double gdop = 0.0;
  double chi2 = 0.0;            ///< weighted sum of squared residuals
  double chi2_threshold = 0.0;  ///< at 1 - false_alarm with n - m degrees of freedom (0 when n = m)
  bool chi2_passed = false;     ///< false also when there is no redundancy to test
  wns::nav::IonoVector iono_parameter = wns::nav::IonoVector::Zero();  ///< the estimate of q (see the header)
  wns::nav::IonoVector iono_parameter_sigma = wns::nav::IonoVector::Zero();
  std::vector<SatelliteResidual> residuals;  ///< one per candidate, in order
  wns::nav::GnssEpoch epoch;                 ///< the used satellites with atmosphere delays, for the filter
};

/// The candidates as the point solver takes them: every band's code (and
/// the (S3) row of a candidate with a levelled ionosphere).
std::vector<wns::nav::PointSatellite> point_satellites(const CandidateSet& cs);

/// The models and sigmas of a candidate seen from user (see the header):
/// what the single point and the GNSS-only filter weigh its codes with.
wns::nav::PathModel point_path_model(const Candidate& c, const CandidateSet& cs, const KlobucharParameters& klob,
                                     const SppFdeOptions& o, const wns::nav::Geodetic& user,
                                     const wns::nav::LookAngle& look);

/// sigma_q of the epoch's ionosphere parameters: the scale (or vertical
/// delay) always, the gradients when min_dual_frequency_for_gradients
/// candidates have two or more bands; zero without o.ionosphere.
wns::nav::IonoVector iono_parameter_sigma(const CandidateSet& cs, const KlobucharParameters& klob,
                                          const SppFdeOptions& o);

SppFdeResult solve_spp_fde(const CandidateSet& candidates, const KlobucharParameters& klobuchar,
                           const Eigen::Vector3d& r_guess_ecef_m, const SppFdeOptions& options);

}  // namespace wns::gnss
