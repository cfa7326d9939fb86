// Time-differenced carrier phase in the GNSS-only filter: its row against
// numerical derivatives, its consistency over a fixed-seed Monte Carlo (the
// filter and its smoother), a common clock step that does not reach it, a
// slip on one satellite that is excluded, and differences not taken against
// the filter's previous epoch that are skipped.
#include "eigen_test.hpp"
#include "gnss_only_sim.hpp"

#include <wns/nav/range_model.hpp>
#include <wns/nav/smoother.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace wns::nav {
namespace {

using namespace wns::nav::gnss_sim;

// The phase differences of the truth from `before` to `now`, with the filter's
// variance (T2) drawn independently per difference, and a common term.
PhaseDifferences phase_between(const F& f, const Eigen::VectorXd& before, const Eigen::VectorXd& now, double t_before_s,
                               double dt_s, double common_m, std::mt19937_64& rng) {
  std::normal_distribution<double> n01;
  PhaseDifferences out;
  out.t_before_s = t_before_s;
  for (const SatelliteMeasurement& m : six_satellites()) {
    PhaseDifference d;
    d.prn = m.prn;
    d.system = m.system;
    d.r_sat_ecef_m = m.r_sat_ecef_m;
    d.r_sat_before_ecef_m = m.r_sat_ecef_m + Vec3(1.0, -2.0, 3.0) * dt_s;
    d.sat_clock_m = 3.0;
    d.sat_clock_before_m = 2.5;
    d.delay_change_m = 0.01;
    d.elevation_rad = m.elevation_rad;
    const GnssOnlyOptions& o = f.options();
    const double sin_el = std::sin(m.elevation_rad);
    const double sigma = std::sqrt(
        2.0 * (o.phase_sigma_a_m * o.phase_sigma_a_m + o.phase_sigma_b_m * o.phase_sigma_b_m / (sin_el * sin_el)) +
        std::pow(o.phase_delay_rate_sigma_mps * dt_s, 2.0));
    d.delta_m = F::phase_difference_row(now, before, d).predicted + common_m + sigma * n01(rng);
    out.satellites.push_back(d);
  }
  return out;
}

TEST(GnssOnlyPhase, PhaseDifferenceRowIsTheDerivativeOfThePredictedDifference) {
  const int n = F::kFirstBias + 2;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  x.segment<3>(F::kRx) = ecef_from_geodetic(kSite) + Vec3(3.0, -2.0, 1.0);
  Eigen::VectorXd x0 = x;
  x0.segment<3>(F::kRx) += Vec3(-1.5, 0.7, 0.2);
  for (const SatelliteMeasurement& m : six_satellites()) {
    PhaseDifference d;
    d.r_sat_ecef_m = m.r_sat_ecef_m;
    d.r_sat_before_ecef_m = m.r_sat_ecef_m + Vec3(3900.0, -100.0, 50.0);
    const auto f = [&](const Eigen::VectorXd& y) {
      return Eigen::VectorXd::Constant(1, F::phase_difference_row(y.head(n), y.tail(n), d).predicted);
    };
    Eigen::VectorXd y(2 * n);
    y << x, x0;
    // The rows leave out the Sagnac rotation's dependence on the user position, as the code rows do.
    EXPECT_TRUE(test::matrix_near(F::phase_difference_row(x, x0, d).h, test::numerical_jacobian(f, y, 1e-3), 2e-5));
  }
}

struct Figures {
  double nees = 0.0;
  double smoothed_nees = 0.0;
  double position_rms_m = 0.0;
  double displacement_rms_m = 0.0;  ///< of the smoothed track from epoch to epoch
  int phase_used = 0;
  int phase_rejected = 0;
};

// 50 runs of 100 epochs at 1 s, truth from the filter's model; every epoch has
// a receiver clock step of N(0, 100 m) on its phase differences only.
Figures monte_carlo(bool with_phase) {
  constexpr int kRuns = 50;
  constexpr int kEpochs = 100;
  GnssOnlyOptions o;
  Figures out;
  int count = 0;
  int smoothed_count = 0;
  for (int run = 0; run < kRuns; ++run) {
    Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(2000 + run)};
    std::normal_distribution<double> n01;
    F f(o);
    std::vector<VectorSmootherRecord> records;
    f.record_for_smoothing(&records);
    start_run(f, sim);
    const F model = f;
    std::vector<Eigen::VectorXd> truth{sim.truth};
    for (int k = 1; k <= kEpochs; ++k) {
      const Eigen::VectorXd before = sim.truth;
      sim.truth = model.transition(1.0) * sim.truth + gaussian(model.process_noise(1.0), sim.rng);
      const PhaseDifferences phase = phase_between(f, before, sim.truth, k - 1, 1.0, 100.0 * n01(sim.rng), sim.rng);
      const GnssOnlyReport rep = f.on_epoch(k, sim.epoch(k, six_satellites()), with_phase ? &phase : nullptr);
      EXPECT_FALSE(rep.restart_needed);
      out.phase_used += rep.phase_used;
      out.phase_rejected += rep.phase_rejected;
      truth.push_back(sim.truth);
      if (k <= 10) continue;
      const Eigen::VectorXd e = f.state().head<6>() - sim.truth.head<6>();
      out.nees += e.dot(f.covariance().topLeftCorner<6, 6>().ldlt().solve(e));
      out.position_rms_m += e.head<3>().squaredNorm();
      ++count;
    }
    Vec3 later_error = Vec3::Zero();  // the backward pass goes from the last node to the first
    const SmootherRun sr = smooth_vector(records, f.state(), f.covariance(), [&](const VectorSmoothedNode& n) {
      const Eigen::VectorXd e = (n.x - truth[n.index]).head<6>();
      if (n.index < static_cast<std::size_t>(kEpochs))
        out.displacement_rms_m += (later_error - e.head<3>()).squaredNorm();
      later_error = e.head<3>();
      if (n.index <= 10) return;
      out.smoothed_nees += e.dot(n.covariance.topLeftCorner<6, 6>().ldlt().solve(e));
      ++smoothed_count;
    });
    EXPECT_TRUE(sr.ok) << sr.error;
  }
  out.nees /= count;
  out.smoothed_nees /= smoothed_count;
  out.position_rms_m = std::sqrt(out.position_rms_m / count);
  out.displacement_rms_m = std::sqrt(out.displacement_rms_m / (kRuns * kEpochs));
  return out;
}

TEST(GnssOnlyPhase, MonteCarloNeesOfTheFilterAndItsSmootherIsInItsBandAndTheDisplacementIsCentimetres) {
  const Figures code = monte_carlo(false);
  const Figures phase = monte_carlo(true);
  std::printf("position-velocity NEES %.3f (smoothed %.3f), rms position %.3f m, smoothed displacement %.4f m; "
              "without phase: %.3f m, %.4f m; phase differences used %d, rejected %d\n",
              phase.nees, phase.smoothed_nees, phase.position_rms_m, phase.displacement_rms_m, code.position_rms_m,
              code.displacement_rms_m, phase.phase_used, phase.phase_rejected);
  // The 95 % band of the 6-dof mean over 50 runs, chi2(300) / 50: [5.08, 7.00].
  EXPECT_GT(phase.nees, 5.08);
  EXPECT_LT(phase.nees, 7.00);
  EXPECT_GT(phase.smoothed_nees, 5.08);
  EXPECT_LT(phase.smoothed_nees, 7.00);
  EXPECT_LT(phase.displacement_rms_m, 0.05);
  EXPECT_GT(code.displacement_rms_m, 0.3);
  EXPECT_LT(phase.position_rms_m, 0.6 * code.position_rms_m);
  // A clock step on every epoch's phase differences rejects none beyond the gate's false alarms (1e-3 per test).
  EXPECT_LT(phase.phase_rejected, 0.005 * (phase.phase_used + phase.phase_rejected));
}

F started_filter(const GnssOnlyOptions& o) {
  F f(o);
  f.start(0.0, ecef_from_geodetic(kSite), Eigen::Matrix3d::Identity() * 9.0, "G", Eigen::VectorXd::Constant(1, 0.0),
          3.0);
  return f;
}

TEST(GnssOnlyPhase, ASlipOnOneSatelliteIsExcludedAndTheOthersAreUsed) {
  GnssOnlyOptions o;
  Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(5)};
  F f = started_filter(o);
  sim.truth = f.state();
  sim.truth.segment<3>(F::kVx) = LocalFrame::ned_from_ecef_rotation(kSite).transpose() * Vec3(1.2, 0.5, 0.0);
  for (int k = 1; k <= 30; ++k) {
    const Eigen::VectorXd before = sim.truth;
    sim.truth = f.transition(1.0) * sim.truth;
    PhaseDifferences phase = phase_between(f, before, sim.truth, k - 1, 1.0, 0.0, sim.rng);
    if (k == 20) phase.satellites[2].delta_m += 7.0 * 0.1903;  // 7 L1 cycles
    const GnssOnlyReport rep = f.on_epoch(k, sim.epoch(k, six_satellites()), &phase);
    if (k == 1) continue;  // the first epoch's velocity is not yet known: its differences may fail together
    EXPECT_EQ(rep.phase_rejected, k == 20 ? 1 : 0) << "epoch " << k;
    EXPECT_EQ(rep.phase_used, k == 20 ? 5 : 6) << "epoch " << k;
  }
  // The position stays inside its covariance (3-dof NEES below the 0.999 quantile).
  const Vec3 e = f.position_ecef_m() - sim.truth.segment<3>(F::kRx);
  EXPECT_LT(e.dot(f.position_covariance_ecef_m2().ldlt().solve(e)), 16.27);
}

TEST(GnssOnlyPhase, DifferencesNotFromThePreviousEpochAreSkipped) {
  GnssOnlyOptions o;
  Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(9)};
  F f = started_filter(o);
  sim.truth = f.state();
  const Eigen::VectorXd before = sim.truth;
  sim.truth = f.transition(2.0) * sim.truth;
  f.on_epoch(1.0, sim.epoch(1.0, six_satellites()));
  const PhaseDifferences phase = phase_between(f, before, sim.truth, 0.0, 2.0, 0.0, sim.rng);  // from t = 0
  const GnssOnlyReport rep = f.on_epoch(2.0, sim.epoch(2.0, six_satellites()), &phase);
  EXPECT_EQ(rep.phase_skipped, 6);
  EXPECT_EQ(rep.phase_used, 0);
}

TEST(GnssOnlyPhase, WithPhaseDifferencesOffTheyAreNotUsed) {
  GnssOnlyOptions o;
  o.use_phase_differences = false;
  Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(3)};
  F f = started_filter(o);
  sim.truth = f.state();
  const Eigen::VectorXd before = sim.truth;
  sim.truth = f.transition(1.0) * sim.truth;
  const PhaseDifferences phase = phase_between(f, before, sim.truth, 0.0, 1.0, 0.0, sim.rng);
  const GnssOnlyReport rep = f.on_epoch(1.0, sim.epoch(1.0, six_satellites()), &phase);
  EXPECT_EQ(rep.phase_used + rep.phase_rejected + rep.phase_skipped, 0);
}

}  // namespace
}  // namespace wns::nav
