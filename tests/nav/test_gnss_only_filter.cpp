// GNSS-only filter: its measurement rows and process model against
// numerical derivatives and integrals, its consistency (NEES) over a fixed-seed
// Monte Carlo, and its behaviour with fewer than four satellites, a receiver
// clock jump and bad options.
#include "eigen_test.hpp"
#include "gnss_only_sim.hpp"

#include <wns/nav/geodesy.hpp>
#include <wns/nav/gnss_only_filter.hpp>
#include <wns/nav/range_model.hpp>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

namespace wns::nav {
namespace {

using namespace wns::nav::gnss_sim;

Eigen::VectorXd some_state(int n) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  x.segment<3>(F::kRx) = ecef_from_geodetic(kSite) + Vec3(3.0, -2.0, 1.0);
  x.segment<3>(F::kVx) = Vec3(0.7, -1.1, 0.2);
  x(F::kDrift) = 12.0;
  for (int k = F::kFirstBias; k < n; ++k) x(k) = 1.0e4 + 10.0 * k;
  return x;
}

TEST(GnssOnlyFilter, PseudorangeRowIsTheDerivativeOfThePredictedRange) {
  const int n = F::kFirstBias + 2;
  const Eigen::VectorXd x = some_state(n);
  for (const SatelliteMeasurement& m : six_satellites()) {
    const int b = F::kFirstBias + 1;
    const auto f = [&](const Eigen::VectorXd& xx) {
      return Eigen::VectorXd::Constant(1, F::pseudorange_row(xx, b, m).predicted);
    };
    // The row leaves out the Sagnac rotation's dependence on the user position
    // (we tau, about 6e-6 of the line of sight).
    EXPECT_TRUE(test::matrix_near(F::pseudorange_row(x, b, m).h, test::numerical_jacobian(f, x, 1e-3), 2e-5));
  }
}

TEST(GnssOnlyFilter, RateRowIsTheDerivativeOfThePredictedRateInVelocityAndDrift) {
  const int n = F::kFirstBias + 1;
  const Eigen::VectorXd x = some_state(n);
  for (const SatelliteMeasurement& m : six_satellites()) {
    const auto f = [&](const Eigen::VectorXd& xx) {
      return Eigen::VectorXd::Constant(1, F::rate_row(xx, m).predicted);
    };
    const Eigen::MatrixXd num = test::numerical_jacobian(f, x, 1e-3);
    const Eigen::RowVectorXd h = F::rate_row(x, m).h;
    // Velocity and drift exactly; the position part, left out of H, is below 1e-3 of the velocity part.
    EXPECT_TRUE(test::matrix_near(h.segment(F::kVx, 4), num.block(0, F::kVx, 1, 4), 1e-6));
    EXPECT_LT(num.block(0, F::kRx, 1, 3).norm(), 1e-3 * h.segment<3>(F::kVx).norm());
  }
}

// Phi = exp(F dt) and Q = integral of Phi(s) G S G' Phi(s)' ds (Van Loan's
// matrix exponential), from the continuous model: r' = v, v' = w_a,
// cb_s' = cd + w_b,s, cd' = w_d.
TEST(GnssOnlyFilter, TransitionAndProcessNoiseAreTheDiscretizedContinuousModel) {
  GnssOnlyOptions o;
  o.systems = "GE";
  F f(o);
  f.start(0.0, ecef_from_geodetic(kSite), Eigen::Matrix3d::Identity(), "G", Eigen::VectorXd::Constant(1, 0.0), 1.0);
  const int n = F::kFirstBias + 2;
  Eigen::MatrixXd fc = Eigen::MatrixXd::Zero(n, n);
  fc.block<3, 3>(F::kRx, F::kVx).setIdentity();
  fc(F::kFirstBias, F::kDrift) = fc(F::kFirstBias + 1, F::kDrift) = 1.0;
  const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(kSite);
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);  // G S G' of the white noises
  s.block<3, 3>(F::kVx, F::kVx) =
      ned.transpose() *
      Vec3(o.accel_psd_horizontal_m2ps3, o.accel_psd_horizontal_m2ps3, o.accel_psd_vertical_m2ps3).asDiagonal() * ned;
  s(F::kDrift, F::kDrift) = o.clock_drift_psd_m2ps3;
  s(F::kFirstBias, F::kFirstBias) = s(F::kFirstBias + 1, F::kFirstBias + 1) = o.clock_bias_psd_m2ps;
  for (double dt : {0.2, 1.0, 5.0}) {
    Eigen::MatrixXd vl = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    vl.topLeftCorner(n, n) = -fc * dt;
    vl.topRightCorner(n, n) = s * dt;
    vl.bottomRightCorner(n, n) = fc.transpose() * dt;
    const Eigen::MatrixXd e = vl.exp();
    const Eigen::MatrixXd phi = e.bottomRightCorner(n, n).transpose();
    const Eigen::MatrixXd q = phi * e.topRightCorner(n, n);
    EXPECT_TRUE(test::matrix_near(f.transition(dt), phi, 1e-9)) << "dt " << dt;
    EXPECT_TRUE(test::matrix_near(f.process_noise(dt), q, 1e-9 * std::max(1.0, q.norm()))) << "dt " << dt;
  }
}

TEST(GnssOnlyFilter, MonteCarloPositionVelocityNeesIsInItsChiSquareBand) {
  constexpr int kRuns = 50;
  constexpr int kEpochs = 100;
  GnssOnlyOptions o;
  double sum = 0.0;
  int count = 0;
  for (int run = 0; run < kRuns; ++run) {
    Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(1000 + run)};
    F f(o);
    start_run(f, sim);  // truth: the filter's start plus a draw from its initial covariance
    const F model = f;
    for (int k = 1; k <= kEpochs; ++k) {
      sim.truth = model.transition(1.0) * sim.truth + gaussian(model.process_noise(1.0), sim.rng);
      const GnssOnlyReport rep = f.on_epoch(k, sim.epoch(k, six_satellites()));
      ASSERT_FALSE(rep.restart_needed) << "run " << run << " epoch " << k;
      if (k > 10) {
        sum += nees(f, sim.truth, F::kRx, 6);
        ++count;
      }
    }
  }
  // Mean of 6-dof NEES; the 95 % band of chi2(6 x 50) / 50 is [5.08, 7.00]
  // (the epochs of one run are correlated, so the runs set the band).
  const double mean = sum / count;
  std::printf("GNSS-only filter mean position-velocity NEES %.3f over %d runs\n", mean, kRuns);
  EXPECT_GT(mean, 5.08);
  EXPECT_LT(mean, 7.00);
}

// With two satellites the position drifts; the filter must know by how much:
// the horizontal error stays inside its own covariance (2-dof NEES below the
// 0.999 quantile, 13.82) on every epoch of the outage.
TEST(GnssOnlyFilter, TwoSatellitesForThirtySecondsKeepAPositionOnEveryEpochWithinItsCovariance) {
  GnssOnlyOptions o;
  Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(7)};
  F f(o);
  f.start(0.0, ecef_from_geodetic(kSite), Eigen::Matrix3d::Identity() * 9.0, "G", Eigen::VectorXd::Constant(1, 0.0),
          3.0);
  sim.truth = f.state();
  sim.truth.segment<3>(F::kVx) = LocalFrame::ned_from_ecef_rotation(kSite).transpose() * Vec3(1.2, 0.5, 0.0);
  const std::vector<SatelliteMeasurement> all = six_satellites();
  const std::vector<SatelliteMeasurement> two = {all[0], all[3]};
  double worst_before = 0.0;
  double worst_during = 0.0;
  for (int k = 1; k <= 150; ++k) {
    sim.truth = f.transition(1.0) * sim.truth;  // steady walk, clock steady
    const bool outage = k > 100 && k <= 130;
    const GnssOnlyReport rep = f.on_epoch(k, sim.epoch(k, outage ? two : all));
    ASSERT_FALSE(rep.restart_needed) << "epoch " << k;
    const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(kSite);
    const Vec3 e = ned * (f.position_ecef_m() - sim.truth.segment<3>(F::kRx));
    const double horizontal = e.head<2>().norm();
    if (k > 60 && k <= 100) worst_before = std::max(worst_before, horizontal);
    if (outage) {
      worst_during = std::max(worst_during, horizontal);
      const Eigen::Matrix2d p = (ned * f.position_covariance_ecef_m2() * ned.transpose()).topLeftCorner<2, 2>();
      EXPECT_LT(e.head<2>().dot(p.ldlt().solve(e.head<2>())), 13.82) << "epoch " << k;
      EXPECT_EQ(rep.pseudoranges_used, 2) << "epoch " << k;
    }
  }
  std::printf("horizontal error: worst %.2f m with six satellites, %.2f m in 30 s with two\n", worst_before,
              worst_during);
  EXPECT_GT(worst_during, worst_before);  // the outage is felt
}

TEST(GnssOnlyFilter, AReceiverClockJumpIsTakenIntoTheClockNotRejected) {
  GnssOnlyOptions o;
  Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(11)};
  F f(o);
  f.start(0.0, ecef_from_geodetic(kSite), Eigen::Matrix3d::Identity() * 9.0, "G", Eigen::VectorXd::Constant(1, 0.0),
          3.0);
  sim.truth = f.state();
  for (int k = 1; k <= 40; ++k) {
    sim.truth = f.transition(1.0) * sim.truth;
    if (k == 20) sim.truth(F::kFirstBias) += 299792.458;  // a 1 ms receiver clock step
    const GnssOnlyReport rep = f.on_epoch(k, sim.epoch(k, six_satellites()));
    EXPECT_EQ(rep.clock_jump, k == 20) << "epoch " << k;
    EXPECT_FALSE(rep.restart_needed) << "epoch " << k;
    if (k == 20) {
      EXPECT_NEAR(rep.clock_jump_m, 299792.458, 20.0);
    }
  }
  EXPECT_LT((f.position_ecef_m() - sim.truth.segment<3>(F::kRx)).norm(), 10.0);
}

TEST(GnssOnlyFilter, AGapLongerThanTheLimitAsksForARestart) {
  GnssOnlyOptions o;
  F f(o);
  f.start(0.0, ecef_from_geodetic(kSite), Eigen::Matrix3d::Identity(), "G", Eigen::VectorXd::Zero(1), 1.0);
  const GnssOnlyReport rep = f.on_epoch(o.max_gap_s + 1.0, GnssEpoch{});
  EXPECT_TRUE(rep.restart_needed);
  ASSERT_EQ(rep.warnings.size(), 1u);
}

TEST(GnssOnlyFilter, BadOptionsAreNamed) {
  GnssOnlyOptions o;
  EXPECT_EQ(validate(o), "");
  o.systems = "GG";
  EXPECT_EQ(validate(o), "systems: 'G' given twice");
  o = GnssOnlyOptions{};
  o.pseudorange_sigma_m = -1.0;
  EXPECT_EQ(validate(o), "pseudorange_sigma_m: must be > 0");
  o = GnssOnlyOptions{};
  o.gate_alpha = 1.0;
  EXPECT_EQ(validate(o), "gate_alpha: must be in (0, 1)");
}

}  // namespace
// ---- Multi-frequency epochs: the point solver's model (S1)-(S4) in the filter ----

namespace {

constexpr double kL2_hz = 1227.60e6;
constexpr double kL5_hz = 1176.45e6;

struct MultiTruth {
  Vec3 r_ecef_m = ecef_from_geodetic(kSite) + Vec3(2.0, -1.0, 0.5);
  double clock_m = 500.0;
  double l2_bias_m = -2.5;
  double l5_bias_m = 1.5;
  IonoVector q = IonoVector(0.3, 0.002, -0.001);
};

GnssOnlyOptions multi_options() {
  GnssOnlyOptions o;
  o.iono_init_sigma = IonoVector(0.5, 0.004, 0.004);
  o.iono_psd = o.iono_init_sigma.array().square() / 3600.0;
  o.use_doppler = false;
  return o;
}

PathModel multi_model(const SatelliteMeasurement& m, std::size_t codes) {
  PathModel p;
  const double f = 1.0 + 16.0 * std::pow(0.53 - m.elevation_rad / 3.14159265358979, 3.0);
  p.iono_ref_m = 3.0 * f;
  p.iono_shape = IonoVector(p.iono_ref_m, f * 700.0 * std::cos(m.prn), f * 700.0 * std::sin(2.0 * m.prn));
  p.iono_sigma_m = 0.05;
  p.code_sigma_m.assign(codes, 0.3);
  return p;
}

// Three bands per satellite from (S1) with (S4), r_i = 0, plus code noise of sigma_m.
MultiFrequencyEpoch multi_epoch(const MultiTruth& t, std::mt19937& rng, double sigma_m) {
  std::normal_distribution<double> noise(0.0, sigma_m);
  MultiFrequencyEpoch e;
  for (const SatelliteMeasurement& m : six_satellites()) {
    PointSatellite s;
    s.prn = m.prn;
    s.r_sat_ecef_m = m.r_sat_ecef_m;
    const PathModel model = multi_model(m, 3);
    const RangeGeometry g = range_geometry(m.r_sat_ecef_m, t.r_ecef_m);
    const double iono_m = model.iono_ref_m + model.iono_shape.dot(t.q);
    const double freqs[] = {kIonoReference_hz, kL2_hz, kL5_hz};
    const double biases[] = {0.0, t.l2_bias_m, t.l5_bias_m};
    for (int j = 0; j < 3; ++j) {
      PointCode c;
      c.frequency_hz = freqs[j];
      c.band = j;
      c.band_rank = j;
      c.sat_clock_m = 3.0 * m.prn;
      const double k = std::pow(kIonoReference_hz / freqs[j], 2.0);
      c.pseudorange_m = predicted_pseudorange_m(g, t.clock_m + biases[j], c.sat_clock_m, k * iono_m) + noise(rng);
      s.codes.push_back(c);
    }
    e.satellites.push_back(s);
    e.models.push_back(model);
  }
  return e;
}

}  // namespace

TEST(GnssOnlyFilter, MultiFrequencyCodeBlockIsTheDerivativeOfThePredictedCodes) {
  std::mt19937 rng(7);
  const MultiTruth t;
  GnssOnlyFilter f(multi_options());
  f.start(0.0, t.r_ecef_m, Eigen::Matrix3d::Identity(), "G", Eigen::VectorXd::Constant(1, t.clock_m), 1.0);
  const MultiFrequencyEpoch e = multi_epoch(t, rng, 0.0);
  ASSERT_FALSE(f.on_epoch(1.0, e).restart_needed);  // adds the band bias states
  ASSERT_GE(f.band_bias_index('G', 1), 0);
  ASSERT_GE(f.band_bias_index('G', 2), 0);
  EXPECT_EQ(f.band_bias_index('G', 0), -1);  // the rank-0 band is the clock's own
  Eigen::VectorXd x = f.state();
  x(f.iono_index()) = 0.2;
  x(f.iono_index() + 1) = 0.001;
  x(f.band_bias_index('G', 1)) = -1.0;
  for (std::size_t i = 0; i < e.satellites.size(); ++i) {
    const auto fn = [&](const Eigen::VectorXd& xx) { return f.code_block(xx, e.satellites[i], e.models[i]).predicted; };
    Eigen::VectorXd h = Eigen::VectorXd::Constant(x.size(), 1e-3);
    h.segment<kMaxIonoParameters>(f.iono_index()) =
        IonoVector(1e-2, 1e-3, 1e-3);  // linear in q: wide steps, little rounding
    const Eigen::MatrixXd numeric = test::numerical_jacobian(fn, x, h);
    Eigen::MatrixXd analytic = f.code_block(x, e.satellites[i], e.models[i]).h;
    // The velocity and drift do not enter a pseudorange.
    EXPECT_MATRIX_NEAR(analytic, numeric, 1e-5);
  }
}

TEST(GnssOnlyFilter, MultiFrequencyEpochsRecoverTheBandBiasesAndStayWithinTheirCovariance) {
  std::mt19937 rng(11);
  const MultiTruth t;
  GnssOnlyFilter f(multi_options());
  f.start(0.0, t.r_ecef_m + Vec3(3.0, 2.0, -2.0), Eigen::Matrix3d::Identity() * 25.0, "G",
          Eigen::VectorXd::Constant(1, t.clock_m + 5.0), 10.0);
  GnssOnlyReport last;
  for (int k = 1; k <= 120; ++k) last = f.on_epoch(k, multi_epoch(t, rng, 0.3));
  EXPECT_EQ(last.pseudoranges_used, 18);
  EXPECT_EQ(last.pseudoranges_rejected, 0);
  const Vec3 dr = f.position_ecef_m() - t.r_ecef_m;
  const double nees = dr.dot(f.position_covariance_ecef_m2().llt().solve(dr));
  EXPECT_LT(nees, 16.27);  // chi-square, 3 dof, 1e-3
  const int b2 = f.band_bias_index('G', 1);
  const int b5 = f.band_bias_index('G', 2);
  EXPECT_NEAR(f.state()(b2), t.l2_bias_m, 4.0 * std::sqrt(f.covariance()(b2, b2)));
  EXPECT_NEAR(f.state()(b5), t.l5_bias_m, 4.0 * std::sqrt(f.covariance()(b5, b5)));
  EXPECT_LT(std::sqrt(f.covariance()(b2, b2)), 1.0);  // learned from 30 m
}

TEST(GnssOnlyFilter, AFaultyCodeFailsItsSatellitesBlockGate) {
  std::mt19937 rng(3);
  const MultiTruth t;
  GnssOnlyFilter f(multi_options());
  f.start(0.0, t.r_ecef_m, Eigen::Matrix3d::Identity(), "G", Eigen::VectorXd::Constant(1, t.clock_m), 1.0);
  for (int k = 1; k <= 30; ++k) f.on_epoch(k, multi_epoch(t, rng, 0.3));
  MultiFrequencyEpoch e = multi_epoch(t, rng, 0.3);
  e.satellites[2].codes[2].pseudorange_m += 40.0;
  const GnssOnlyReport rep = f.on_epoch(31.0, e);
  EXPECT_EQ(rep.pseudoranges_rejected, 3);  // the satellite's three codes, as one block
  EXPECT_EQ(rep.pseudoranges_used, 15);
}

TEST(GnssOnlyFilter, BadMultiFrequencyOptionsAreNamed) {
  GnssOnlyOptions o;
  o.band_bias_init_sigma_m = 0.0;
  EXPECT_NE(validate(o).find("band_bias_init_sigma_m"), std::string::npos);
  o = GnssOnlyOptions();
  o.iono_psd(2) = -1.0;
  EXPECT_NE(validate(o).find("iono_psd"), std::string::npos);
}

// The smoothed track of the same Monte Carlo (smoother.hpp on the GNSS-only filter): its
// position-velocity NEES in the same band, and its error below the forward filter's.
TEST(GnssOnlyFilter, MonteCarloSmoothedNeesIsInItsChiSquareBandAndItsErrorBelowTheFilters) {
  constexpr int kRuns = 50;
  constexpr int kEpochs = 100;
  GnssOnlyOptions o;
  double sum = 0.0;
  double sq_smoothed = 0.0;
  double sq_forward = 0.0;
  int count = 0;
  for (int run = 0; run < kRuns; ++run) {
    Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(1000 + run)};
    F f(o);
    std::vector<VectorSmootherRecord> records;
    f.record_for_smoothing(&records);
    start_run(f, sim);
    const F model = f;
    std::vector<Eigen::VectorXd> truth{sim.truth};
    for (int k = 1; k <= kEpochs; ++k) {
      sim.truth = model.transition(1.0) * sim.truth + gaussian(model.process_noise(1.0), sim.rng);
      ASSERT_FALSE(f.on_epoch(k, sim.epoch(k, six_satellites())).restart_needed);
      truth.push_back(sim.truth);
      if (k > 10) sq_forward += (f.position_ecef_m() - sim.truth.segment<3>(F::kRx)).squaredNorm();
    }
    ASSERT_EQ(records.size(), static_cast<std::size_t>(kEpochs));
    const SmootherRun sr = smooth_vector(records, f.state(), f.covariance(), [&](const VectorSmoothedNode& n) {
      if (n.index <= 10) return;
      const Eigen::VectorXd e = (n.x - truth[n.index]).head<6>();
      sum += e.dot(n.covariance.topLeftCorner<6, 6>().ldlt().solve(e));
      sq_smoothed += e.head<3>().squaredNorm();
      ++count;
    });
    ASSERT_TRUE(sr.ok) << sr.error;
  }
  const double mean = sum / count;
  std::printf("GNSS-only smoothed mean position-velocity NEES %.3f over %d runs; rms position %.3f m (filter %.3f m)\n",
              mean, kRuns, std::sqrt(sq_smoothed / count), std::sqrt(sq_forward / count));
  EXPECT_GT(mean, 5.08);
  EXPECT_LT(mean, 7.00);
  EXPECT_LT(sq_smoothed, 0.8 * sq_forward);
}

}  // namespace wns::nav
