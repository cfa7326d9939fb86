#include "wns/sim/runner.hpp"

#include "wns/nav/smoother.hpp"
#include "wns/nav/spp.hpp"

#include <boost/math/distributions/chi_squared.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace wns::sim {

namespace {

using nav::kDegToRad;
using nav::kRadToDeg;

double wrap_pi(double a) { return std::remainder(a, 2.0 * nav::kPi); }

double chi2_quantile(double dof, double p) { return boost::math::quantile(boost::math::chi_squared(dof), p); }

}  // namespace

nav::FilterOptions paper_filter_options(const Scenario& s) {
  const ErrorModel& e = s.errors;
  nav::FilterOptions o;
  o.discretization = nav::Discretization::kPaperContinuous;
  o.epoch_timing = nav::EpochTiming::kExtrapolateLastStep;
  o.init_position_sigma_m = 0.1;
  o.init_velocity_sigma_mps = 0.05;
  // The initial heading offset is a fixed value; the filter is told its size as 1 sigma.
  o.init_heading_sigma_rad = std::max(std::abs(e.initial_heading_error_deg), 1.0) * kDegToRad;
  o.init_step_length_sigma_m = std::max(e.step_length_bias_sigma_m, 1e-3);
  o.init_gyro_bias_sigma_radps = std::max(e.gyro_bias_sigma_dps, 1e-3) * kDegToRad;
  o.init_clock_bias_sigma_m = std::max(e.clock_initial_bias_sigma_m, 1.0);
  o.init_clock_drift_sigma_mps = std::max(e.clock_initial_drift_sigma_mps, 0.01);
  o.noise.heading_psd_rad2_per_s = std::pow(e.gyro_white_noise_dps_rthz * kDegToRad, 2);
  o.noise.step_length_white_sigma_m = e.step_length_white_sigma_m;
  o.noise.step_time_sigma_s = e.step_time_jitter_sigma_s;
  o.noise.clock_bias_psd_m2_per_s = e.clock_bias_psd_m2_per_s;
  o.noise.clock_drift_psd_m2_per_s3 = e.clock_drift_psd_m2_per_s3;
  // The paper's velocity random walk w_v, by this procedure (not tuned to any figure):
  // (17) lets the heading error into dV only through the rates s' and psi', so the
  // velocity image of the gyro's white noise, dV' = s u_perp w_psi, must come through
  // w_v: q_v = s_max^2 ARW^2, s_max the scenario's fastest gait speed. The white step
  // errors do not accumulate in velocity (each step's speed is computed afresh) and
  // are not put there.
  double s_max = 0.0;
  for (const GaitPart& g : s.gait) s_max = std::max(s_max, g.frequency_hz * g.length_m);
  o.noise.velocity_psd_m2_per_s3 = s_max * s_max * o.noise.heading_psd_rad2_per_s;
  // The paper treats every pseudorange error as white. Each is given the white variance
  // it is equivalent to: the troposphere residual mapped by 1 / sin(el) (elevation
  // weighting of the zenith sigma); the receiver noise as it is; the multipath, a
  // Gauss-Markov error of correlation time tau seen every epoch interval dt, the
  // variance that makes the mean of the tau / dt epochs of one correlation time as
  // uncertain as the multipath's own mean over tau, 2 e^-1 sigma^2:
  //   sigma_eq^2 = (tau / dt) 2 e^-1 sigma_mp^2.
  const double mp_equivalent2 = std::max(e.multipath_correlation_s / s.epoch_interval_s, 1.0) * 2.0 * std::exp(-1.0) *
                                e.multipath_sigma_m * e.multipath_sigma_m;
  o.elevation_weighting = true;
  o.pseudorange_sigma_m = std::max(e.troposphere_residual_zenith_m, 0.01);
  o.pseudorange_floor_sigma_m =
      std::max(std::sqrt(e.pseudorange_white_sigma_m * e.pseudorange_white_sigma_m + mp_equivalent2), 0.05);
  // The paper's model: one receiver clock for every system, step sigmas from its own noise.
  o.inter_system_bias_states = false;
  o.use_step_sigmas = false;
  return o;
}

std::vector<FilterSetup> default_filters(const Scenario& s) {
  const nav::FilterOptions paper = paper_filter_options(s);
  const ErrorModel& e = s.errors;
  std::vector<FilterSetup> out;
  out.push_back({"tightly_coupled", Aiding::kPseudoranges, paper});
  // The loosely coupled baseline takes its fixes' covariance from a plain white pseudorange sigma.
  nav::FilterOptions loose = paper;
  loose.elevation_weighting = false;
  loose.pseudorange_floor_sigma_m = 0.0;
  loose.pseudorange_sigma_m = std::max(
      std::sqrt(e.pseudorange_white_sigma_m * e.pseudorange_white_sigma_m + e.multipath_sigma_m * e.multipath_sigma_m +
                e.troposphere_residual_zenith_m * e.troposphere_residual_zenith_m),
      0.05);
  out.push_back({"loosely_coupled", Aiding::kPositionFixes, loose});
  out.push_back({"wns_only", Aiding::kNone, paper});
  // The variants keep the scenario's direct error model (not the paper's white equivalents).
  nav::FilterOptions exact = paper;
  exact.discretization = nav::Discretization::kExactStep;
  exact.epoch_timing = nav::EpochTiming::kInterpolateNextStep;
  exact.elevation_weighting = false;
  exact.pseudorange_floor_sigma_m = 0.0;
  exact.pseudorange_sigma_m = loose.pseudorange_sigma_m;
  exact.inter_system_bias_states = true;
  exact.use_step_sigmas = true;
  out.push_back({"tightly_coupled_exact", Aiding::kPseudoranges, exact});
  // Multipath as per-satellite Gauss-Markov states: R keeps only the white noise.
  nav::FilterOptions mp = exact;
  mp.multipath_states = e.multipath_sigma_m > 0.0;
  mp.multipath_sigma_m = std::max(e.multipath_sigma_m, 1e-3);
  mp.multipath_correlation_s = e.multipath_correlation_s;
  // The troposphere residual (a zenith constant per run, mapped by 1 / sin(el)) as its own
  // state: R keeps only the receiver's white noise.
  mp.troposphere_state = e.troposphere_residual_zenith_m > 0.0;
  mp.troposphere_zenith_sigma_m = std::max(e.troposphere_residual_zenith_m, 1e-3);
  mp.pseudorange_sigma_m = std::max(e.pseudorange_white_sigma_m, 0.05);
  // The carrier as the simulator makes it (generator.cpp): white noise of sigma^2 = s^2 (1 + 1 / sin^2 el),
  // the filter's a = b = s, and nothing else: no change of the atmosphere between epochs (the troposphere
  // residual is a constant, there is no ionosphere) and no antenna motion beyond the step model's.
  if (e.carrier_phase_sigma_m > 0.0) {
    mp.phase_sigma_a_m = e.carrier_phase_sigma_m;
    mp.phase_sigma_b_m = e.carrier_phase_sigma_m;
  }
  mp.phase_delay_rate_sigma_mps = 0.0;
  mp.phase_motion_horizontal_sigma_m = 0.0;
  mp.phase_motion_vertical_sigma_m = 0.0;

  // The step-length error persists: the scenario states a constant per run, so the state
  // keeps the random constant (an infinite correlation time); its sigma comes with the step.
  mp.noise.step_length_bias_sigma_m = e.step_length_bias_sigma_m;
  out.push_back({"tightly_coupled_multipath", Aiding::kPseudoranges, mp});
  return out;
}

namespace {
// The errors of the filter against the truth at step k, their NEES and the protection level.
void score_step(const nav::WnsNominal& x, const nav::Mat9& covariance, const RunData& data, std::size_t k,
                double protection_level_risk, RunScore& score) {
  const TruthStep& truth = data.truth[k];
  Eigen::Matrix<double, 7, 1> err;
  err << x.d_ne_m - truth.d_ne_m, wrap_pi(x.heading_rad - truth.heading_rad),
      data.step_length_bias_m - x.step_length_correction_m, data.gyro_bias_radps - x.gyro_bias_radps,
      x.clock_bias_m - data.clock_bias_at_step_m[k], x.clock_drift_mps - data.clock_drift_at_step_mps[k];
  score.position_ne_m.push_back(x.d_ne_m);
  score.horizontal_error_m.push_back(err.head<2>().norm());
  score.heading_error_rad.push_back(err(2));
  score.gyro_bias_error_radps.push_back(-err(4));
  score.gyro_bias_estimate_radps.push_back(x.gyro_bias_radps);

  static const int kIdx[7] = {nav::kDn, nav::kDe, nav::kPsi, nav::kL, nav::kEps, nav::kCb, nav::kCd};
  const int n = score.nees_dof;
  Eigen::MatrixXd p(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) p(a, b) = covariance(kIdx[a], kIdx[b]);
  const Eigen::VectorXd e = err.head(n);
  score.nees.push_back(e.dot(p.ldlt().solve(e)));
  const nav::Mat2 p_pos = covariance.block<2, 2>(nav::kDn, nav::kDn);
  score.nees_position.push_back(err.head<2>().dot(p_pos.ldlt().solve(nav::Vec2(err.head<2>()))));
  score.protection_level_m.push_back(nav::protection_level_m(p_pos, protection_level_risk));
}
}  // namespace

namespace {

/// The smoothed track scored as the forward one: node_of_step[k] is the node step k left.
void score_smoothed(const nav::WnsGpsFilter& filter, nav::SmootherStore& store,
                    const std::vector<std::size_t>& node_of_step, const RunData& data, double protection_level_risk,
                    const RunScore& forward, RunScore& score) {
  const nav::SmoothedWalk walk = nav::smooth_walk(store, filter.node());
  score = RunScore();
  score.nees_dof = forward.nees_dof;
  if (!walk.ok) throw std::runtime_error("smoothing: " + walk.error);
  for (std::size_t k = 0; k < node_of_step.size(); ++k) {
    score_step(walk.nominal[node_of_step[k]], walk.covariance[node_of_step[k]], data, k, protection_level_risk, score);
  }
}

}  // namespace

RunScore run_filter(const FilterSetup& setup, const Scenario& s, const nav::LocalFrame& frame, const RunData& data,
                    RunScore* smoothed) {
  nav::FilterStart start;
  start.t_s = s.gps_tow_s;
  start.heading_rad = data.start_heading_rad;
  nav::WnsGpsFilter filter(setup.options, frame, start);
  nav::MemorySmootherStore store;
  std::vector<std::size_t> node_of_step;
  const bool smoothing = setup.smooth && smoothed;
  if (smoothing) filter.record_for_smoothing(&store);

  RunScore score;
  const bool clock_estimated = setup.aiding == Aiding::kPseudoranges;
  score.nees_dof = clock_estimated ? 7 : 5;
  score.nis.assign(data.epochs.size(), 0.0);
  score.nis_dof.assign(data.epochs.size(), 0);
  const auto epoch_index = [&](double t_s) {
    return static_cast<std::size_t>(std::lround((t_s - s.gps_tow_s) / s.epoch_interval_s));
  };
  const auto account = [&](const nav::UpdateReport& r) {
    if (r.held) return;
    score.warnings += static_cast<int>(r.warnings.size());
    score.measurements_used += r.used;
    score.measurements_rejected += r.rejected;
    score.phase_used += r.phase_used;
    score.phase_rejected += r.phase_rejected;
    if (r.used > 0) {
      ++score.updates;
      const std::size_t i = epoch_index(r.t_s);
      if (i < score.nis.size()) {
        score.nis[i] = r.nis;
        score.nis_dof[i] = r.nis_dof;
      }
    } else {
      ++score.epochs_without_update;
    }
  };

  const nav::SppOptions spp{setup.options.pseudorange_sigma_m, 10, 1e-4};
  std::size_t j = 0;
  for (std::size_t k = 0; k < data.steps.size(); ++k) {
    const nav::StepEvent& step = data.steps[k];
    for (; j < data.epochs.size() && data.epochs[j].t_s <= step.t_s; ++j) {
      const nav::GnssEpoch& epoch = data.epochs[j];
      if (setup.aiding == Aiding::kPseudoranges) {
        account(filter.on_epoch(epoch));
      } else if (setup.aiding == Aiding::kPositionFixes) {
        if (epoch.satellites.size() < 4) {
          ++score.epochs_without_update;
          continue;
        }
        const nav::WnsNominal& x = filter.nominal();
        const nav::SppResult fix = nav::solve_spp(epoch, frame.ecef_from_moved(x.d_ne_m), x.clock_bias_m, spp);
        if (!fix.ok) {
          ++score.epochs_without_update;
          continue;
        }
        const nav::Geodetic g = nav::geodetic_from_ecef(fix.r_ecef_m);
        const Eigen::Matrix3d r_ned = nav::LocalFrame::ned_from_ecef_rotation(g);
        const nav::Mat2 cov = (r_ned * fix.covariance.topLeftCorner<3, 3>() * r_ned.transpose()).topLeftCorner<2, 2>();
        account(filter.on_position_fix(epoch.t_s, frame.moved_from_geodetic(g), cov, setup.options.gate_alpha));
      }
    }
    const nav::StepReport step_report = filter.on_step(step);
    score.warnings += static_cast<int>(step_report.warnings.size());
    for (const nav::UpdateReport& r : step_report.updates) account(r);

    score_step(filter.nominal(), filter.covariance(), data, k, setup.options.protection_level_risk, score);
    node_of_step.push_back(store.size());
  }
  if (smoothing)
    score_smoothed(filter, store, node_of_step, data, setup.options.protection_level_risk, score, *smoothed);
  return score;
}

namespace {

/// Coverage, position NEES and protection-level figures over every step of every run.
void score_consistency(const std::vector<std::vector<RunScore>>& scores, std::size_t fi, FilterSummary& sum) {
  // Inside the 95% ellipse: e^T P^-1 e <= chi2_2(0.95) = -2 ln 0.05.
  const double inside_95 = -2.0 * std::log(0.05);
  long n = 0;
  long inside = 0;
  long bounded = 0;
  double nees = 0.0;
  std::vector<double> hpl;
  for (const auto& row : scores) {
    const RunScore& sc = row[fi];
    for (std::size_t k = 0; k < sc.nees_position.size(); ++k) {
      ++n;
      nees += sc.nees_position[k];
      if (sc.nees_position[k] <= inside_95) ++inside;
      if (sc.horizontal_error_m[k] <= sc.protection_level_m[k]) ++bounded;
      hpl.push_back(sc.protection_level_m[k]);
    }
  }
  if (n == 0) return;
  sum.coverage_95_horizontal = static_cast<double>(inside) / static_cast<double>(n);
  sum.nees_position_mean = nees / static_cast<double>(n);
  sum.hpl_bound_fraction = static_cast<double>(bounded) / static_cast<double>(n);
  const auto mid = hpl.begin() + static_cast<std::ptrdiff_t>(hpl.size() / 2);
  std::nth_element(hpl.begin(), mid, hpl.end());
  sum.hpl_median_m = *mid;
}

}  // namespace

namespace {

using Scores = std::vector<std::vector<RunScore>>;  ///< [run][filter]

/// Every run through every filter on threads; run 0's gyro bias and visible satellites per step into result.
Scores score_runs(const Scenario& s, const nav::LocalFrame& frame, const std::vector<FilterSetup>& filters, int runs,
                  std::uint64_t seed, int threads, const Progress& progress, const RunTransform& transform,
                  MonteCarloResult& result, Scores& smoothed) {
  Scores scores(static_cast<std::size_t>(runs));
  smoothed.assign(static_cast<std::size_t>(runs), std::vector<RunScore>(filters.size()));
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  auto worker = [&]() {
    for (int r = next++; r < runs; r = next++) {
      const RunData data = transform ? transform(generate_run(s, frame, r, seed), r) : generate_run(s, frame, r, seed);
      std::vector<RunScore>& row = scores[static_cast<std::size_t>(r)];
      for (std::size_t fi = 0; fi < filters.size(); ++fi)
        row.push_back(run_filter(filters[fi], s, frame, data, &smoothed[static_cast<std::size_t>(r)][fi]));
      if (r == 0) {
        result.example_gyro_bias_true_dps = data.gyro_bias_radps * kRadToDeg;
        std::size_t j = 0;
        int visible = 0;
        for (const nav::StepEvent& st : data.steps) {
          for (; j < data.epochs.size() && data.epochs[j].t_s <= st.t_s; ++j) {
            visible = static_cast<int>(data.epochs[j].satellites.size());
          }
          result.visible_per_step.push_back(visible);
        }
      }
      const int d = ++done;
      if (progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d, runs);
      }
    }
  };
  const int n_threads = std::max(1, std::min(threads, runs));
  std::vector<std::thread> pool;
  for (int t = 1; t < n_threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return scores;
}

/// Filter fi's means over the runs at each of the first n_steps steps, its NEES band, and the rms, p95 and maximum of
/// the horizontal error (steps beyond the shortest run count in the rms and p95).
void per_step_statistics(const Scores& scores, std::size_t fi, std::size_t n_steps, FilterSummary& sum) {
  const int runs = static_cast<int>(scores.size());
  const double n_runs = static_cast<double>(runs);
  std::vector<double> all_h;
  double nees_total = 0.0;
  int steps_in_band = 0;
  const int nees_dof = scores[0][fi].nees_dof;
  sum.nees_dof = nees_dof;
  sum.nees_band_low = chi2_quantile(n_runs * nees_dof, 0.025) / n_runs;
  sum.nees_band_high = chi2_quantile(n_runs * nees_dof, 0.975) / n_runs;
  for (std::size_t k = 0; k < n_steps; ++k) {
    double h = 0.0;
    double psi = 0.0;
    double bias2 = 0.0;
    double nees = 0.0;
    for (int r = 0; r < runs; ++r) {
      const RunScore& sc = scores[static_cast<std::size_t>(r)][fi];
      h += sc.horizontal_error_m[k];
      psi += std::abs(sc.heading_error_rad[k]);
      bias2 += sc.gyro_bias_error_radps[k] * sc.gyro_bias_error_radps[k];
      nees += sc.nees[k];
      all_h.push_back(sc.horizontal_error_m[k]);
    }
    sum.mean_horizontal_error_m.push_back(h / n_runs);
    sum.mean_abs_heading_error_deg.push_back(psi / n_runs * kRadToDeg);
    sum.rms_gyro_bias_error_dps.push_back(std::sqrt(bias2 / n_runs) * kRadToDeg);
    sum.example_gyro_bias_estimate_dps.push_back(scores[0][fi].gyro_bias_estimate_radps[k] * kRadToDeg);
    const double anees = nees / n_runs;
    nees_total += anees;
    if (anees >= sum.nees_band_low && anees <= sum.nees_band_high) ++steps_in_band;
  }
  for (int r = 0; r < runs; ++r) {
    const RunScore& sc = scores[static_cast<std::size_t>(r)][fi];
    for (std::size_t k = n_steps; k < sc.horizontal_error_m.size(); ++k) all_h.push_back(sc.horizontal_error_m[k]);
  }
  sum.max_mean_horizontal_error_m =
      *std::max_element(sum.mean_horizontal_error_m.begin(), sum.mean_horizontal_error_m.end());
  double sq = 0.0;
  for (double v : all_h) sq += v * v;
  sum.rms_horizontal_error_m = std::sqrt(sq / static_cast<double>(all_h.size()));
  std::sort(all_h.begin(), all_h.end());
  sum.p95_horizontal_error_m = all_h[static_cast<std::size_t>(std::ceil(0.95 * all_h.size())) - 1];
  sum.nees_mean = nees_total / static_cast<double>(n_steps);
  sum.nees_steps_in_band_fraction = static_cast<double>(steps_in_band) / static_cast<double>(n_steps);
}

/// The final heading and gyro bias errors (rms over the runs) and the update counters.
void final_statistics(const Scores& scores, std::size_t fi, Aiding aiding, FilterSummary& sum) {
  const double n_runs = static_cast<double>(scores.size());
  double psi2 = 0.0;
  double b2 = 0.0;
  for (const std::vector<RunScore>& row : scores) {
    const RunScore& sc = row[fi];
    psi2 += sc.heading_error_rad.back() * sc.heading_error_rad.back();
    b2 += sc.gyro_bias_error_radps.back() * sc.gyro_bias_error_radps.back();
    sum.updates += sc.updates;
    sum.measurements_used += sc.measurements_used;
    sum.measurements_rejected += sc.measurements_rejected;
    sum.epochs_without_update += sc.epochs_without_update;
    sum.phase_used += sc.phase_used;
    sum.phase_rejected += sc.phase_rejected;
  }
  sum.final_heading_error_deg_rms = std::sqrt(psi2 / n_runs) * kRadToDeg;
  if (aiding != Aiding::kNone) sum.final_gyro_bias_error_dps_rms = std::sqrt(b2 / n_runs) * kRadToDeg;
}

/// NIS per degree of freedom, averaged over runs at each epoch, then over epochs, with its band.
void nis_statistics(const Scores& scores, std::size_t fi, FilterSummary& sum) {
  const std::size_t n_epochs = scores[0][fi].nis.size();
  double total = 0.0;
  double dof_total = 0.0;
  int epochs_used = 0;
  for (std::size_t i = 0; i < n_epochs; ++i) {
    double nis = 0.0;
    double dof = 0.0;
    for (const std::vector<RunScore>& row : scores) {
      nis += row[fi].nis[i];
      dof += row[fi].nis_dof[i];
    }
    if (dof > 0.0) {
      total += nis / dof;
      dof_total += dof;
      ++epochs_used;
    }
  }
  if (epochs_used > 0) {
    sum.nis_mean = total / epochs_used;
    const double dof_per_epoch = dof_total / epochs_used;
    sum.nis_band_low = chi2_quantile(dof_per_epoch, 0.025) / dof_per_epoch;
    sum.nis_band_high = chi2_quantile(dof_per_epoch, 0.975) / dof_per_epoch;
  }
}

}  // namespace

MonteCarloResult run_monte_carlo(const Scenario& s, const std::vector<FilterSetup>& filters, int runs,
                                 std::uint64_t seed, int threads, const Progress& progress,
                                 const RunTransform& transform) {
  const nav::LocalFrame frame(nav::Geodetic{s.lat_deg * kDegToRad, s.lon_deg * kDegToRad, s.height_m});
  MonteCarloResult result;
  result.scenario = s.name;
  result.runs = runs;
  result.seed = seed;
  Scores smoothed;
  const Scores scores = score_runs(s, frame, filters, runs, seed, threads, progress, transform, result, smoothed);
  std::size_t n_steps = scores.front().front().horizontal_error_m.size();
  for (const auto& row : scores) n_steps = std::min(n_steps, row.front().horizontal_error_m.size());
  const auto summary = [&](const Scores& sc, std::size_t fi) {
    FilterSummary sum;
    sum.name = filters[fi].name;
    per_step_statistics(sc, fi, n_steps, sum);
    final_statistics(sc, fi, filters[fi].aiding, sum);
    score_consistency(sc, fi, sum);
    if (filters[fi].aiding != Aiding::kNone) nis_statistics(scores, fi, sum);
    return sum;
  };
  for (std::size_t fi = 0; fi < filters.size(); ++fi) {
    FilterSummary sum = summary(scores, fi);
    if (filters[fi].smooth) {
      auto smooth_sum = std::make_shared<FilterSummary>(summary(smoothed, fi));
      // The updates are the forward filter's.
      smooth_sum->updates = sum.updates;
      smooth_sum->measurements_used = sum.measurements_used;
      smooth_sum->measurements_rejected = sum.measurements_rejected;
      smooth_sum->epochs_without_update = sum.epochs_without_update;
      sum.smoothed = std::move(smooth_sum);
    }
    result.filters.push_back(std::move(sum));
  }
  return result;
}

}  // namespace wns::sim
