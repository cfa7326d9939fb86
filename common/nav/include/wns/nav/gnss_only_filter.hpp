// GNSS-only navigation, for receivers without a wearable: an extended Kalman
// filter on the receiver's ECEF position and velocity, its clock drift and
// one clock bias per satellite system, with a constant-velocity motion model
// driven by white acceleration and a two-state clock model (Groves,
// "Principles of GNSS, Inertial, and Multisensor Integrated Navigation
// Systems", 2nd ed., 9.4.2.2-9.4.2.4). Updated by pseudoranges and, when the
// receiver gives them, pseudorange rates; every measurement passes its own
// 1-dof chi-square gate first, as in the WNS/GPS filter.
//
// Multi-frequency epochs (on_epoch with a MultiFrequencyEpoch) take the
// point solver's measurement model (point_solver.hpp (S1)-(S4)): every code
// of every band, a receiver band bias state per (system, band) other than
// the system's rank-0 band (random walk of band_bias_psd_m2ps from
// band_bias_init_sigma_m, added when the band first appears), and the
// epoch-wide ionosphere parameters q as three random-walk states (from
// iono_init_sigma, PSD iono_psd). Each satellite's residual r_i and common
// error eps_i enter its codes as the block covariance (S2), white from
// epoch to epoch as the code noise is; the block is whitened by chol(C_i),
// gated as a whole (chi-square with one degree of freedom per code) and
// applied row by row. (S5) With satellite_error_states, eps_i (the broadcast
// orbit and clock error, the troposphere's residual) is instead one
// first-order Gauss-Markov state per satellite, x' = -x / tau + w, with
// sigma_eps_i as its stationary sigma, entering each of the satellite's codes
// with coefficient 1; and so is each code's inter-signal bias, entering that
// code alone, its sigma taken out of the code's white sigma_ij.
//
// Time-differenced carrier phase (the PhaseDifferences argument of
// on_epoch) enters before the codes, as a measurement of the displacement
// since the filter's previous epoch: the state at that epoch is kept as a
// clone (stochastic cloning), the differences are linearized in both, and
// the receiver clock's change, common to every satellite, is eliminated by
// differencing against one satellite, so that a receiver clock step does not
// reach them (gnss_only_phase.cpp, (T1)-(T4)).
//
// (S6) The codes and rates of an epoch are applied one block (or row) after
// another, each gated on the covariance the ones before it left. Through the
// code blocks only the lower triangle of P is kept: block k's
//   A_k = P_k-1 H_k^T
// reads P(i, j) for i < j as P(j, i), over the nonzero columns of H_k, and
//   P_k = P_k-1 - W_k^T W_k,  W_k = L_k^-1 A_k^T,
// is written on the lower triangle, three columns of W_k^T at a time; the
// upper triangle is mirrored once, after the last block. In exact arithmetic
// the same gates, gains and states as writing the whole of P after every
// block, for half its cost.
//
// (S7) The rates touch only the velocity and the drift, the columns S of
// B = P(:, S) (4 of them). Each rate's gain lies in the span of B: after
// rates 1..k-1, P_k-1 = P - B M B^T with M 4 x 4, so rate k takes
//   g = h - M C h (C = B(S, :)),  s = h^T C g + r,
//   x += B g nu / s,  M += g g^T / s,
// the same gate and gain as on the whole covariance, and P -= B M B^T is
// one rank-4 update after the last rate, however many there are. The phase
// differences' update has rank 6 in the same way (gnss_only_phase.cpp (T4)).
#pragma once

#include "wns/nav/noise_scale.hpp"
#include "wns/nav/point_solver.hpp"
#include "wns/nav/smoother.hpp"
#include "wns/nav/state_index.hpp"
#include "wns/nav/types.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wns::nav {

/// The code noise factor's options: a floor of 1 (GnssOnlyOptions::code_noise).
inline NoiseScaleOptions code_noise_defaults() {
  NoiseScaleOptions o;
  o.min_scale = 1.0;
  return o;
}

/// Options of the GNSS-only filter; every sigma is 1-sigma, every PSD two-sided per axis.
struct GnssOnlyOptions {
  std::string systems = "G";                ///< one clock bias state per letter, in this order
  double accel_psd_horizontal_m2ps3 = 1.0;  ///< walking: accelerations of about 1 m/s^2 over a second
  double accel_psd_vertical_m2ps3 = 0.01;
  double clock_bias_psd_m2ps = 1.0;    ///< white frequency noise of a receiver TCXO, with margin
  double clock_drift_psd_m2ps3 = 0.1;  ///< random-walk frequency noise
  double pseudorange_sigma_m = 3.0;    ///< at zenith
  bool elevation_weighting = true;     ///< sigma / sin(el) when the elevation is known
  double pseudorange_rate_sigma_mps = 0.3;
  bool use_doppler = true;
  double gate_alpha = 1.0e-3;  ///< false-alarm probability of each measurement's gate
  double init_velocity_sigma_mps = 3.0;
  double init_clock_drift_sigma_mps = 100.0;
  // The broadcast-model path (on_epoch with a GnssEpoch), for the receivers whose noise no model states (a
  // phone: its code errors measured 2.5 times its own stated uncertainty, its Doppler's a third of it):
  /// The code and the rate noise learned from the innovations (noise_scale.hpp (N1)-(N2)), each a factor on
  /// the nominal variance of pseudorange_sigma_m and pseudorange_rate_sigma_mps (their elevation weighting
  /// kept). Off by default: on a geodetic receiver the rates' factor falls to its true tenth, the velocity
  /// then holds the position still for minutes, and the code's persistent errors, white in this path, are
  /// averaged as if they were not (Nagoya GPS L1 without the phase: 4.7% of epochs inside the 95% ellipse
  /// against 100% with the nominal model). wns-gnss turns it on for phone logs.
  bool adapt_noise = false;
  /// The code's factor is not taken below 1: pseudorange_sigma_m holds the broadcast orbit, clock and
  /// atmosphere residuals, which persist over many epochs, so the state takes them in and the innovations do
  /// not show them (measured: Nagoya GPS L1 without the phase, a factor free to fall gives 1.3% of epochs
  /// inside the 95% ellipse, NEES 113). The rates' errors are white from epoch to epoch, and their factor is free.
  NoiseScaleOptions code_noise = code_noise_defaults();
  NoiseScaleOptions rate_noise;
  /// A receiver clock reset (GnssEpoch::clock_reset, MultiFrequencyEpoch::clock_reset): the sigma added to the
  /// clock biases, one step common to every system; the drift starts again from init_clock_drift_sigma_mps.
  double clock_reset_bias_sigma_m = 1000.0;
  double max_gap_s = 61.0;  ///< a longer gap between epochs asks for a new start (two epochs of a 30 s file, their time
                            ///< tags off by ms)
  // Multi-frequency epochs:
  double band_bias_init_sigma_m = 30.0;  ///< a receiver band bias is metres to tens of metres
  double band_bias_psd_m2ps = 1.0e-6;    ///< receiver hardware delays drift by millimetres over an hour
  /// Initial sigma of q (point_solver.hpp (S4)) in its units; 0: that component not estimated.
  IonoVector iono_init_sigma = IonoVector::Zero();
  /// PSD of q's random walk: by default each component may change by its initial sigma in an hour
  /// (the ionosphere's diurnal change), set by the caller with iono_init_sigma.
  IonoVector iono_psd = IonoVector::Zero();
  // Multi-frequency epochs: each satellite's slowly varying range errors (S5) as first-order Gauss-Markov
  // states instead of white from epoch to epoch, so that a filter that averages many epochs (the phase
  // differences hold it still) does not average them away: eps_i of point_solver.hpp (S2) (the broadcast
  // orbit and clock error, the troposphere's residual), and the inter-signal bias of each code whose
  // broadcast group delay is not its own (PathModel::code_bias_sigma_m).
  bool satellite_error_states = true;
  /// Its correlation time: the broadcast orbit and clock are renewed every 2 h and the troposphere changes
  /// over hours; half an hour is short of both, so the filter is not made too sure of their persistence.
  double satellite_error_tau_s = 1800.0;
  /// A satellite unseen for this long gives its state to the next new one (the state restarts from its prior).
  double satellite_error_reuse_s = 60.0;
  // Time-differenced carrier phase:
  bool use_phase_differences = true;
  /// Carrier phase error of one epoch, sigma^2 = a^2 + b^2 / sin^2(el) (RTKLIB 2.4.3 manual E.6.24, its
  /// defaults a = b = 3 mm); a difference of two epochs has twice that variance.
  double phase_sigma_a_m = 0.003;
  double phase_sigma_b_m = 0.003;
  /// What the models leave of the change of the atmosphere on the carrier (the ionosphere's rate, about
  /// 0.1 TECU/min = 0.3 mm/s on L1 quiet and ten times that active) and of the carrier multipath, per
  /// second of the difference.
  double phase_delay_rate_sigma_mps = 0.002;
};

/// One multi-frequency epoch: the satellites as the point solver takes them,
/// their models seen from the filter's predicted position (PathModel:
/// troposphere, broadcast ionosphere and its shape g_i, sigmas; usable false
/// below the mask), and the pseudorange rates (first band) of those that have them.
struct MultiFrequencyEpoch {
  bool clock_reset = false;  ///< the receiver's clock is not continuous with its previous epoch's
  std::vector<PointSatellite> satellites;
  std::vector<PathModel> models;
  std::vector<SatelliteMeasurement> rates;
};

/// Empty when the options are usable, else what is wrong, naming the field.
std::string validate(const GnssOnlyOptions& o);

/// What one epoch did.
struct GnssOnlyReport {
  int pseudoranges_used = 0;
  int pseudoranges_rejected = 0;  ///< by the gate
  int rates_used = 0;
  int rates_rejected = 0;
  int skipped_system = 0;         ///< satellites of a system without a clock state
  int phase_used = 0;             ///< phase differences applied
  int phase_rejected = 0;         ///< excluded by their gate (a slip the tracker did not see, or a fault)
  int phase_skipped = 0;          ///< not from the filter's previous epoch, or of a system without a clock state
  bool clock_jump = false;        ///< most pre-fit residuals out of their gates with one common offset
  double clock_jump_m = 0.0;      ///< the offset taken into the clock biases
  bool clock_reset = false;       ///< the epoch said the receiver clock was reset, and the clock states restarted
  bool drift_step = false;        ///< most pre-fit rate residuals out of their gates with one common offset
  double drift_step_mps = 0.0;    ///< the offset taken into the drift
  double code_noise_scale = 1.0;  ///< the code noise factor (N2) after the epoch (1: nominal)
  double rate_noise_scale = 1.0;  ///< the rate noise factor (N2) after the epoch
  bool restart_needed = false;    ///< gap too long, or most pseudoranges rejected even after a clock jump
  std::vector<std::string> warnings;
};

class GnssOnlyFilter {
 public:
  /// State indices (named, as the WNS filter's): position, velocity, drift, then one clock bias per system.
  static constexpr int kRx = 0;
  static constexpr int kVx = 3;
  static constexpr int kDrift = 6;
  static constexpr int kFirstBias = 7;

  explicit GnssOnlyFilter(const GnssOnlyOptions& options);

  /// Starts (or restarts) at a single point solution at receiver time t_s
  /// (continuous seconds): position and its covariance, and the clock bias
  /// of each solved system (letters in solved_systems, values in biases_m,
  /// sigma bias_sigma_m). A system of the options that was not solved starts
  /// at the first solved bias with unsolved_bias_sigma_m, wide enough for its
  /// inter-system bias.
  void start(double t_s, const Vec3& r_ecef_m, const Eigen::Matrix3d& position_covariance_m2,
             const std::string& solved_systems, const Eigen::VectorXd& biases_m, double bias_sigma_m,
             double unsolved_bias_sigma_m = 300.0);

  /// Predicts to t_s and applies the epoch's measurements: the phase differences (when given, and taken
  /// against the filter's previous epoch) first, then the codes, then the pseudorange rates.
  GnssOnlyReport on_epoch(double t_s, const GnssEpoch& epoch, const PhaseDifferences* phase = nullptr);
  /// The same with every band of every satellite (see the header).
  GnssOnlyReport on_epoch(double t_s, const MultiFrequencyEpoch& epoch, const PhaseDifferences* phase = nullptr);

  /// Every epoch from now on leaves its smoother record in records (nullptr: none), after
  /// its prediction and any clock jump (smoother.hpp, VectorSmootherRecord); start() leaves none.
  void record_for_smoothing(std::vector<VectorSmootherRecord>* records) { records_ = records; }

  bool started() const { return started_; }
  const GnssOnlyOptions& options() const { return o_; }
  Vec3 position_ecef_m() const { return x_.segment<3>(kRx); }
  Vec3 velocity_ecef_mps() const { return x_.segment<3>(kVx); }
  Eigen::Matrix3d position_covariance_ecef_m2() const { return p_.block<3, 3>(kRx, kRx); }
  const Eigen::VectorXd& state() const { return x_; }
  const Eigen::MatrixXd& covariance() const { return p_; }

  /// A linearized measurement at state x: predicted value and its row of H.
  struct Row {
    double predicted = 0.0;
    Eigen::RowVectorXd h;
  };
  /// (19) rho = |R(we tau) r_sat - r_u| + cb_s - c dt_sv + delays;
  /// H = [e', 0, 0, 1 at cb_s] (e: unit line of sight, satellite to user).
  static Row pseudorange_row(const Eigen::VectorXd& x, int bias_index, const SatelliteMeasurement& m);
  /// rho' = -e.(v_sat - v_u) + cd; H = [0, e', 1 at cd]: the position enters
  /// only through e, a part per million of the velocity term, and is left out.
  static Row rate_row(const Eigen::VectorXd& x, const SatelliteMeasurement& m);
  /// The same row over its four states only (kVx..kDrift, contiguous).
  struct RateRow {
    double predicted = 0.0;
    Eigen::Vector4d h;
  };
  static RateRow rate_at(const Eigen::VectorXd& x, const SatelliteMeasurement& m);
  /// (T1) One phase difference at the state now (x) and the cloned state at t0 (x0), both of n states:
  /// predicted value and its row over [x, x0] (2n columns; the common receiver clock change left out).
  static Row phase_difference_row(const Eigen::VectorXd& x, const Eigen::VectorXd& x0, const PhaseDifference& d);
  /// The same row over its six states only: the position now (x's kRx..) and the position then (x0's).
  struct PhaseRow {
    double predicted = 0.0;
    Eigen::RowVector3d h_now;
    Eigen::RowVector3d h_before;
  };
  static PhaseRow phase_difference_at(const Eigen::VectorXd& x, const Eigen::VectorXd& x0, const PhaseDifference& d);
  /// Index of a system's clock bias in the state, -1 when it has none.
  int bias_index(char system) const;
  /// Index of the first ionosphere parameter q_0 (q_N, q_E follow), -1 when none is estimated.
  int iono_index() const { return iono_index_; }
  /// Index of the receiver bias of a system's band, -1 when it has none (yet).
  int band_bias_index(char system, int band) const;
  /// Index of a satellite's error state (S5), -1 when it has none: band -1 for eps_i, else the bias of its
  /// code on that band (a signal whose broadcast group delay is not its own).
  int satellite_error_index(char system, int prn, int band = -1) const;
  /// The rows of one satellite's codes at state x, (S1) with (S4): predicted
  /// values and H (position, the system's clock, the band's bias, q).
  struct Block {
    Eigen::VectorXd predicted;
    Eigen::MatrixXd h;
    std::vector<Eigen::Index> cols;  ///< the columns where h is not zero, ascending
  };
  Block code_block(const Eigen::VectorXd& x, const PointSatellite& s, const PathModel& m) const;
  /// The same into b, whose buffers are reused.
  void code_block(const Eigen::VectorXd& x, const PointSatellite& s, const PathModel& m, Block& b) const;

  /// The transition and process noise over dt (exposed for the tests).
  Eigen::MatrixXd transition(double dt_s) const;
  Eigen::MatrixXd process_noise(double dt_s) const;

 private:
  void predict(double dt_s);
  void transition_rows(Eigen::Ref<Eigen::MatrixXd> m, double dt_s) const;
  /// Receivers step their clock (u-blox millisecond resets, Android's
  /// per-epoch FullBiasNanos): when most pre-fit pseudorange residuals v
  /// (innovation variances s) fail their gates, their median is taken into
  /// every clock bias, with its own size as the added uncertainty.
  void absorb_clock_jump(std::vector<double> v, const std::vector<double>& s, GnssOnlyReport& rep);
  /// A clock reset the receiver declared, centred on the medians of the pre-fit code and rate residuals.
  void reset_clock(std::vector<double> code_v, std::vector<double> rate_v, GnssOnlyReport& rep);
  /// The pre-fit code residuals and their variances of a broadcast-model epoch.
  void prefit_codes(const GnssEpoch& epoch, std::vector<double>& v, std::vector<double>& s) const;
  /// The pre-fit residuals of the rates the filter takes, and their innovation variances (nominal noise).
  void prefit_rates(const std::vector<SatelliteMeasurement>& rates, std::vector<double>& v,
                    std::vector<double>& s) const;
  std::vector<double> prefit_rates(const std::vector<SatelliteMeasurement>& rates) const;
  /// The clock-step rule (clock_step.hpp) on the rates, into the drift.
  void absorb_drift_step(const std::vector<SatelliteMeasurement>& rates, GnssOnlyReport& rep);
  void add_band_biases(const MultiFrequencyEpoch& epoch);
  /// The whitened block update with its chi-square gate; false when rejected.
  bool update_block(const Block& b, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& c);
  double block_gate(int dof) const;
  /// a = P H^T (n x m) from P's lower triangle (S6), over H's nonzero columns cols.
  void covariance_times_transpose(const Eigen::Ref<const Eigen::MatrixXd>& h, const std::vector<Eigen::Index>& cols,
                                  Eigen::Ref<Eigen::MatrixXd> a);
  /// h P h^T of a block's row r, from P's lower triangle.
  double projected_variance(const Block& b, Eigen::Index r) const;
  /// The first m columns of the gain buffer (n rows).
  Eigen::Ref<Eigen::MatrixXd> gain_buffer(Eigen::Index m);
  /// The rates, learning their noise when asked.
  void apply_rates(const std::vector<SatelliteMeasurement>& rates, bool learn_noise, GnssOnlyReport& rep);
  /// (T1)-(T4) on the joint of the state now and the clone of the previous epoch's.
  void apply_phase_differences(const PhaseDifferences& phase, double dt_s, GnssOnlyReport& rep);
  bool check_start(double t_s, GnssOnlyReport& rep);
  /// Scalar update with the 1-dof gate; false when rejected. predicted_variance (when given): h P h'.
  /// cols: the columns where h is not zero.
  bool update(const Eigen::RowVectorXd& h, const std::vector<Eigen::Index>& cols, double innovation, double variance,
              double* predicted_variance = nullptr);
  /// P -= T B^T for a symmetric T B^T (n x n), on the lower triangle only (S6).
  void subtract_symmetric_product(const Eigen::Ref<const Eigen::MatrixXd>& t,
                                  const Eigen::Ref<const Eigen::MatrixXd>& b);
  /// (S6) P -= W^T W given W^T (n x m), on the lower triangle only: the upper one is stale after it.
  void subtract_lower(const Eigen::Ref<const Eigen::MatrixXd>& w_t);
  /// (S6) The upper triangle copied from the lower one, when it is stale.
  void mirror_lower();
  /// q += Q(dt) on Q's nonzero entries.
  void add_process_noise(Eigen::Ref<Eigen::MatrixXd> q, double dt_s) const;
  double pseudorange_sigma_m(const SatelliteMeasurement& m) const;
  double rate_sigma_mps(const SatelliteMeasurement& m) const;

  GnssOnlyOptions o_;
  double gate_;
  bool started_ = false;
  double t_s_ = 0.0;
  Eigen::VectorXd x_;
  Eigen::MatrixXd p_;
  int iono_index_ = -1;
  /// A state added during the run, after the fixed ones: a receiver band bias or a satellite's error.
  struct Appended {
    bool satellite_error = false;  ///< else a band bias
    char system = 'G';
    int id = 0;                ///< the band, or the satellite's PRN
    int band = -1;             ///< satellite error: -1 for eps_i, else the band of the code's bias
    double last_seen_s = 0.0;  ///< satellite error: the last epoch that used it
    double sigma_m = 0.0;      ///< satellite error: its stationary sigma as last modelled
    static std::uint64_t key(bool satellite_error, char system, int id, int band);
  };
  std::vector<Appended> appended_;            ///< the state first_appended_state_ + k
  std::vector<std::uint64_t> appended_keys_;  ///< appended_[k]'s key
  int first_appended_state_ = 0;
  int appended_index(bool satellite_error, char system, int id, int band) const;
  void append_state(const Appended& a, double variance);
  /// (S5) The satellite error state of (system, prn, band), seen now with stationary sigma.
  void assign_satellite_error(char system, int prn, int band, double sigma_m);
  /// Gives each usable satellite of the epoch its error state (S5), reusing one left for satellite_error_reuse_s.
  void assign_satellite_errors(const MultiFrequencyEpoch& epoch);
  void white_part(const PointSatellite& sat, const PathModel& m, PathModel& white) const;
  /// An epoch's code blocks and their noise: the first ones of prepared_ are this epoch's, the buffers of
  /// every one kept from epoch to epoch.
  struct Prepared {
    std::size_t i = 0;  ///< the satellite
    Block block;
    Eigen::MatrixXd c;
  };
  std::vector<Prepared> prepared_;
  PathModel white_;
  NoiseScale code_noise_;                ///< (N2) of the broadcast-model path's codes
  NoiseScale rate_noise_;                ///< and of its rates
  std::array<double, 8> block_gates_{};  ///< chi2 thresholds of blocks of 1-8 codes
  /// (S6) Through an epoch's code blocks only p_'s lower triangle is up to date.
  bool upper_stale_ = false;
  Eigen::MatrixXd gain_;     ///< a block's P H^T, then its W^T
  Eigen::MatrixXd block_s_;  ///< a block's S, then its Cholesky factor
  Eigen::VectorXd block_v_;  ///< a block's whitened innovation L^-1 nu
  std::vector<VectorSmootherRecord>* records_ = nullptr;
  // The previous epoch's state (node k) as kept by check_start, its covariance, and its covariance with
  // the state now (rows: the state now): the phase differences' clone, and the smoother's record.
  Eigen::VectorXd before_x_;
  Eigen::MatrixXd before_p_;
  Eigen::MatrixXd cross_;
  double before_t_s_ = 0.0;
  /// The epoch's record from node k to the predicted state now (its first states: those node k had).
  void push_record();
};

}  // namespace wns::nav
