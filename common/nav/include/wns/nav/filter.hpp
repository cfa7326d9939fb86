// The WNS/GPS integration filter (model.md section III): 9 error states,
// propagated at step rate, updated by raw pseudoranges from however many
// satellites are visible (tightly coupled), or by position fixes (loosely
// coupled baseline), closed-loop corrected after every update.
#pragma once

#include "wns/nav/geodesy.hpp"
#include "wns/nav/mechanization.hpp"
#include "wns/nav/state_index.hpp"
#include "wns/nav/types.hpp"

#include <string>
#include <vector>

namespace wns::nav {

/// How the error dynamics are discretized between steps.
enum class Discretization {
  kPaperContinuous,  ///< (17) evaluated per step, Phi = exp(F T), velocity random walk noise
  kExactStep,        ///< the exact linearization of one step of the mechanization
};

/// Where a GNSS epoch that falls between two steps is linearized.
enum class EpochTiming {
  kExtrapolateLastStep,  ///< at arrival, position carried from the last step with its velocity (the paper)
  kInterpolateNextStep,  ///< held until the step that contains it, position interpolated inside that step
};

/// Options of the filter; every sigma is 1-sigma. Filled by hand in tests, by the scenario or config loader otherwise.
struct FilterOptions {
  Discretization discretization = Discretization::kPaperContinuous;
  EpochTiming epoch_timing = EpochTiming::kExtrapolateLastStep;

  double init_position_sigma_m = 0.5;
  double init_velocity_sigma_mps = 0.05;
  double init_heading_sigma_rad = 10.0 * kDegToRad;
  double init_step_length_sigma_m = 0.05;
  double init_gyro_bias_sigma_radps = 0.1 * kDegToRad;
  double init_clock_bias_sigma_m = 1.0e5;
  double init_clock_drift_sigma_mps = 10.0;

  ProcessNoise noise;

  double pseudorange_sigma_m = 1.5;          ///< pseudorange noise at zenith
  bool elevation_weighting = false;          ///< sigma(el) = sigma / sin(el) when the elevation is known
  double pseudorange_rate_sigma_mps = 0.1;   ///< Doppler noise when Doppler rows are used
  bool use_doppler = false;

  bool multipath_states = false;             ///< add a first-order Gauss-Markov multipath state per satellite
  double multipath_sigma_m = 1.0;            ///< its steady-state sigma
  double multipath_correlation_s = 60.0;     ///< its correlation time

  double gate_alpha = 1.0e-3;                ///< false-alarm probability of the per-satellite chi-square gate (1 dof)
  double standing_after_s = 2.0;             ///< after this long without a step the walker is taken to stand still
};

/// Checks every option; returns one message per bad value (empty when valid).
std::vector<std::string> validate(const FilterOptions& options);

/// What one GNSS or fix update did.
struct UpdateReport {
  double t_s = 0.0;
  bool held = false;                ///< held for the next step (kInterpolateNextStep), applied later
  int used = 0;                     ///< measurements that passed the gate and were applied
  int rejected = 0;                 ///< measurements excluded by the gate
  std::vector<int> rejected_prns;
  double nis = 0.0;                 ///< z^T S^-1 z of the applied measurements
  int nis_dof = 0;
  std::vector<std::string> warnings;
};

/// What one step did, including epochs held for it (kInterpolateNextStep).
struct StepReport {
  std::vector<UpdateReport> updates;
  std::vector<std::string> warnings;
};

/// The filter's navigation output after a step or an update.
struct NavSolution {
  double t_s = 0.0;
  Vec2 d_ne_m = Vec2::Zero();
  Geodetic position;
  Vec2 v_ne_mps = Vec2::Zero();
  double heading_rad = 0.0;
  double step_length_m = 0.0;
  double step_length_correction_m = 0.0;
  double gyro_bias_radps = 0.0;
  double clock_bias_m = 0.0;
  double clock_drift_mps = 0.0;
  Mat9 covariance = Mat9::Zero();
};

/// The initial WNS state.
struct FilterStart {
  double t_s = 0.0;
  Vec2 d_ne_m = Vec2::Zero();
  double heading_rad = 0.0;
  double clock_bias_m = 0.0;
  double clock_drift_mps = 0.0;
};

/// Everything a filter holds right after a step, so that another process can
/// go on from it exactly (a fusion instance taking over a wearer). Epochs held
/// for the next step (kInterpolateNextStep) are not part of it: after a step
/// there are none.
struct FilterSnapshot {
  Geodetic origin;                 ///< P0 of the local frame
  WnsNominal nominal;
  Mat9 covariance = Mat9::Zero();
  /// Multipath states (multipath_states): satellite keys (system << 8 | prn),
  /// estimates, and covariance blocks with the WNS states (9 x K) and among themselves (K x K).
  std::vector<int> multipath_keys;
  Eigen::VectorXd multipath_m;
  Eigen::MatrixXd multipath_cross;
  Eigen::MatrixXd multipath_cov;
};
/// One message per inconsistency (sizes, non-finite values); empty when usable.
std::vector<std::string> validate(const FilterSnapshot& s);

class WnsGpsFilter {
 public:
  WnsGpsFilter(const FilterOptions& options, const LocalFrame& frame, const FilterStart& start);
  /// Goes on from a snapshot (validate() it first; the options must be those it was made with).
  WnsGpsFilter(const FilterOptions& options, const FilterSnapshot& snapshot);
  FilterSnapshot snapshot() const;

  /// Propagates the WNS and its error covariance by one step.
  StepReport on_step(const StepEvent& step);
  /// (28), (29) tightly coupled pseudorange (and optionally Doppler) update.
  /// With kInterpolateNextStep the epoch is held and applied at the next step; the report says so.
  UpdateReport on_epoch(const GnssEpoch& epoch);
  /// Loosely coupled update with a horizontal position fix (moved distance) and its covariance.
  UpdateReport on_position_fix(double t_s, const Vec2& d_ne_m, const Mat2& covariance_m2, double gate_alpha);

  NavSolution solution() const;
  const WnsNominal& nominal() const { return nominal_; }
  const Mat9& covariance() const { return p_; }
  const LocalFrame& frame() const { return frame_; }

 private:
  UpdateReport apply_epoch(const GnssEpoch& epoch);
  /// Time from the state to a measurement and whether the velocity carries the position there.
  double lever_s(double t_s) const;
  void correct(const Vec9& dx);
  void joseph_update(const MatH& h, const VecZ& z, const VecZ& r_diag, UpdateReport& report);
  /// The same update over the state augmented with the multipath states; mp_col[i] is row i's
  /// multipath state or -1.
  void joseph_update_augmented(const MatH& h, const std::vector<int>& mp_col, const VecZ& z, const VecZ& r_diag,
                               UpdateReport& report);
  /// The multipath state of a satellite, created at its prior when first seen.
  int multipath_index(char system, int prn);

  FilterOptions options_;
  LocalFrame frame_;
  WnsNominal nominal_;
  Mat9 p_;
  std::vector<GnssEpoch> held_;
  double pseudorange_gate_;
  // Multipath states (multipath_states): estimate per satellite and the
  // covariance blocks with the 9 WNS states (9 x K) and among themselves (K x K).
  std::vector<int> mp_key_;
  Eigen::VectorXd mp_m_;
  Eigen::MatrixXd p_bm_;
  Eigen::MatrixXd p_mm_;
};

}  // namespace wns::nav
