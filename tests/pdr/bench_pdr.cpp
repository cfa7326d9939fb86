// Samples per second through the whole front end (validator, tilt,
// low-pass, detector, features, step length, heading), one core.
#include "wns/pdr/front_end.hpp"
#include "wns/pdr/imu_synthesis.hpp"

#include <benchmark/benchmark.h>

namespace {

std::vector<wns::pdr::ImuSample> walk_samples() {
  std::vector<wns::pdr::SynthesisStep> steps;
  double t = 0.0, heading = 0.0;
  for (int k = 0; k < 600; ++k) {
    const double f = 1.4 + 0.8 * ((k / 50) % 2);
    t += 1.0 / f;
    if (k % 100 > 90) heading += 0.15;
    steps.push_back({t, f, 0.5 + 0.15 * f, heading});
  }
  return wns::pdr::synthesize_imu(steps, wns::pdr::SynthesisOptions{});
}

void BM_FrontEndSamples(benchmark::State& state) {
  const auto samples = walk_samples();
  const wns::pdr::WeinbergModel model;
  std::size_t steps = 0;
  for (auto _ : state) {
    wns::pdr::FrontEnd fe(wns::pdr::FrontEndOptions{}, model);
    for (const auto& s : samples) fe.process(s);
    fe.finish();
    steps += fe.steps().size();
    benchmark::DoNotOptimize(steps);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * samples.size()));
  state.counters["steps_per_run"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FrontEndSamples)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
