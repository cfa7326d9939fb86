// The GNSS-only filter's broadcast-model path on receivers that misstate their noise (adapt_noise,
// noise_scale.hpp) or reset their clock between epochs (GnssEpoch::clock_reset): Monte Carlo runs whose
// truth and measurements come from the filter's model with the stated changes, the 6-dof position and
// velocity NEES against its band.
#include "gnss_only_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace wns::nav {
namespace {

using namespace wns::nav::gnss_sim;

constexpr int kRuns = 50;

struct RunFigures {
  double nees = 0.0;        ///< mean over runs and the epochs after the first `settle`
  double code_sigma = 0.0;  ///< mean over runs of sqrt(factor) at the last epoch
  double rate_sigma = 0.0;
  int restarts = 0;
};

// Measurements with `truth_noise`'s sigmas into a filter with `filter`'s; with reset_clock, every epoch the
// truth's clock bias steps (300 m sigma) and its drift is drawn again (5 m/s sigma), and the epoch says so
// when `flag_resets`.
RunFigures monte_carlo(const GnssOnlyOptions& filter, const GnssOnlyOptions& truth_noise, bool reset_clock,
                       bool flag_resets, int epochs, int settle) {
  RunFigures out;
  int count = 0;
  for (int run = 0; run < kRuns; ++run) {
    Simulation sim{truth_noise, Eigen::VectorXd(), std::mt19937_64(2000 + run)};
    std::normal_distribution<double> n01;
    F f(filter);
    start_run(f, sim);
    const F model = f;
    GnssOnlyReport rep;
    for (int k = 1; k <= epochs; ++k) {
      sim.truth = model.transition(1.0) * sim.truth + gaussian(model.process_noise(1.0), sim.rng);
      if (reset_clock) {
        sim.truth(F::kFirstBias) += 300.0 * n01(sim.rng);
        sim.truth(F::kDrift) = 5.0 * n01(sim.rng);
      }
      GnssEpoch e = sim.epoch(k, six_satellites());
      e.clock_reset = reset_clock && flag_resets;
      rep = f.on_epoch(k, e);
      if (rep.restart_needed) {
        ++out.restarts;
        break;
      }
      if (k > settle) {
        out.nees += nees(f, sim.truth, F::kRx, 6);
        ++count;
      }
    }
    out.code_sigma += std::sqrt(rep.code_noise_scale) / kRuns;
    out.rate_sigma += std::sqrt(rep.rate_noise_scale) / kRuns;
  }
  out.nees /= count;
  return out;
}

// The 95% band of the mean of chi2(6) over 50 runs (the epochs of one run are correlated, so the runs set
// it), as in GnssOnlyFilter.MonteCarloPositionVelocityNeesIsInItsChiSquareBand.
constexpr double kBandLow = 5.08;
constexpr double kBandHigh = 7.00;

// A phone-like receiver: code errors twice the nominal sigma, Doppler errors a third of it. The filter
// learns both factors and its NEES comes back into the band; with the nominal noise it is outside.
TEST(GnssOnlyNoise, MonteCarloWithMisstatedNoiseLearnsItAndItsNeesIsInItsBand) {
  GnssOnlyOptions filter;
  filter.adapt_noise = true;
  filter.code_noise.min_scale = 0.01;
  GnssOnlyOptions truth = filter;
  truth.pseudorange_sigma_m = 2.0 * filter.pseudorange_sigma_m;
  truth.pseudorange_rate_sigma_mps = filter.pseudorange_rate_sigma_mps / 3.0;
  const RunFigures adapted = monte_carlo(filter, truth, false, false, 200, 60);
  GnssOnlyOptions nominal = filter;
  nominal.adapt_noise = false;
  const RunFigures fixed = monte_carlo(nominal, truth, false, false, 200, 60);
  std::printf("misstated noise: NEES %.3f learned (code sigma x %.3f, rate sigma x %.3f), %.3f nominal\n", adapted.nees,
              adapted.code_sigma, adapted.rate_sigma, fixed.nees);
  EXPECT_EQ(adapted.restarts, 0);
  EXPECT_NEAR(adapted.code_sigma, 2.0, 0.1);
  EXPECT_NEAR(adapted.rate_sigma, 1.0 / 3.0, 0.03);
  EXPECT_GT(adapted.nees, kBandLow);
  EXPECT_LT(adapted.nees, kBandHigh);
  EXPECT_FALSE(fixed.nees > kBandLow && fixed.nees < kBandHigh);
}

// With the model's noise, the learned factors stay near 1 and the NEES in its band.
TEST(GnssOnlyNoise, MonteCarloWithTheStatedNoiseKeepsTheFactorsNearOne) {
  GnssOnlyOptions filter;
  filter.adapt_noise = true;
  filter.code_noise.min_scale = 0.01;
  const RunFigures r = monte_carlo(filter, filter, false, false, 200, 60);
  std::printf("stated noise: NEES %.3f, code sigma x %.3f, rate sigma x %.3f\n", r.nees, r.code_sigma, r.rate_sigma);
  EXPECT_NEAR(r.code_sigma, 1.0, 0.05);
  EXPECT_NEAR(r.rate_sigma, 1.0, 0.05);
  EXPECT_GT(r.nees, kBandLow);
  EXPECT_LT(r.nees, kBandHigh);
}

// A receiver that resets its clock at every epoch (an Android phone's HardwareClockDiscontinuityCount):
// told so, the filter starts its clock states again and stays consistent; not told, it carries a drift that
// is not there.
TEST(GnssOnlyNoise, MonteCarloWithAClockResetAtEveryEpochStaysInItsBand) {
  GnssOnlyOptions filter;
  const RunFigures told = monte_carlo(filter, filter, true, true, 100, 10);
  const RunFigures not_told = monte_carlo(filter, filter, true, false, 100, 10);
  std::printf("clock reset every epoch: NEES %.3f told, %.3f not told (%d restarts)\n", told.nees, not_told.nees,
              not_told.restarts);
  EXPECT_EQ(told.restarts, 0);
  EXPECT_GT(told.nees, kBandLow);
  EXPECT_LT(told.nees, kBandHigh);
  EXPECT_TRUE(not_told.restarts > 0 || not_told.nees > kBandHigh);
}

// An oscillator 3 ppm off (900 m/s of drift, 9 sigma of the start's prior): most rates beyond their gates
// with one offset, which the drift takes in, and the rates are used from the first epoch.
TEST(GnssOnlyNoise, ADriftBeyondItsGateAtTheStartIsTakenIn) {
  GnssOnlyOptions o;
  Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(17)};
  F f(o);
  start_run(f, sim);
  sim.truth(F::kDrift) = f.state()(F::kDrift) + 900.0;
  const F model = f;
  sim.truth = model.transition(1.0) * sim.truth;
  const GnssOnlyReport rep = f.on_epoch(1.0, sim.epoch(1.0, six_satellites()));
  EXPECT_TRUE(rep.drift_step);
  EXPECT_NEAR(rep.drift_step_mps, 900.0, 5.0);
  EXPECT_EQ(rep.rates_used, 6);
  EXPECT_NEAR(f.state()(F::kDrift), sim.truth(F::kDrift), 1.0);
  sim.truth = model.transition(1.0) * sim.truth;
  EXPECT_FALSE(f.on_epoch(2.0, sim.epoch(2.0, six_satellites())).drift_step);
}

}  // namespace
}  // namespace wns::nav
