// The GNSS-only filter's epoch updates (gnss_only_filter.hpp (S6), (S7); the phase rows' rank-6 update,
// gnss_only_phase.cpp (T4)) against the textbook: each row or block gated on, and written into, the full
// covariance the ones before it left, K = P H^T S^-1, x += K nu, P -= K S K^T. The filter's deferred and
// reduced updates must give the same gates, states and covariance.
#include "eigen_test.hpp"
#include "gnss_only_sim.hpp"

#include <wns/nav/chi2.hpp>
#include <wns/nav/gnss_only_filter.hpp>
#include <wns/nav/point_solver.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace wns::nav {
namespace {

using namespace wns::nav::gnss_sim;

struct Dense {
  Eigen::VectorXd x;
  Eigen::MatrixXd p;
  int used = 0;
  int rejected = 0;
};

// One row or block, gated at `gate` on nu^T S^-1 nu.
void apply(Dense& d, const Eigen::MatrixXd& h, const Eigen::VectorXd& nu, const Eigen::MatrixXd& c, double gate) {
  const Eigen::MatrixXd s = h * d.p * h.transpose() + c;
  if (nu.dot(s.ldlt().solve(nu)) > gate) {
    ++d.rejected;
    return;
  }
  const Eigen::MatrixXd k = d.p * h.transpose() * s.inverse();
  d.x += k * nu;
  d.p -= k * s * k.transpose();
  ++d.used;
}

void apply_row(Dense& d, const GnssOnlyFilter::Row& row, double measured, double sigma, double gate) {
  apply(d, row.h, Eigen::VectorXd::Constant(1, measured - row.predicted),
        Eigen::MatrixXd::Constant(1, 1, sigma * sigma), gate);
}

double weighted(const GnssOnlyOptions& o, double sigma, const SatelliteMeasurement& m) {
  return o.elevation_weighting && m.elevation_rad > 0.0 ? sigma / std::sin(m.elevation_rad) : sigma;
}

// The rates of six satellites as the state x predicts them, with noise, each Doppler-flagged.
std::vector<SatelliteMeasurement> rates_at(const Eigen::VectorXd& x, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<SatelliteMeasurement> out;
  for (SatelliteMeasurement m : six_satellites()) {
    m.pseudorange_rate_mps = F::rate_row(x, m).predicted + noise(rng);
    out.push_back(m);
  }
  return out;
}

// The epoch is taken again at the last epoch's time, so that no prediction comes between the filter's
// covariance and the reference's start.
TEST(GnssOnlyUpdate, ABroadcastEpochIsItsRowsAppliedOneByOne) {
  GnssOnlyOptions o;
  Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(21)};
  F f(o);
  start_run(f, sim);
  sim.truth.segment<3>(F::kVx).setZero();  // a receiver standing still, its clock steady
  sim.truth(F::kDrift) = 0.0;
  for (int k = 1; k <= 20; ++k) ASSERT_FALSE(f.on_epoch(k, sim.epoch(k, six_satellites())).restart_needed);
  GnssEpoch e = sim.epoch(20, six_satellites());
  e.satellites[2].pseudorange_m += 60.0;         // out of its gate
  e.satellites[4].pseudorange_rate_mps += 20.0;  // and this rate
  const double gate = chi2_1dof_threshold(o.gate_alpha);
  Dense codes{f.state(), f.covariance()};
  for (const SatelliteMeasurement& m : e.satellites)
    apply_row(codes, F::pseudorange_row(codes.x, F::kFirstBias, m), m.pseudorange_m,
              weighted(o, o.pseudorange_sigma_m, m), gate);
  Dense rates{codes.x, codes.p};
  for (const SatelliteMeasurement& m : e.satellites)
    apply_row(rates, F::rate_row(rates.x, m), m.pseudorange_rate_mps, weighted(o, o.pseudorange_rate_sigma_mps, m),
              gate);
  const GnssOnlyReport rep = f.on_epoch(20, e);
  EXPECT_EQ(rep.pseudoranges_used, 5);
  EXPECT_EQ(rep.pseudoranges_rejected, 1);
  EXPECT_EQ(rep.rates_used, 5);
  EXPECT_EQ(rep.rates_rejected, 1);
  EXPECT_EQ(codes.used, rep.pseudoranges_used);
  EXPECT_EQ(rates.used, rep.rates_used);
  EXPECT_MATRIX_NEAR(f.state(), rates.x, 1e-6);
  EXPECT_MATRIX_NEAR(f.covariance(), rates.p, 1e-9 * rates.p.norm());
}

// Three codes a satellite with error states (S5), and rates: the blocks linearized once at the epoch's
// start (as the filter does), gated on chi2_3, then the rates row by row.
TEST(GnssOnlyUpdate, AMultiFrequencyEpochIsItsBlocksAndRatesAppliedOneByOne) {
  GnssOnlyOptions o;
  o.iono_init_sigma = IonoVector(0.5, 0.004, 0.004);
  o.iono_psd = o.iono_init_sigma.array().square() / 3600.0;
  Simulation sim{o, Eigen::VectorXd(), std::mt19937_64(5)};
  F f(o);
  start_run(f, sim);
  sim.truth.segment<3>(F::kVx).setZero();  // a receiver standing still, its clock steady
  sim.truth(F::kDrift) = 0.0;
  std::normal_distribution<double> noise(0.0, 0.3);
  const auto epoch_at = [&]() {
    MultiFrequencyEpoch e;
    for (const SatelliteMeasurement& m : six_satellites()) {
      PointSatellite s;
      s.prn = m.prn;
      s.r_sat_ecef_m = m.r_sat_ecef_m;
      const double freqs[] = {kIonoReference_hz, 1227.60e6, 1176.45e6};
      for (int j = 0; j < 3; ++j) {
        PointCode c;
        c.frequency_hz = freqs[j];
        c.band = j;
        c.band_rank = j;
        const double k = std::pow(kIonoReference_hz / freqs[j], 2.0);
        c.pseudorange_m = F::pseudorange_row(sim.truth, F::kFirstBias, m).predicted + k * 4.0 + noise(sim.rng);
        s.codes.push_back(c);
      }
      PathModel pm;
      pm.iono_ref_m = 4.0;
      pm.iono_shape = IonoVector(4.0, 300.0 * std::cos(m.prn), 300.0 * std::sin(m.prn));
      pm.common_sigma_m = 0.4;
      pm.code_sigma_m.assign(3, 0.3);
      e.satellites.push_back(s);
      e.models.push_back(pm);
    }
    e.rates = rates_at(sim.truth, sim.rng);
    return e;
  };
  for (int k = 1; k <= 20; ++k) ASSERT_FALSE(f.on_epoch(k, epoch_at()).restart_needed);
  ASSERT_GE(f.satellite_error_index('G', 3), 0);
  MultiFrequencyEpoch e = epoch_at();
  e.satellites[1].codes[2].pseudorange_m += 40.0;  // satellite 2's block fails its gate
  e.rates[3].pseudorange_rate_mps += 5.0;
  const Eigen::VectorXd x0 = f.state();
  Dense d{f.state(), f.covariance()};
  for (std::size_t i = 0; i < e.satellites.size(); ++i) {
    const PointSatellite& sat = e.satellites[i];
    const GnssOnlyFilter::Block b = f.code_block(x0, sat, e.models[i]);
    Eigen::VectorXd nu(3);
    for (int j = 0; j < 3; ++j) nu(j) = sat.codes[static_cast<std::size_t>(j)].pseudorange_m;
    nu -= b.predicted + b.h * (d.x - x0);
    PathModel white = e.models[i];
    white.common_sigma_m = 0.0;  // the filter holds eps_i as a state
    apply(d, b.h, nu, satellite_covariance(sat, white), chi2_quantile(3, 1.0 - o.gate_alpha));
  }
  const int blocks_used = d.used;
  for (const SatelliteMeasurement& m : e.rates)
    apply_row(d, F::rate_row(d.x, m), m.pseudorange_rate_mps, weighted(o, o.pseudorange_rate_sigma_mps, m),
              chi2_1dof_threshold(o.gate_alpha));
  const GnssOnlyReport rep = f.on_epoch(20, e);
  EXPECT_EQ(rep.pseudoranges_used, 15);
  EXPECT_EQ(rep.pseudoranges_rejected, 3);
  EXPECT_EQ(rep.rates_used, 5);
  EXPECT_EQ(rep.rates_rejected, 1);
  EXPECT_EQ(3 * blocks_used, rep.pseudoranges_used);
  EXPECT_MATRIX_NEAR(f.state(), d.x, 1e-6);
  EXPECT_MATRIX_NEAR(f.covariance(), d.p, 1e-9 * d.p.norm());
}

}  // namespace
}  // namespace wns::nav
