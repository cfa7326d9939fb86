// WNS mechanization (model.md eq. 1-6) and the propagation of its error
// state at step rate (eq. 16-18), in the paper's continuous form and in an
// exact per-step form.
#pragma once

#include "wns/nav/state_index.hpp"
#include "wns/nav/types.hpp"

#include <limits>

namespace wns::nav {

/// The WNS's own (nominal) navigation state, closed-loop corrected by the filter.
struct WnsNominal {
  double t_s = 0.0;                       ///< time of the last step (or of the start)
  Vec2 d_ne_m = Vec2::Zero();             ///< moved distance from P0 at t_s, north and east
  Vec2 v_ne_mps = Vec2::Zero();           ///< velocity over the last step, north and east
  double heading_rad = 0.0;               ///< psi, from north toward east
  double step_length_correction_m = 0.0;  ///< subtracted from the step model's length
  double gyro_bias_radps = 0.0;           ///< compensated gyro z bias
  double clock_bias_m = 0.0;              ///< receiver clock bias at t_s
  double clock_drift_mps = 0.0;           ///< receiver clock drift
  double step_length_m = 0.0;             ///< corrected length of the last step
  double step_frequency_hz = 0.0;         ///< frequency of the last step (0 before the first)
  double step_duration_s = 0.0;           ///< interval of the last step (0 before the first)
};

/// One step of the mechanization:
///   psi_k = psi_{k-1} + dpsi_gyro - eps_hat * T_step   (heading from the gyro, bias compensated; (3))
///   l_k   = l_model - dl_hat,  s_k = l_k f_k            (1)
///   V^n   = s_k [cos psi_k, sin psi_k]                   (4)
///   D_k   = D_{k-1} + V^n / f_k                          (6)
///   cb_k  = cb_{k-1} + cd (t_k - t_{k-1})                (18)
WnsNominal mechanize_step(const WnsNominal& x, const StepEvent& step);

/// Inputs of one step's error propagation, taken from the nominal states before and after it.
struct StepMotion {
  double dt_s = 0.0;                 ///< t_k - t_{k-1} (clock propagation)
  double step_duration_s = 0.0;      ///< interval the heading increment covers
  double heading_rad = 0.0;          ///< psi_k
  double heading_rate_radps = 0.0;   ///< psi' over the step
  double length_m = 0.0;             ///< l_k
  double frequency_hz = 0.0;         ///< f_k
  double speed_mps = 0.0;            ///< s_k = l_k f_k
  double speed_rate_mps2 = 0.0;      ///< s' over the step
  double frequency_rate_hzps = 0.0;  ///< f' over the step
};
StepMotion step_motion(const WnsNominal& before, const WnsNominal& after);

/// (17), (18) the paper's continuous-time error dynamics F, evaluated for one step.
Mat9 paper_continuous_f(const StepMotion& m);

/// Noise statistics the propagation needs.
struct ProcessNoise {
  double heading_psd_rad2_per_s = 0.0;         ///< gyro angle random walk squared
  double gyro_bias_psd_rad2_per_s3 = 0.0;      ///< gyro bias random walk
  double step_length_white_sigma_m = 0.0;      ///< per-step white step length error
  double step_length_bias_psd_m2_per_s = 0.0;  ///< random walk of the step length bias
  /// The persisting part of the step length error as a first-order Gauss-Markov
  /// process: dl_k = a dl_{k-1} + w, a = exp(-dt / tau), var(w) = sigma^2 (1 - a^2).
  /// An infinite correlation time (the default) keeps the paper's random constant (8).
  double step_length_bias_sigma_m = 0.0;
  double step_length_correlation_s = std::numeric_limits<double>::infinity();
  double step_time_sigma_s = 0.0;        ///< error of each detected step instant
  double velocity_psd_m2_per_s3 = -1.0;  ///< paper model's velocity random walk; < 0: from the step errors
  double clock_bias_psd_m2_per_s = 0.0;
  double clock_drift_psd_m2_per_s3 = 0.0;
};

/// Receiver clock two-state random walk over dt: Qd = [Sb dt + Sd dt^3/3, Sd dt^2/2; Sd dt^2/2, Sd dt].
Eigen::Matrix2d clock_process_noise(const ProcessNoise& q, double dt_s);

/// The paper's discretization: Phi = exp(F T) (a finite series, F is nilpotent
/// within a step) and Qd from the continuous Q by its series to third order.
void paper_discrete_transition(const StepMotion& m, const ProcessNoise& q, Mat9& phi, Mat9& qd);

/// The exact linearization of one step of mechanize_step (the "exact_step" variant):
///   dpsi_k = dpsi_{k-1} + T eps + n_psi
///   dl_k   = a_l dl_{k-1} + n_lb                  (a_l = exp(-dt / tau_l), 1 for the random constant)
///   dD_k   = dD_{k-1} + u dl_k + l u_perp dpsi_k + u w_l,    u = [cos psi, sin psi], u_perp = [-sin psi, cos psi]
///   dV_k   = f u dl_k + s u_perp dpsi_k + f u w_l + l u w_f (velocity of this step, algebraic)
void exact_step_transition(const StepMotion& m, const ProcessNoise& q, Mat9& phi, Mat9& qd);

}  // namespace wns::nav
