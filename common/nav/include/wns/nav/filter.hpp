// The WNS/GPS integration filter (model.md section III): 9 error states,
// propagated at step rate, updated by raw pseudoranges from however many
// satellites are visible (tightly coupled), or by position fixes (loosely
// coupled baseline), closed-loop corrected after every update.
#pragma once

#include "wns/nav/geodesy.hpp"
#include "wns/nav/measurement_model.hpp"
#include "wns/nav/mechanization.hpp"
#include "wns/nav/smoother.hpp"
#include "wns/nav/state_index.hpp"
#include "wns/nav/types.hpp"

#include <limits>
#include <string>
#include <utility>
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

  /// The front end's per-step sigmas (StepEvent length_sigma_m, length_bias_sigma_m,
  /// heading_increment_sigma_rad), where stated (> 0), replace noise.step_length_white_sigma_m,
  /// noise.step_length_bias_sigma_m and noise.heading_psd_rad2_per_s * T for that step.
  bool use_step_sigmas = true;

  // Pseudorange error model (white part), after the RTKLIB manual 2.4.2 eq. (E.6.24)
  // for the elevation terms and the system factor, and the code-tracking (DLL) thermal
  // noise, whose variance goes as 1 / (C/N0) (Kaplan & Hegarty, Understanding GPS, 2nd
  // ed., sec. 5.6.2.1; the form of the SIGMA-epsilon model of Hartinger & Brunner 1999):
  //   sigma^2 = F_sys^2 [ sigma_el^2 + floor^2 + c_cn0 10^(-C/N0 / 10) ],
  //   sigma_el = pseudorange_sigma_m / max(sin el, 0.1) with elevation_weighting, else pseudorange_sigma_m.
  double pseudorange_sigma_m = 1.5;         ///< pseudorange noise at zenith
  bool elevation_weighting = false;         ///< sigma(el) = sigma / sin(el) when the elevation is known
  double pseudorange_floor_sigma_m = 0.0;   ///< elevation-independent term
  double cn0_noise_m2_hz = 0.0;             ///< c_cn0: variance times C/N0 (m^2 Hz); used when C/N0 is known
  std::string system_sigma_factors;         ///< F_sys per system, "E:1.5,C:2" (1 for a system not named)
  double pseudorange_rate_sigma_mps = 0.1;  ///< Doppler noise when Doppler rows are used
  bool use_doppler = false;

  bool multipath_states = false;             ///< add a first-order Gauss-Markov multipath state per satellite
  double multipath_sigma_m = 1.0;            ///< its steady-state sigma (at zenith with multipath_elevation_scaling)
  double multipath_correlation_s = 60.0;     ///< its correlation time
  bool multipath_elevation_scaling = false;  ///< multipath sigma / max(sin el, 0.1), as the white part

  /// One clock state per further system: its receiver clock minus that of
  /// clock_reference_system (GPS by default), a random walk, created when the
  /// system is first seen. Off, every system shares one clock (the paper's model).
  bool inter_system_bias_states = true;
  char clock_reference_system = 'G';
  double init_inter_system_bias_sigma_m = 100.0;
  double inter_system_bias_psd_m2_per_s = 1.0e-4;

  /// A zenith troposphere residual state (random constant), mapped by 1 / max(sin el, 0.1).
  bool troposphere_state = false;
  double troposphere_zenith_sigma_m = 0.1;

  /// Robust weighting of each pseudorange by its standardized innovation v = |z| / sqrt(S)
  /// against the prior (IGG-III, Yang, He & Xu 2001, J. Geodesy 75:109-116):
  /// v <= k0: R as modelled; k0 < v <= k1: R (v / k0) ((k1 - k0) / (k1 - v))^2;
  /// v > k1: rejected, k1 the gate sqrt(chi2_1(1 - gate_alpha)). The inflated R is the one
  /// the update and the covariance use.
  bool robust_weighting = false;
  double robust_k0 = 2.0;

  double gate_alpha = 1.0e-3;  ///< false-alarm probability of the per-satellite chi-square gate (1 dof)
  /// A receiver clock that stepped (a receiver's millisecond reset, or a first epoch beyond the clock's
  /// prior) puts most pseudoranges outside their gates by one common offset; taken into the clock
  /// bias as the GNSS-only filter does (filter_clock_jump.cpp (C1)-(C2)). Off, such an epoch is rejected.
  bool absorb_clock_jumps = true;
  double standing_after_s = 2.0;  ///< after this long without a step the walker is taken to stand still

  /// Time-differenced carrier phase (GnssEpoch::phase, filter_phase.cpp (P1)-(P4)): the change of
  /// range since the previous epoch, on a clone of the moved distance at that epoch, for the
  /// position, velocity, heading and step-length states between the two.
  bool use_phase_differences = true;
  /// Carrier phase error of one epoch, sigma^2 = a^2 + b^2 / sin^2(el) (RTKLIB 2.4.3 manual E.6.24, its
  /// defaults), twice for the difference of two epochs.
  double phase_sigma_a_m = 0.003;
  double phase_sigma_b_m = 0.003;
  /// The change of the atmosphere the model leaves, per second of the interval.
  double phase_delay_rate_sigma_mps = 0.002;
  /// The antenna's motion between two epochs that the step model does not describe, 1-sigma per axis:
  /// the sway inside a step and the gait's own unevenness (horizontal), the bob of the gait and the
  /// ground's slope (vertical: the filter has no height state).
  double phase_motion_horizontal_sigma_m = 0.05;
  double phase_motion_vertical_sigma_m = 0.1;

  /// Probability per pose that the true horizontal position lies outside the horizontal
  /// protection level (NavSolution::protection_level_m).
  double protection_level_risk = 1.0e-4;
};

/// Checks every option; returns one message per bad value (empty when valid).
std::vector<std::string> validate(const FilterOptions& options);

/// Parses system_sigma_factors ("E:1.5,C:2"); false with a message naming the bad entry.
bool parse_system_factors(const std::string& text, std::vector<std::pair<char, double>>& out, std::string& error);

/// What one GNSS or fix update did.
struct UpdateReport {
  double t_s = 0.0;
  bool held = false;       ///< held for the next step (kInterpolateNextStep), applied later
  int used = 0;            ///< measurements that passed the gate and were applied
  int rejected = 0;        ///< measurements excluded by the gate
  int downweighted = 0;    ///< measurements whose R the robust weighting inflated
  int phase_used = 0;      ///< phase differences applied
  int phase_rejected = 0;  ///< excluded by their joint gate
  int phase_skipped = 0;   ///< not against the epoch the clone holds, or fewer than 3
  std::vector<int> rejected_prns;
  bool clock_jump = false;    ///< a receiver clock step was taken into the clock bias before the gates
  double clock_jump_m = 0.0;  ///< its size
  double nis = 0.0;           ///< z^T S^-1 z of the applied measurements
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
  /// Horizontal protection level: the true position lies within this radius of
  /// d_ne_m except with probability FilterOptions::protection_level_risk (see protection_level_m()).
  double protection_level_m = 0.0;
};

/// The horizontal protection level of a 2x2 north-east covariance at risk p:
///   HPL = sqrt(-2 ln p) sigma_major,   sigma_major^2 the larger eigenvalue.
/// A 2-D Gaussian error with covariance P leaves the circle of radius r with
/// probability at most exp(-r^2 / (2 sigma_major^2)) (equality when P is round),
/// so the true position is outside HPL with probability at most p (fault-free;
/// faults the gate would pass are handled by the robust weighting's inflated R).
double protection_level_m(const Mat2& covariance_ne_m2, double risk);

/// The solution of a nominal state with its WNS covariance (a filtered or a smoothed node).
NavSolution solution_of(const WnsNominal& x, const Mat9& covariance, const LocalFrame& frame,
                        double protection_level_risk);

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
  Geodetic origin;  ///< P0 of the local frame
  WnsNominal nominal;
  Mat9 covariance = Mat9::Zero();
  /// States beyond the 9 (multipath per satellite, inter-system clock biases, the
  /// troposphere residual): keys (augmented_key()), estimates, and covariance blocks
  /// with the WNS states (9 x K) and among themselves (K x K).
  std::vector<int> multipath_keys;
  Eigen::VectorXd multipath_m;
  Eigen::MatrixXd multipath_cross;
  Eigen::MatrixXd multipath_cov;
  /// The epoch whose moved distance the clone states (kCloneNorthKey, kCloneEastKey) hold (NaN: none),
  /// and the epoch the next step will clone, with its lever from the step's time (NaN: none).
  double clone_t_s = std::numeric_limits<double>::quiet_NaN();
  double pending_clone_t_s = std::numeric_limits<double>::quiet_NaN();
  double pending_clone_lever_s = 0.0;
};
/// One message per inconsistency (sizes, non-finite values); empty when usable.
std::vector<std::string> validate(const FilterSnapshot& s);

/// Keys of the states beyond the 9: system * 1000 + prn for a satellite's multipath,
/// system * 1000 for a system's clock offset from the reference system, 1 for the
/// troposphere residual, 2 and 3 for the clone of the moved distance (north, east) at the last
/// epoch (filter_phase.cpp).
int multipath_key(char system, int prn);
int inter_system_bias_key(char system);
constexpr int kTroposphereKey = 1;
constexpr int kCloneNorthKey = 2;
constexpr int kCloneEastKey = 3;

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
  /// Every step from now on leaves its SmootherRecord in store (nullptr: none); a
  /// record the store fails to keep is a warning of that step.
  void record_for_smoothing(SmootherStore* store) { smoother_store_ = store; }
  /// The nominal, the augmented estimates and the covariance over all states:
  /// the node smooth() starts from.
  SmootherNode node() const;
  const WnsNominal& nominal() const { return nominal_; }
  const Mat9& covariance() const { return p_; }
  const LocalFrame& frame() const { return frame_; }

 private:
  /// A measurement row's entries on the augmented states: columns and coefficients.
  struct AugmentedRow {
    int n = 0;
    int col[3] = {-1, -1, -1};
    double coef[3] = {0.0, 0.0, 0.0};
  };

  /// One pseudorange of an epoch, linearized once for the clock-step test and the gates.
  struct PseudorangeRow {
    const SatelliteMeasurement* sat = nullptr;
    LinearizedMeasurement pr;
    double elevation_rad = 0.0;
    double variance_m2 = 0.0;  ///< pseudorange_variance() plus the clock's over the epoch's lever
    AugmentedRow ar;
  };

  UpdateReport apply_epoch(const GnssEpoch& epoch);
  /// (C1)-(C2) A clock step common to most of the rows taken into the clock bias (and into point and
  /// each row's prediction); with a smoother store, as a node of its own.
  void absorb_clock_jump(double t_s, std::vector<PseudorangeRow>& rows, EpochPoint& point, UpdateReport& report);
  /// A pseudorange's innovation z = h(x) + the augmented terms - measured, and its prior variance H P H^T.
  double prior_innovation(const LinearizedMeasurement& m, double measured, const AugmentedRow& ar,
                          double& s_prior) const;
  /// The elevation the epoch states, or the one seen from the epoch's point.
  static double elevation_rad(const SatelliteMeasurement& sat, const LinearizedMeasurement& pr, const Vec3& down);
  /// (P2)-(P4) The epoch's phase differences against the clone, then the epoch marked for cloning.
  void apply_phase_differences(const GnssEpoch& epoch, double dt_move_s, double dt_clock_s, UpdateReport& report);
  /// (P3)-(P4) for rows hf (over every state), innovations z and their covariance r.
  void gate_and_update_phase(const Eigen::MatrixXd& hf, const Eigen::VectorXd& z, const Eigen::MatrixXd& r,
                             UpdateReport& report);
  /// At a step: the clone states set to the moved distance at the epoch marked for cloning, the
  /// reset (smoother.hpp) the step's record carries; none without a marked epoch.
  std::vector<AugmentedReset> reset_clone();
  /// The clone's rows of the WNS states: D + V lever.
  static Eigen::Matrix<double, 2, kStateSize> clone_rows(double lever_s);
  /// The nominal moved distance there: D + V lever (clone_rows() applied to the nominal).
  Vec2 moved_at(double lever_s) const { return nominal_.d_ne_m + nominal_.v_ne_mps * lever_s; }
  /// The update of every state (the 9 and the augmented ones, full covariance p) by rows H with
  /// pht = P H^T, innovation z and its covariance s = H P H^T + R. Both p and pht are used as workspace.
  bool dense_update(Eigen::MatrixXd& p, Eigen::MatrixXd& pht, const Eigen::MatrixXd& s, const Eigen::VectorXd& z,
                    double& nis);
  ProcessNoise step_noise(const StepEvent& step) const;
  /// Returns each augmented state's transition a_i (x_i <- a_i x_i + w_i).
  Eigen::VectorXd propagate_augmented(const Mat9& phi, double dt_s);
  double pseudorange_variance(const SatelliteMeasurement& sat, double elevation_rad) const;
  AugmentedRow pseudorange_augmentation(const SatelliteMeasurement& sat, double elevation_rad);
  /// Time from the state to a measurement and whether the velocity carries the position there.
  double lever_s(double t_s) const;
  void correct(const Vec9& dx);
  void joseph_update(const MatH& h, const VecZ& z, const VecZ& r_diag, UpdateReport& report);
  /// The same update over the state augmented with the further states (joseph_update when there are none).
  void joseph_update_augmented(const MatH& h, const std::vector<AugmentedRow>& aug, const VecZ& z, const VecZ& r_diag,
                               UpdateReport& report);
  /// The covariance over the 9 WNS states and the augmented ones, in that order.
  Eigen::MatrixXd full_covariance() const;
  /// The augmented state with this key, created at its prior when first needed.
  int augmented_index(int key, double prior_sigma);

  FilterOptions options_;
  LocalFrame frame_;
  WnsNominal nominal_;
  Mat9 p_;
  std::vector<GnssEpoch> held_;
  double pseudorange_gate_;
  std::vector<std::pair<char, double>> system_factor_;
  // Augmented states (multipath, inter-system bias, troposphere): estimates and the
  // covariance blocks with the 9 WNS states (9 x K) and among themselves (K x K).
  std::vector<int> mp_key_;
  Eigen::VectorXd mp_m_;
  Eigen::MatrixXd p_bm_;
  Eigen::MatrixXd p_mm_;
  std::vector<double> mp_prior_var_;  ///< per augmented state: its prior (multipath: steady-state) variance
  double clone_t_s_ = std::numeric_limits<double>::quiet_NaN();
  double pending_clone_t_s_ = std::numeric_limits<double>::quiet_NaN();
  double pending_clone_lever_s_ = 0.0;
  SmootherStore* smoother_store_ = nullptr;
  double last_epoch_t_s_ = 0.0;       ///< the last epoch applied (the start, or a snapshot's step, before one)
  bool last_epoch_stepped_ = false;   ///< whether that epoch took a clock step (C2)
  std::vector<PseudorangeRow> rows_;  ///< workspace of apply_epoch()
};

}  // namespace wns::nav
