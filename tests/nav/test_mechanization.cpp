#include "wns/nav/mechanization.hpp"

#include "eigen_test.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wns::nav;

namespace {

WnsNominal walking() {
  WnsNominal x;
  x.t_s = 100.0;
  x.d_ne_m = Vec2(10.0, -4.0);
  x.heading_rad = 0.6;
  x.step_length_m = 0.7;
  x.step_frequency_hz = 1.8;
  x.step_duration_s = 1.0 / 1.8;
  x.v_ne_mps = 0.7 * 1.8 * Vec2(std::cos(0.6), std::sin(0.6));
  x.step_length_correction_m = 0.02;
  x.gyro_bias_radps = 0.001;
  x.clock_bias_m = 50.0;
  x.clock_drift_mps = 0.3;
  return x;
}

StepEvent turning_step() {
  StepEvent s;
  s.t_s = 100.5;
  s.index = 42;
  s.frequency_hz = 2.0;
  s.duration_s = 0.5;
  s.length_m = 0.78;
  s.heading_increment_rad = 0.9;
  return s;
}

// The truth a nominal with error state x stands for (x = nominal - truth; eps = truth - nominal).
WnsNominal truth_of(const WnsNominal& n, const Eigen::VectorXd& x) {
  WnsNominal t = n;
  t.d_ne_m -= x.segment<2>(kDn);
  t.v_ne_mps -= x.segment<2>(kVn);
  t.heading_rad -= x(kPsi);
  t.step_length_correction_m += x(kL);
  t.step_length_m -= x(kL);
  t.gyro_bias_radps += x(kEps);
  t.clock_bias_m -= x(kCb);
  t.clock_drift_mps -= x(kCd);
  return t;
}

Eigen::VectorXd error_of(const WnsNominal& n, const WnsNominal& t) {
  Eigen::VectorXd x(kStateSize);
  x.segment<2>(kDn) = n.d_ne_m - t.d_ne_m;
  x.segment<2>(kVn) = n.v_ne_mps - t.v_ne_mps;
  x(kPsi) = n.heading_rad - t.heading_rad;
  x(kL) = t.step_length_correction_m - n.step_length_correction_m;
  x(kEps) = t.gyro_bias_radps - n.gyro_bias_radps;
  x(kCb) = n.clock_bias_m - t.clock_bias_m;
  x(kCd) = n.clock_drift_mps - t.clock_drift_mps;
  return x;
}

}  // namespace

TEST(Mechanization, OneStepMovesOneStepLengthAlongTheNewHeading) {
  const WnsNominal x = walking();
  const StepEvent s = turning_step();
  const WnsNominal y = mechanize_step(x, s);
  const double psi = x.heading_rad + s.heading_increment_rad - x.gyro_bias_radps * s.duration_s;
  EXPECT_NEAR(y.heading_rad, psi, 1e-15);
  const double l = s.length_m - x.step_length_correction_m;
  EXPECT_MATRIX_NEAR(y.d_ne_m - x.d_ne_m, l * Vec2(std::cos(psi), std::sin(psi)), 1e-12);
  EXPECT_MATRIX_NEAR(y.v_ne_mps, l * s.frequency_hz * Vec2(std::cos(psi), std::sin(psi)), 1e-12);
  EXPECT_NEAR(y.clock_bias_m, x.clock_bias_m + x.clock_drift_mps * 0.5, 1e-12);
}

TEST(Mechanization, ExactStepTransitionMatchesNumericalDifferentiationOfTheMechanization) {
  const WnsNominal before = walking();
  const StepEvent s = turning_step();
  const WnsNominal after = mechanize_step(before, s);
  const auto propagate_error = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return error_of(after, mechanize_step(truth_of(before, x), s));
  };
  Eigen::VectorXd h = Eigen::VectorXd::Constant(kStateSize, 1e-4);
  h(kEps) = 1e-6;
  const Eigen::MatrixXd numeric = wns::test::numerical_jacobian(propagate_error, Eigen::VectorXd::Zero(kStateSize), h);
  Mat9 phi;
  Mat9 qd;
  exact_step_transition(step_motion(before, after), ProcessNoise{}, phi, qd);
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(phi), numeric, 1e-7);
}

TEST(Mechanization, PaperVelocityErrorDynamicsMatchNumericalPerturbationOfEquation4) {
  // V(t) = l(t) f(t) [cos psi(t), sin psi(t)] with l, f, psi varying linearly;
  // the error dV = V(l + dl, psi + dpsi + eps t) - V(l, psi). F's velocity rows
  // are d/dt dV with respect to (dpsi, dl, eps) at t = 0.
  const double l0 = 0.7, l1 = 0.05, f0 = 1.8, f1 = 0.4, psi0 = 0.6, w = 0.9;
  const auto velocity_error = [&](double t, double dpsi, double dl, double eps) {
    const double l = l0 + l1 * t;
    const double f = f0 + f1 * t;
    const double psi = psi0 + w * t;
    const double pp = psi + dpsi + eps * t;
    return Vec2((l + dl) * f * std::cos(pp) - l * f * std::cos(psi),
                (l + dl) * f * std::sin(pp) - l * f * std::sin(psi));
  };
  const double ht = 1e-4;
  const auto rate_of_error = [&](const Eigen::VectorXd& p) -> Eigen::VectorXd {
    return (velocity_error(ht, p(0), p(1), p(2)) - velocity_error(-ht, p(0), p(1), p(2))) / (2.0 * ht);
  };
  const Eigen::MatrixXd numeric = wns::test::numerical_jacobian(rate_of_error, Eigen::VectorXd::Zero(3), 1e-4);

  StepMotion m;
  m.heading_rad = psi0;
  m.heading_rate_radps = w;
  m.length_m = l0;
  m.frequency_hz = f0;
  m.speed_mps = l0 * f0;
  m.speed_rate_mps2 = l1 * f0 + l0 * f1;
  m.frequency_rate_hzps = f1;
  const Mat9 f = paper_continuous_f(m);
  Eigen::MatrixXd analytic(2, 3);
  analytic << f(kVn, kPsi), f(kVn, kL), f(kVn, kEps), f(kVe, kPsi), f(kVe, kL), f(kVe, kEps);
  EXPECT_MATRIX_NEAR(analytic, numeric, 1e-6);
}

TEST(Mechanization, PaperDynamicsAreNilpotentSoTheSeriesDiscretizationIsExact) {
  StepMotion m;
  m.heading_rad = 0.3;
  m.heading_rate_radps = 0.2;
  m.length_m = 0.7;
  m.frequency_hz = 1.8;
  m.speed_mps = 1.26;
  m.speed_rate_mps2 = 0.1;
  m.frequency_rate_hzps = 0.05;
  const Mat9 f = paper_continuous_f(m);
  EXPECT_LT((f * f * f * f).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT((f * f * f).cwiseAbs().maxCoeff(), 0.1);
}

TEST(Mechanization, ProcessNoiseIsSymmetricPositiveSemidefinite) {
  ProcessNoise q;
  q.heading_psd_rad2_per_s = 1e-6;
  q.step_length_white_sigma_m = 0.03;
  q.step_time_sigma_s = 0.01;
  q.clock_bias_psd_m2_per_s = 0.009;
  q.clock_drift_psd_m2_per_s3 = 0.0355;
  const WnsNominal before = walking();
  const WnsNominal after = mechanize_step(before, turning_step());
  for (int variant = 0; variant < 2; ++variant) {
    Mat9 phi;
    Mat9 qd;
    if (variant == 0) paper_discrete_transition(step_motion(before, after), q, phi, qd);
    else exact_step_transition(step_motion(before, after), q, phi, qd);
    EXPECT_MATRIX_NEAR(Eigen::MatrixXd(qd), Eigen::MatrixXd(qd.transpose()), 1e-15);
    const Eigen::SelfAdjointEigenSolver<Mat9> eig(qd);
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12) << "variant " << variant;
  }
}
