// The fixed-interval smoother's cost, as JSON lines on standard output:
//  - a 500-step walk (paper B, run 0) through the default variant: the forward
//    filter alone against the forward filter with its records and the backward
//    pass, medians of repeated runs, and their ratio;
//  - a long synthetic walk (bench_smoother STEPS, default 1000000) with its
//    records spilled to a file: the forward pass with and without records, the
//    backward pass alone, the file's size and the process's peak resident set.
// One thread throughout.
#include "wns/nav/filter.hpp"
#include "wns/nav/range_model.hpp"
#include "wns/nav/smoother.hpp"
#include "wns/nav/smoother_file.hpp"
#include "wns/sim/generator.hpp"
#include "wns/sim/runner.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace wns;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const sim::FilterSetup& setup_named(const std::vector<sim::FilterSetup>& all, const std::string& name) {
  for (const sim::FilterSetup& f : all)
    if (f.name == name) return f;
  std::fprintf(stderr, "bench_smoother: no filter %s\n", name.c_str());
  std::exit(1);
}

/// The forward filter over a run, recording into store when given; the smoothed track's rms error when smoothing.
double run_once(const sim::Scenario& s, const nav::LocalFrame& frame, const sim::RunData& data,
                const nav::FilterOptions& o, nav::SmootherStore* store) {
  nav::FilterStart start;
  start.t_s = s.gps_tow_s;
  start.heading_rad = data.start_heading_rad;
  nav::WnsGpsFilter filter(o, frame, start);
  filter.record_for_smoothing(store);
  std::size_t j = 0;
  for (const nav::StepEvent& step : data.steps) {
    for (; j < data.epochs.size() && data.epochs[j].t_s <= step.t_s; ++j) filter.on_epoch(data.epochs[j]);
    filter.on_step(step);
  }
  if (!store) return filter.nominal().d_ne_m.norm();
  double sq = 0.0;
  nav::smooth(*store, filter.node(), [&](const nav::SmoothedNode& n) {
    if (n.index > 0) sq += (n.node.nominal.d_ne_m - data.truth[n.index - 1].d_ne_m).squaredNorm();
  });
  return std::sqrt(sq / static_cast<double>(data.steps.size()));
}

void short_walk(const std::string& scenario_dir) {
  const sim::Scenario s = sim::load_scenario(scenario_dir + "/paper_b.json");
  const nav::LocalFrame frame(nav::Geodetic{s.lat_deg * nav::kDegToRad, s.lon_deg * nav::kDegToRad, s.height_m});
  const sim::RunData data = sim::generate_run(s, frame, 0, s.seed);
  const std::vector<sim::FilterSetup> filters = sim::default_filters(s);
  for (const char* name : {"tightly_coupled", "tightly_coupled_multipath"}) {
    const nav::FilterOptions& o = setup_named(filters, name).options;
    std::vector<double> forward, memory, file;
    for (int rep = 0; rep < 60; ++rep) {
      auto t0 = std::chrono::steady_clock::now();
      run_once(s, frame, data, o, nullptr);
      forward.push_back(seconds_since(t0));
      nav::MemorySmootherStore m;
      t0 = std::chrono::steady_clock::now();
      run_once(s, frame, data, o, &m);
      memory.push_back(seconds_since(t0));
      nav::FileSmootherStore f;
      t0 = std::chrono::steady_clock::now();
      run_once(s, frame, data, o, &f);
      file.push_back(seconds_since(t0));
    }
    const double base = median(forward);
    std::printf("{\"bench\":\"smoother_500_steps\",\"filter\":\"%s\",\"steps\":%zu,\"forward_ms\":%.3f,"
                "\"forward_and_smoothing_memory_ms\":%.3f,\"forward_and_smoothing_file_ms\":%.3f,"
                "\"ratio_memory\":%.3f,\"ratio_file\":%.3f}\n",
                name, data.steps.size(), 1e3 * base, 1e3 * median(memory), 1e3 * median(file), median(memory) / base,
                median(file) / base);
  }
}

/// A long walk made step by step: 0.7 m steps at 2 Hz, a quarter turn every 200 steps,
/// step and gyro errors as the paper's scenario states them, 1 Hz epochs of 6 satellites
/// with 1 m white noise and a drifting receiver clock.
class LongWalk {
 public:
  explicit LongWalk(const nav::LocalFrame& frame) : frame_(frame), rng_(20021031) {
    for (int i = 0; i < 6; ++i) {
      const double az = 2.0 * nav::kPi * i / 6.0;
      const double el = (25.0 + 10.0 * i) * nav::kDegToRad;
      sats_.push_back(frame.origin_ecef_m() + 2.2e7 * nav::direction_ecef(frame.origin(), az, el));
    }
  }
  nav::StepEvent next_step() {
    ++k_;
    const double turn = (k_ % 200 == 0) ? 0.5 * nav::kPi : 0.0;
    heading_ += turn;
    truth_ += 0.7 * nav::Vec2(std::cos(heading_), std::sin(heading_));
    nav::StepEvent e;
    e.index = static_cast<std::uint64_t>(k_);
    e.t_s = 0.5 * static_cast<double>(k_);
    e.frequency_hz = 2.0;
    e.duration_s = 0.5;
    e.length_m = 0.7 + 0.02 + noise_(rng_) * 0.03;
    e.heading_increment_rad = turn + (0.05 * nav::kDegToRad) * 0.5 + noise_(rng_) * 0.05 * nav::kDegToRad * 0.7071;
    e.length_sigma_m = 0.03;
    e.length_bias_sigma_m = 0.02;
    e.heading_increment_sigma_rad = 0.05 * nav::kDegToRad * 0.7071;
    e.quality = 1.0;
    return e;
  }
  /// The epoch at the current step's time (every second step).
  nav::GnssEpoch epoch() {
    nav::GnssEpoch e;
    e.t_s = 0.5 * static_cast<double>(k_);
    const nav::Vec3 user = frame_.ecef_from_moved(truth_);
    const double clock = 100.0 + 0.05 * e.t_s;
    for (std::size_t i = 0; i < sats_.size(); ++i) {
      nav::SatelliteMeasurement m;
      m.prn = static_cast<int>(i) + 1;
      m.r_sat_ecef_m = sats_[i];
      m.pseudorange_m = nav::range_geometry(sats_[i], user).range_m + clock + noise_(rng_);
      e.satellites.push_back(m);
    }
    return e;
  }
  const nav::Vec2& truth() const { return truth_; }
  long index() const { return k_; }

 private:
  nav::LocalFrame frame_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::vector<nav::Vec3> sats_;
  long k_ = 0;
  double heading_ = 0.0;
  nav::Vec2 truth_ = nav::Vec2::Zero();
};

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

/// The forward pass over `steps` steps; with a store, the records go there. Truth per step into truth.
nav::SmootherNode long_forward(const nav::FilterOptions& o, const nav::LocalFrame& frame, long steps,
                               nav::SmootherStore* store, std::vector<float>* truth) {
  LongWalk walk(frame);
  nav::FilterStart start;
  start.clock_bias_m = 100.0;
  nav::WnsGpsFilter filter(o, frame, start);
  filter.record_for_smoothing(store);
  for (long k = 0; k < steps; ++k) {
    const nav::StepEvent step = walk.next_step();
    if (k % 2 == 1) filter.on_epoch(walk.epoch());
    filter.on_step(step);
    if (truth) {
      truth->push_back(static_cast<float>(walk.truth().x()));
      truth->push_back(static_cast<float>(walk.truth().y()));
    }
  }
  return filter.node();
}

void long_walk(const std::string& scenario_dir, long steps) {
  const sim::Scenario s = sim::load_scenario(scenario_dir + "/paper_b.json");
  const nav::LocalFrame frame(nav::Geodetic{s.lat_deg * nav::kDegToRad, s.lon_deg * nav::kDegToRad, s.height_m});
  const std::vector<sim::FilterSetup> filters = sim::default_filters(s);
  for (const char* name : {"tightly_coupled", "tightly_coupled_multipath"}) {
    nav::FilterOptions o = setup_named(filters, name).options;
    o.epoch_timing = nav::EpochTiming::kExtrapolateLastStep;  // the epochs fall on the steps
    auto t0 = std::chrono::steady_clock::now();
    long_forward(o, frame, steps, nullptr, nullptr);
    const double forward_s = seconds_since(t0);
    std::vector<float> truth;
    truth.reserve(static_cast<std::size_t>(2 * steps));
    nav::FileSmootherStore store;
    if (!store.ok()) {
      std::fprintf(stderr, "bench_smoother: %s\n", store.open_error().c_str());
      std::exit(1);
    }
    t0 = std::chrono::steady_clock::now();
    const nav::SmootherNode last = long_forward(o, frame, steps, &store, &truth);
    const double recording_s = seconds_since(t0);
    double sq_smoothed = 0.0;
    t0 = std::chrono::steady_clock::now();
    const nav::SmootherRun run = nav::smooth(store, last, [&](const nav::SmoothedNode& n) {
      if (n.index == 0) return;
      const std::size_t i = 2 * (n.index - 1);
      sq_smoothed += (n.node.nominal.d_ne_m - nav::Vec2(truth[i], truth[i + 1])).squaredNorm();
    });
    const double backward_s = seconds_since(t0);
    if (!run.ok) {
      std::fprintf(stderr, "bench_smoother: %s\n", run.error.c_str());
      std::exit(1);
    }
    std::printf("{\"bench\":\"smoother_long_walk\",\"filter\":\"%s\",\"steps\":%ld,\"states\":%ld,\"forward_s\":%.2f,"
                "\"forward_recording_s\":%.2f,\"backward_s\":%.2f,\"record_file_mb\":%.0f,\"peak_rss_mb\":%.1f,"
                "\"smoothed_rms_error_m\":%.3f}\n",
                name, steps, static_cast<long>(last.covariance.rows()), forward_s, recording_s, backward_s,
                static_cast<double>(store.bytes()) / 1e6, static_cast<double>(peak_rss_kb()) / 1024.0,
                std::sqrt(sq_smoothed / static_cast<double>(steps)));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 1000000;
  if (steps < 1) {
    std::fprintf(stderr, "usage: bench_smoother [STEPS >= 1]\n");
    return 2;
  }
  short_walk(WNS_SCENARIO_DIR);
  long_walk(WNS_SCENARIO_DIR, steps);
  return 0;
}
