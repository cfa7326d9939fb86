// Navigation core benchmarks: one step propagation, one GNSS update with 2,
// 6 and 12 satellites (and with 6 and 12 satellites' carrier phase too, and in the default variant's
// model with their multipath and the troposphere as states), one GNSS-only filter epoch of 6 satellites on
// one band and of 30 on three (the point solver's model, gnss_only_filter.hpp), and a whole 100-run Monte Carlo of
// paper A.
#include "wns/nav/filter.hpp"
#include "wns/nav/gnss_only_filter.hpp"
#include "wns/nav/range_model.hpp"
#include "wns/sim/runner.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

using namespace wns;

namespace {

const nav::LocalFrame kFrame({37.6195 * nav::kDegToRad, 127.0586 * nav::kDegToRad, 50.0});

nav::GnssEpoch epoch(int n_sats, double t) {
  nav::GnssEpoch e;
  e.t_s = t;
  const nav::Vec3 r0 = kFrame.origin_ecef_m();
  for (int i = 0; i < n_sats; ++i) {
    const double az = 2.0 * nav::kPi * i / n_sats;
    const double el = (20.0 + 50.0 * ((i * 7) % n_sats) / n_sats) * nav::kDegToRad;
    const nav::Vec3 u = nav::direction_ecef(kFrame.origin(), az, el);
    nav::SatelliteMeasurement s;
    s.prn = i + 1;
    s.r_sat_ecef_m = r0 + 2.2e7 * u;
    s.pseudorange_m = nav::range_geometry(s.r_sat_ecef_m, r0).range_m + 0.3 * std::sin(i);
    e.satellites.push_back(s);
  }
  return e;
}

nav::FilterOptions options(nav::Discretization d) {
  nav::FilterOptions o;
  o.discretization = d;
  o.noise.heading_psd_rad2_per_s = 1e-6;
  o.noise.step_length_white_sigma_m = 0.03;
  o.noise.step_time_sigma_s = 0.01;
  o.noise.clock_bias_psd_m2_per_s = 0.009;
  o.noise.clock_drift_psd_m2_per_s3 = 0.0355;
  o.gate_alpha = 1e-12;  // nothing excluded: every satellite goes through the update
  return o;
}

void BM_StepPropagation(benchmark::State& state) {
  const auto d = static_cast<nav::Discretization>(state.range(0));
  nav::WnsGpsFilter f(options(d), kFrame, nav::FilterStart{1000.0, nav::Vec2::Zero(), 0.0, 0.0, 0.0});
  nav::StepEvent s;
  s.frequency_hz = 2.0;
  s.duration_s = 0.5;
  s.length_m = 0.7;
  s.heading_increment_rad = 0.001;
  double t = 1000.0;
  for (auto _ : state) {
    t += 0.5;
    s.t_s = t;
    benchmark::DoNotOptimize(f.on_step(s));
  }
  state.SetLabel(d == nav::Discretization::kPaperContinuous ? "paper" : "exact_step");
}
BENCHMARK(BM_StepPropagation)->Arg(0)->Arg(1);

void BM_GnssUpdate(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const nav::GnssEpoch e = epoch(n, 1000.0);
  const nav::WnsGpsFilter start(options(nav::Discretization::kPaperContinuous), kFrame,
                                nav::FilterStart{1000.0, nav::Vec2::Zero(), 0.0, 0.0, 0.0});
  nav::WnsGpsFilter f = start;
  f.on_epoch(e);  // clock converged: the timed updates are steady-state ones
  const nav::WnsGpsFilter converged = f;
  // Each iteration restores the converged filter (a copy of ~1 KB, timed too;
  // BM_FilterCopy measures it alone) and applies the epoch.
  for (auto _ : state) {
    f = converged;
    benchmark::DoNotOptimize(f.on_epoch(e));
  }
}

// The same update in the default variant's model: each satellite's multipath and the troposphere residual
// as states (9 + n + 1), so that the update goes over the augmented state (WnsGpsFilter::dense_update).
void BM_GnssUpdateDefaultVariant(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const nav::GnssEpoch e = epoch(n, 1000.0);
  nav::FilterOptions o = options(nav::Discretization::kExactStep);
  o.multipath_states = true;
  o.troposphere_state = true;
  nav::WnsGpsFilter f(o, kFrame, nav::FilterStart{1000.0, nav::Vec2::Zero(), 0.0, 0.0, 0.0});
  f.on_epoch(e);  // the augmented states added, the clock converged
  const nav::WnsGpsFilter converged = f;
  for (auto _ : state) {
    f = converged;
    benchmark::DoNotOptimize(f.on_epoch(e));
  }
}

/// The epoch at t + dt of a receiver standing at the origin, with its phase differenced against t.
nav::GnssEpoch epoch_with_phase(int n_sats, double t, double dt) {
  nav::GnssEpoch before = epoch(n_sats, t);
  nav::GnssEpoch e = epoch(n_sats, t + dt);
  e.phase.t_before_s = t;
  const nav::Vec3 r0 = kFrame.origin_ecef_m();
  for (int i = 0; i < n_sats; ++i) {
    nav::PhaseDifference d;
    d.prn = i + 1;
    d.r_sat_ecef_m = e.satellites[static_cast<std::size_t>(i)].r_sat_ecef_m;
    d.r_sat_before_ecef_m = before.satellites[static_cast<std::size_t>(i)].r_sat_ecef_m +
                            nav::Vec3(-800.0, 1500.0, 0.0);
    d.delta_m = nav::range_geometry(d.r_sat_ecef_m, r0).range_m -
                nav::range_geometry(d.r_sat_before_ecef_m, r0).range_m;
    d.elevation_rad = 0.6;
    e.phase.satellites.push_back(d);
  }
  return e;
}

// The same update with the carrier phase of the n satellites differenced against the last epoch
// (filter_phase.cpp): the code rows then go through the update over the augmented state, the clone included.
void BM_GnssUpdateWithPhase(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  nav::WnsGpsFilter f(options(nav::Discretization::kPaperContinuous), kFrame,
                      nav::FilterStart{1000.0, nav::Vec2::Zero(), 0.0, 0.0, 0.0});
  f.on_epoch(epoch_with_phase(n, 999.5, 1.0));  // converged, and the clone made
  const nav::WnsGpsFilter converged = f;
  const nav::GnssEpoch e = epoch_with_phase(n, 1000.5, 1.0);
  int used = 0;
  for (auto _ : state) {
    f = converged;
    const nav::UpdateReport r = f.on_epoch(e);
    used = r.phase_used;
    benchmark::DoNotOptimize(r);
  }
  state.counters["phase_used"] = used;
}

void BM_FilterCopy(benchmark::State& state) {
  const nav::WnsGpsFilter converged(options(nav::Discretization::kPaperContinuous), kFrame,
                                    nav::FilterStart{1000.0, nav::Vec2::Zero(), 0.0, 0.0, 0.0});
  nav::WnsGpsFilter f = converged;
  for (auto _ : state) {
    f = converged;
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_FilterCopy);
BENCHMARK(BM_GnssUpdate)->Arg(2)->Arg(6)->Arg(12);
BENCHMARK(BM_GnssUpdateWithPhase)->Arg(6)->Arg(12);
BENCHMARK(BM_GnssUpdateDefaultVariant)->Arg(6)->Arg(12);

// An epoch of n satellites with `bands` codes each (L1, L2, L5), the models
// as the runner makes them (ionosphere shape with gradients).
nav::MultiFrequencyEpoch multi_epoch(int n_sats, int bands) {
  const nav::GnssEpoch base = epoch(n_sats, 0.0);
  const double freqs[] = {1575.42e6, 1227.60e6, 1176.45e6};
  nav::MultiFrequencyEpoch e;
  for (const nav::SatelliteMeasurement& m : base.satellites) {
    nav::PointSatellite s;
    s.prn = m.prn;
    s.r_sat_ecef_m = m.r_sat_ecef_m;
    for (int j = 0; j < bands; ++j) {
      nav::PointCode c;
      c.frequency_hz = freqs[j];
      c.band = j;
      c.band_rank = j;
      c.pseudorange_m = m.pseudorange_m + 0.1 * j;
      s.codes.push_back(c);
    }
    nav::PathModel pm;
    pm.iono_ref_m = 4.0;
    pm.iono_shape = nav::IonoVector(4.0, 300.0 * std::cos(m.prn), 300.0 * std::sin(m.prn));
    pm.iono_sigma_m = 2.0;
    pm.common_sigma_m = 0.5;
    pm.code_sigma_m.assign(static_cast<std::size_t>(bands), 0.5);
    e.satellites.push_back(s);
    e.models.push_back(pm);
  }
  return e;
}

void BM_GnssOnlyEpoch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int bands = static_cast<int>(state.range(1));
  nav::GnssOnlyOptions o;
  o.iono_init_sigma = nav::IonoVector(0.5, 0.004, 0.004);
  o.iono_psd = o.iono_init_sigma.array().square() / 3600.0;
  o.gate_alpha = 1e-12;  // nothing excluded
  o.satellite_error_states = state.range(2) != 0;
  nav::GnssOnlyFilter f(o);
  f.start(0.0, kFrame.origin_ecef_m(), Eigen::Matrix3d::Identity(), "G", Eigen::VectorXd::Zero(1), 1.0);
  const nav::MultiFrequencyEpoch e = multi_epoch(n, bands);
  f.on_epoch(1.0, e);  // band bias states added: the timed epochs are steady-state ones
  const nav::GnssOnlyFilter converged = f;
  for (auto _ : state) {
    f = converged;
    benchmark::DoNotOptimize(f.on_epoch(2.0, e));
  }
  state.counters["states"] = static_cast<double>(f.state().size());
  state.SetLabel(std::to_string(n) + " satellites x " + std::to_string(bands) + " bands" +
                 (o.satellite_error_states ? "" : ", satellite errors white"));
}
// The third argument: each satellite's error as a state (the default), or white as before it was one.
BENCHMARK(BM_GnssOnlyEpoch)->Args({6, 1, 1})->Args({30, 3, 1})->Args({6, 1, 0})->Args({30, 3, 0});

void BM_MonteCarloPaperA(benchmark::State& state) {
  const sim::Scenario s = sim::load_scenario(std::string(WNS_SCENARIO_DIR) + "/paper_a.json");
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim::run_monte_carlo(s, sim::default_filters(s), 100, s.seed, threads));
  }
}
BENCHMARK(BM_MonteCarloPaperA)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
