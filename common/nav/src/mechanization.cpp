#include "wns/nav/mechanization.hpp"

#include "wns/nav/geodesy.hpp"

#include <algorithm>
#include <cmath>

namespace wns::nav {

WnsNominal mechanize_step(const WnsNominal& x, const StepEvent& step) {
  WnsNominal y = x;
  const double dt_s = step.t_s - x.t_s;
  y.t_s = step.t_s;
  // (3) heading integrated from the gyro (the front end's increment), bias compensated.
  y.heading_rad = x.heading_rad + step.heading_increment_rad - x.gyro_bias_radps * step.duration_s;
  // (1) s = l f with the filter-corrected step length.
  y.step_length_m = step.length_m - x.step_length_correction_m;
  y.step_frequency_hz = step.frequency_hz;
  y.step_duration_s = step.duration_s;
  const double speed_mps = y.step_length_m * step.frequency_hz;
  // (4) V^n = C_b^n V^b.
  y.v_ne_mps = Vec2(speed_mps * std::cos(y.heading_rad), speed_mps * std::sin(y.heading_rad));
  // (6) D += V^n / f.
  y.d_ne_m = x.d_ne_m + y.v_ne_mps / step.frequency_hz;
  // (18) clock bias integrates the drift.
  y.clock_bias_m = x.clock_bias_m + x.clock_drift_mps * dt_s;
  return y;
}

StepMotion step_motion(const WnsNominal& before, const WnsNominal& after) {
  StepMotion m;
  m.dt_s = after.t_s - before.t_s;
  m.step_duration_s = after.step_duration_s;
  const double t = after.step_duration_s;
  m.heading_rad = after.heading_rad;
  m.length_m = after.step_length_m;
  m.frequency_hz = after.step_frequency_hz;
  m.speed_mps = after.step_length_m * after.step_frequency_hz;
  const double speed_before = before.step_length_m * before.step_frequency_hz;
  m.heading_rate_radps = (after.heading_rad - before.heading_rad) / t;
  m.speed_rate_mps2 = (m.speed_mps - speed_before) / t;
  m.frequency_rate_hzps = (after.step_frequency_hz - before.step_frequency_hz) / t;
  return m;
}

Mat9 paper_continuous_f(const StepMotion& m) {
  const double c = std::cos(m.heading_rad);
  const double s = std::sin(m.heading_rad);
  const double spd = m.speed_mps;
  const double spd_dot = m.speed_rate_mps2;
  const double f = m.frequency_hz;
  const double f_dot = m.frequency_rate_hzps;
  const double psi_dot = m.heading_rate_radps;
  Mat9 fm = Mat9::Zero();
  // (17) dD' = dV
  fm(kDn, kVn) = 1.0;
  fm(kDe, kVe) = 1.0;
  // (17) dV' = F_va dpsi + F_vl dl + F_vgb eps
  //   F_va  = [-s' sin psi - s psi' cos psi,  s' cos psi - s psi' sin psi]
  //   F_vl  = [ f' cos psi - f psi' sin psi,  f' sin psi + f psi' cos psi]
  //   F_vgb = [-s sin psi,                    s cos psi]
  fm(kVn, kPsi) = -spd_dot * s - spd * psi_dot * c;
  fm(kVe, kPsi) = spd_dot * c - spd * psi_dot * s;
  fm(kVn, kL) = f_dot * c - f * psi_dot * s;
  fm(kVe, kL) = f_dot * s + f * psi_dot * c;
  fm(kVn, kEps) = -spd * s;
  fm(kVe, kEps) = spd * c;
  // (9) dpsi' = eps_z
  fm(kPsi, kEps) = 1.0;
  // (18) F_clock = [0 1; 0 0]
  fm(kCb, kCd) = 1.0;
  return fm;
}

namespace {

/// dl_k = a dl_{k-1} + w over dt: a = exp(-dt / tau) and var(w) = sigma^2 (1 - a^2) of the
/// Gauss-Markov part plus the random walk psd dt (a = 1 for an infinite tau).
void step_length_decay(const ProcessNoise& q, double dt_s, double& a, double& var_m2) {
  a = std::isfinite(q.step_length_correlation_s) ? std::exp(-dt_s / q.step_length_correlation_s) : 1.0;
  var_m2 = q.step_length_bias_psd_m2_per_s * dt_s +
           q.step_length_bias_sigma_m * q.step_length_bias_sigma_m * (1.0 - a * a);
}

}  // namespace

Eigen::Matrix2d clock_process_noise(const ProcessNoise& q, double dt_s) {
  const double sb = q.clock_bias_psd_m2_per_s;
  const double sd = q.clock_drift_psd_m2_per_s3;
  Eigen::Matrix2d qc;
  qc << sb * dt_s + sd * dt_s * dt_s * dt_s / 3.0, sd * dt_s * dt_s / 2.0, sd * dt_s * dt_s / 2.0, sd * dt_s;
  return qc;
}

void paper_discrete_transition(const StepMotion& m, const ProcessNoise& q, Mat9& phi, Mat9& qd) {
  // (16) w = [0, 0, w_vn, w_ve, w_psi, w_l, 0, w_cb, w_cd]. By default the
  // velocity noise carries the white step-length error sigma_l and the
  // frequency error sigma_f = f^2 sqrt(2) sigma_t of one step as a velocity
  // random walk over the step.
  const double t = m.step_duration_s;
  const double sigma_f_hz = m.frequency_hz * m.frequency_hz * std::sqrt(2.0) * q.step_time_sigma_s;
  const double q_v =
      q.velocity_psd_m2_per_s3 >= 0.0
          ? q.velocity_psd_m2_per_s3
          : (std::pow(m.frequency_hz * q.step_length_white_sigma_m, 2) + std::pow(m.length_m * sigma_f_hz, 2)) / t;
  Mat9 qc = Mat9::Zero();
  qc(kVn, kVn) = q_v;
  qc(kVe, kVe) = q_v;
  qc(kPsi, kPsi) = q.heading_psd_rad2_per_s;
  qc(kL, kL) = q.step_length_bias_psd_m2_per_s;
  qc(kEps, kEps) = q.gyro_bias_psd_rad2_per_s3;
  // A finite step-length correlation: dl' = -dl / tau + w, psd 2 sigma^2 / tau (F then is
  // no longer nilpotent and the third-order series below is an approximation in t / tau).
  const bool gauss_markov_length = std::isfinite(q.step_length_correlation_s);
  if (gauss_markov_length) {
    qc(kL, kL) += 2.0 * q.step_length_bias_sigma_m * q.step_length_bias_sigma_m / q.step_length_correlation_s;
  }

  // F changes with the heading inside a turning step: integrate over
  // sub-intervals of at most 5 deg of turn, F held at each one's midpoint.
  const double turn_rad = m.heading_rate_radps * t;
  const int n_sub = std::min(32, 1 + static_cast<int>(std::abs(turn_rad) / (5.0 * kPi / 180.0)));
  const double h = t / n_sub;
  for (int i = 0; i < n_sub; ++i) {
    StepMotion mi = m;
    mi.heading_rad = m.heading_rad - turn_rad * (1.0 - (i + 0.5) / n_sub);
    Mat9 f = paper_continuous_f(mi);
    if (gauss_markov_length) f(kL, kL) = -1.0 / q.step_length_correlation_s;
    const Mat9 fh = f * h;
    const Mat9 fh2 = fh * fh;
    // F is nilpotent (D <- V <- psi <- eps; cb <- cd): F^4 = 0, so the series is exact
    // (for the random-constant step length of (8)).
    // Phi = I + F h + (F h)^2 / 2 + (F h)^3 / 6
    const Mat9 phi_i = Mat9::Identity() + fh + fh2 / 2.0 + fh2 * fh / 6.0;
    // Qd_i = Qc h + (F Qc + Qc F^T) h^2/2 + (F^2 Qc + 2 F Qc F^T + Qc F^2T) h^3/6
    const Mat9 fq = f * qc;
    const Mat9 qd_i = qc * h + (fq + fq.transpose()) * (h * h / 2.0) +
                      (f * fq + 2.0 * fq * f.transpose() + (f * fq).transpose()) * (h * h * h / 6.0);
    if (i == 0) {
      phi = phi_i;
      qd = qd_i;
    } else {
      phi = phi_i * phi;
      qd = phi_i * qd * phi_i.transpose() + qd_i;
    }
  }
  // The clock block runs over the time between steps, integrated exactly.
  phi(kCb, kCd) = m.dt_s;
  qd.block<2, 2>(kCb, kCb) = clock_process_noise(q, m.dt_s);
  qd = (0.5 * (qd + qd.transpose())).eval();
}

void exact_step_transition(const StepMotion& m, const ProcessNoise& q, Mat9& phi, Mat9& qd) {
  const double t = m.step_duration_s;
  const double c = std::cos(m.heading_rad);
  const double s = std::sin(m.heading_rad);
  const Vec2 u(c, s);
  const Vec2 u_perp(-s, c);
  const double l = m.length_m;
  const double f = m.frequency_hz;
  const double spd = m.speed_mps;

  double a_l = 1.0;
  double var_lb = 0.0;
  step_length_decay(q, m.dt_s, a_l, var_lb);
  // Heading and step length rows first; position and velocity use their new values.
  Mat9 a = Mat9::Identity();  // x_k = a x_{k-1} + g n
  a(kPsi, kEps) = t;
  a(kL, kL) = a_l;  // dl_k = a_l dl_{k-1} + n_lb
  // dD_k = dD_{k-1} + u a_l dl_{k-1} + l u_perp (dpsi_{k-1} + T eps)
  a.block<2, 1>(kDn, kL) = a_l * u;
  a.block<2, 1>(kDn, kPsi) = l * u_perp;
  a.block<2, 1>(kDn, kEps) = l * t * u_perp;
  // dV_k = f u a_l dl_{k-1} + s u_perp (dpsi_{k-1} + T eps): the velocity of this step, no memory of the last one.
  a.block<2, 2>(kVn, kVn).setZero();
  a.block<2, 1>(kVn, kL) = a_l * f * u;
  a.block<2, 1>(kVn, kPsi) = spd * u_perp;
  a.block<2, 1>(kVn, kEps) = spd * t * u_perp;
  a(kCb, kCd) = m.dt_s;
  phi = a;

  // Noise n = [w_l, n_psi, w_f, n_lb, n_eps] and its input matrix g (9x5).
  Eigen::Matrix<double, kStateSize, 5> g = Eigen::Matrix<double, kStateSize, 5>::Zero();
  g.block<2, 1>(kDn, 0) = u;           // white step length moves the step end along track
  g.block<2, 1>(kDn, 1) = l * u_perp;  // heading noise rotates this step
  g.block<2, 1>(kVn, 0) = f * u;
  g.block<2, 1>(kVn, 1) = spd * u_perp;
  g.block<2, 1>(kVn, 2) = l * u;  // frequency error scales the speed
  g(kPsi, 1) = 1.0;
  g(kL, 3) = 1.0;  // the step-length error's own noise moves this step too
  g.block<2, 1>(kDn, 3) = u;
  g.block<2, 1>(kVn, 3) = f * u;
  g(kEps, 4) = 1.0;
  const double sigma_f_hz = f * f * std::sqrt(2.0) * q.step_time_sigma_s;
  Eigen::Matrix<double, 5, 1> var;
  var << q.step_length_white_sigma_m * q.step_length_white_sigma_m, q.heading_psd_rad2_per_s * t,
      sigma_f_hz * sigma_f_hz, var_lb, q.gyro_bias_psd_rad2_per_s3 * t;
  qd = g * var.asDiagonal() * g.transpose();
  qd.block<2, 2>(kCb, kCb) = clock_process_noise(q, m.dt_s);
  qd = (0.5 * (qd + qd.transpose())).eval();
}

}  // namespace wns::nav
