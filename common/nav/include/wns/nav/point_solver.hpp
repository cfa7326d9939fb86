// Single-point positioning: the one solver every caller uses (single point
// with fault exclusion in wns-gnss, the starts of the GNSS-only filter, the
// loosely coupled baseline, the fusion's first fix).
//
// An "uncombined" weighted least squares on the code of every band a
// satellite was tracked on. For code j of satellite i on frequency f_j,
// system s:
//
//   (S1) P_ij = |R(we tau) r_sat_i - r_u| + c_s + b_s,band(j) - c (dt_sv - TGD_j) + T_i
//               + (f_ref / f_j)^2 I_i + eps_i + e_ij
//
//   r_u       receiver position (ECEF), the only nonlinear unknown
//   c_s       receiver clock of system s (one per constellation: the
//             inter-system biases are their differences)
//   b_s,band  receiver bias of a band against the system's reference band
//             (the lowest-ranked band used in the epoch, whose b is 0)
//   T_i       modelled troposphere (the caller's model)
//   I_i       slant ionosphere on f_ref = 1575.42 MHz:
//
//   (S4) I_i = I_model_i + g_i^T q + r_i,   q_m ~ N(0, sigma_q,m^2),  r_i ~ N(0, sigma_I_i^2)
//
//             I_model_i the caller's broadcast model, q up to three
//             epoch-wide ionosphere parameters shared by every satellite (the
//             caller chooses what they mean through g_i = dI_i / dq: e.g. a
//             scale error of the model and the two horizontal gradients of
//             the vertical delay) and r_i the satellite's own residual
//   eps_i     the satellite's error common to its codes (orbit and clock,
//             troposphere residual), eps_i ~ N(0, sigma_eps_i^2)
//   e_ij      code noise and multipath, independent per code, sigma_ij
//
// A broadcast model's error is mostly a wrong level and a wrong gradient of
// the whole ionosphere, common to every satellite of the epoch: that part
// goes into q, which every dual-frequency satellite measures, and the
// remainder r_i is what a satellite's own codes must measure against the
// model.
//
// A satellite may also carry an observation of its ionosphere alone (the
// carrier-levelled geometry-free combination, iono_levelling.hpp):
//
//   (S3) L_i = I_i + beta_s,pair + e_L,   e_L ~ N(0, sigma_L^2)
//
// beta the receiver's inter-frequency bias of the band pair (scaled to
// f_ref), a global unknown like b; the priors fix its level.
//
// r_i and eps_i enter only satellite i's rows, so they are eliminated
// exactly: with k_j = (f_ref / f_j)^2 (1 for an (S3) row) and u_j = 1 for a
// code, 0 for an (S3) row, satellite i's rows carry the block covariance
//
//   (S2) C_i = diag(sigma_ij^2) + sigma_I_i^2 k k^T + sigma_eps_i^2 u u^T
//
// about the prior mean, and the global unknowns [r_u, c_s, b, q] are solved
// by Gauss-Newton on the rows whitened by chol(C_i), with q's prior as one
// more row per component (0 = q_m / sigma_q,m). The estimate of I_i follows as
// I_model + g^T q + sigma_I^2 k^T C_i^-1 v_i (v_i: satellite i's residuals).
// With one code per satellite and no q, (S2) is the scalar variance
// sigma^2 + sigma_I^2 + sigma_eps^2 of a broadcast-model single point.
// With two or more, the prior's sigmas weigh the broadcast model against
// the codes' own dual-frequency information: sigma_I -> infinity is the
// ionosphere-free combination, sigma_I -> 0 the (scaled) model alone.
//
// Fault detection and exclusion: the chi-square test of the whitened
// residuals (n - m degrees of freedom at 1 - false_alarm; q's prior rows
// count in n as q does in m) and, while it fails and redundancy remains,
// exclusion of the satellite whose code has the largest standardised
// residual w_j / sqrt(1 - a_j N^-1 a_j^T).
#pragma once

#include "wns/nav/geodesy.hpp"
#include "wns/nav/state_index.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace wns::nav {

constexpr double kIonoReference_hz = 1575.42e6;
constexpr int kMaxIonoParameters = 3;
using IonoVector = Eigen::Matrix<double, kMaxIonoParameters, 1>;

/// One code pseudorange of a satellite.
struct PointCode {
  double pseudorange_m = 0.0;
  double frequency_hz = kIonoReference_hz;
  double sat_clock_m = 0.0;      ///< c (dt_sv - group delay of this signal)
  int band = 0;                  ///< the caller's band identifier: one receiver bias per system and band
  int band_rank = 0;             ///< the band's preference in its system; the lowest rank used is the reference
  bool ionosphere_only = false;  ///< an (S3) row: pseudorange_m holds L_i, band the pair (never a reference)
};

struct PointSatellite {
  char system = 'G';
  int prn = 0;
  Vec3 r_sat_ecef_m = Vec3::Zero();  ///< at transmission, ECEF of the transmission time
  std::vector<PointCode> codes;      ///< at least one
};

/// Where a satellite is seen from the current position.
struct LookAngle {
  bool located = false;  ///< false while the position is far from the Earth's surface (no angles)
  double elevation_rad = 0.0;
  double azimuth_rad = 0.0;  ///< from north toward east
};

/// The caller's models of one satellite at the current position.
struct PathModel {
  bool usable = true;                          ///< false: not used (below the mask)
  double tropo_m = 0.0;                        ///< T_i
  double iono_ref_m = 0.0;                     ///< I_model_i, on kIonoReference_hz
  double iono_sigma_m = 0.0;                   ///< sigma_I_i of the residual r_i (0: none)
  IonoVector iono_shape = IonoVector::Zero();  ///< g_i = dI_i / dq (m per unit of each q_m)
  double common_sigma_m = 0.0;                 ///< sigma_eps_i
  std::vector<double> code_sigma_m;            ///< sigma_ij, one per code
  /// The part of each sigma_ij that is the signal's bias against the broadcast group delay (the same
  /// from epoch to epoch); empty, or one per code (0: none).
  std::vector<double> code_bias_sigma_m;
};

using PathModelFn = std::function<PathModel(std::size_t satellite, const Geodetic& user, const LookAngle& look)>;

struct PointSolverOptions {
  double false_alarm = 1e-3;  ///< significance of the chi-square test of the whitened residuals
  int max_exclusions = 3;
  int max_iterations = 10;
  double convergence_m = 1e-4;
  double max_gdop = 30.0;
  /// sigma_q,m of the epoch-wide ionosphere parameters q of (S4), in their units; 0: that q_m not estimated.
  IonoVector iono_parameter_sigma = IonoVector::Zero();
};

/// Empty when usable, else what is wrong, naming the field.
std::string validate(const PointSolverOptions& o);

struct PointSatelliteResult {
  bool used = false;
  std::string status;  ///< "used", "below mask", "excluded by FDE", "no convergence"
  LookAngle look;
  double tropo_m = 0.0;
  double iono_ref_m = 0.0;         ///< the estimate of I_i, (S4)
  std::vector<double> residual_m;  ///< per code: measured minus predicted at the solution (I_i and eps_i not removed)
  std::vector<double> sigma_m;     ///< per code: sqrt of the diagonal of C_i
};

struct BandBias {
  char system = 'G';
  int band = 0;
  double bias_m = 0.0;
};

struct PointSolution {
  bool ok = false;
  std::string error;
  Vec3 r_ecef_m = Vec3::Zero();
  std::string clock_systems;     ///< the system of each clock, in order
  Eigen::VectorXd clock_bias_m;  ///< c_s, m
  Eigen::MatrixXd covariance;    ///< of [x, y, z, clocks...], m^2
  Eigen::Matrix3d covariance_ned_m2 = Eigen::Matrix3d::Zero();
  std::vector<BandBias> band_biases;
  IonoVector iono_parameter = IonoVector::Zero();        ///< the estimate of q (0 where not estimated)
  IonoVector iono_parameter_sigma = IonoVector::Zero();  ///< its standard deviations
  int satellites_used = 0;
  int codes_used = 0;
  int exclusions = 0;
  double gdop = 0.0;
  double chi2 = 0.0;                             ///< sum of squared whitened residuals
  double chi2_threshold = 0.0;                   ///< at 1 - false_alarm with n - m degrees of freedom (0 when n = m)
  bool chi2_passed = false;                      ///< false also when there is no redundancy to test
  std::vector<PointSatelliteResult> satellites;  ///< one per input satellite, in order
};

/// (S2) of one satellite's rows: diag(sigma_ij^2) + sigma_I^2 k k^T + sigma_eps^2 u u^T
/// (m.code_sigma_m has one sigma per code).
Eigen::MatrixXd satellite_covariance(const PointSatellite& s, const PathModel& m);
/// The same into c, whose storage is reused when it has the size already.
void satellite_covariance(const PointSatellite& s, const PathModel& m, Eigen::MatrixXd& c);

/// The look angles of a satellite from a user (ECEF); not located when the
/// user is far from the Earth's surface.
LookAngle look_angle(const Vec3& r_sat_ecef_m, const Vec3& r_user_ecef_m);
/// The same with the user's NED-from-ECEF rotation given (one per epoch for many satellites).
LookAngle look_angle(const Vec3& r_sat_ecef_m, const Vec3& r_user_ecef_m, const Eigen::Matrix3d& ned_from_ecef);

/// Solves from r_guess_ecef_m (the Earth's centre works: angles and models
/// start once the iteration is near the surface).
PointSolution solve_point(const std::vector<PointSatellite>& satellites, const PathModelFn& model,
                          const Vec3& r_guess_ecef_m, const PointSolverOptions& options);

}  // namespace wns::nav
