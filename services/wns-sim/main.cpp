// wns-sim: Monte Carlo simulation of a wns-scenario/1 walk with the
// tightly coupled filter, its baselines and variants.
#include "compare.hpp"
#include "plot.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/shutdown.hpp"
#include "wns/sim/raw_imu.hpp"
#include "wns/sim/report.hpp"
#include "wns/sim/runner.hpp"
#include "wns/sim/scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

namespace {

constexpr const char* kSummary =
    "wns-sim --scenario FILE [--runs N] [--seed S] [--threads T] [--raw-imu] [--smooth] --report OUT.json [--plot OUT.png]\n"
    "wns-sim --scenario FILE --compare POSES.jsonl [--filter NAME] [--first-run K] [--seed S] [--plot OUT.png]\n"
    "\n"
    "Runs N Monte Carlo runs (default: the scenario's monte_carlo.runs) of the walk in FILE\n"
    "(format wns-scenario/1) through the filters tightly_coupled (the paper's), loosely_coupled,\n"
    "wns_only and the variants tightly_coupled_exact and tightly_coupled_multipath, prints a\n"
    "summary table, writes the wns-sim-report/1 JSON to OUT.json and, with --plot, a PNG of the\n"
    "errors against step (gnuplot).\n"
    "With --compare, scores the poses of a live run (wns-echo --format json) of wearers\n"
    "wearer-000.. (walking runs K, K+1, ..) against their truth, beside the same filter offline\n"
    "and dead reckoning alone, and plots the first wearer's track.\n"
    "With --raw-imu, every run goes through synthesized waist IMU samples and the WNS front end\n"
    "(step detection, step length with a Weinberg constant calibrated on a separate walk,\n"
    "gyro heading) before the filters.\n"
    "\n"
    "A bad scenario exits with status 3, a --compare file with nothing usable in it with 5.";

enum Exit {
  kOk = wns::service::kExitOk,
  kScenarioError = wns::service::kExitConfig,
  kOutputError = wns::service::kExitRuntimeError,
};

/// The sim.* keys, beside the common ones.
void declare_keys(wns::service::Config& config) {
  wns::service::add_common_keys(config);
  config.add_string("sim.scenario", "", "the wns-scenario/1 walk to simulate (required)");
  config.add_string("sim.report", "", "the wns-sim-report/1 JSON to write (required without --compare)");
  config.add_string("sim.plot", "", "PNG to plot to with gnuplot (empty: no plot)");
  config.add_string("sim.compare", "", "poses of a live run (wns-echo --format json lines) to score (empty: simulate)");
  config.add_string("sim.filter", "tightly_coupled_multipath", "--compare: the filter to run offline beside them");
  config.add_int("sim.first_run", 0, 0, 2147483647, "", "--compare: the run the first wearer walks");
  config.add_int("sim.runs", 0, 1, 1000000, "", "Monte Carlo runs (not set: the scenario's monte_carlo.runs)");
  config.add_int("sim.seed", 0, 0, 9223372036854774784LL, "", "random seed (not set: the scenario's seed)");
  config.add_int("sim.threads", 0, 1, 256, "", "worker threads (not set: one per hardware thread)");
  config.add_bool("sim.smooth", false,
                  "also smooth every run (fixed-interval RTS) and report each filter's smoothed track as \"smoothed\"");
  config.add_bool("sim.raw_imu", false,
                  "run every walk through synthesized waist IMU samples and the WNS front end before the filters");
}

/// The required keys; an empty message when they are there.
std::string missing_key(const wns::service::Config& config) {
  if (config.get_string("sim.scenario").empty()) return "--scenario FILE (sim.scenario) is required";
  if (config.get_string("sim.report").empty() && config.get_string("sim.compare").empty())
    return "--report OUT.json (sim.report) is required";
  return "";
}

/// The Monte Carlo runs: the table on stdout, the report and the plot; the exit status.
int simulate(const wns::sim::Scenario& scenario, const wns::service::Config& config) {
  const int runs = config.is_set("sim.runs") ? static_cast<int>(config.get_int("sim.runs")) : scenario.runs;
  const std::uint64_t seed = config.is_set("sim.seed") ? static_cast<std::uint64_t>(config.get_int("sim.seed"))
                                                       : scenario.seed;
  const int threads = config.is_set("sim.threads")
                          ? static_cast<int>(config.get_int("sim.threads"))
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string& report = config.get_string("sim.report");
  const std::string& plot = config.get_string("sim.plot");

  const auto t_start = std::chrono::steady_clock::now();
  double last_shown = -1.0;
  const auto progress = [&](int done, int total) {
    // Shown once the runs take more than a second, then every quarter second and at the end.
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    if (elapsed < 1.0 && last_shown < 0.0) return;
    if (done < total && elapsed - last_shown < 0.25) return;
    if (done == total && last_shown < 0.0) return;
    last_shown = elapsed;
    std::fprintf(stderr, "\rwns-sim: run %d/%d (%.1f s)%s", done, total, elapsed, done == total ? "\n" : "");
  };
  wns::sim::RunTransform transform;
  if (config.get_bool("sim.raw_imu")) {
    const wns::nav::LocalFrame frame(wns::nav::Geodetic{scenario.lat_deg * wns::nav::kDegToRad,
                                                        scenario.lon_deg * wns::nav::kDegToRad, scenario.height_m});
    const wns::sim::RawImuOptions raw = wns::sim::calibrate_front_end(scenario, frame, 1000000, seed);
    std::cout << "raw IMU through the front end, Weinberg k " << raw.weinberg_k << ", step length sigma white "
              << 100.0 * raw.uncertainty.length_white_fraction << " %, persisting "
              << 100.0 * raw.uncertainty.length_bias_fraction << " % (calibration walk: run 1000000)\n";
    transform = [&scenario, raw](const wns::sim::RunData& run, int r) {
      return wns::sim::with_front_end_steps(scenario, run, r, raw);
    };
  }
  std::vector<wns::sim::FilterSetup> filters = wns::sim::default_filters(scenario);
  for (wns::sim::FilterSetup& f : filters) f.smooth = config.get_bool("sim.smooth");
  const wns::sim::MonteCarloResult result =
      wns::sim::run_monte_carlo(scenario, filters, runs, seed, threads, progress, transform);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  std::cout << wns::sim::summary_table(result);
  std::cout << "wall time " << elapsed << " s\n";

  std::ofstream out(report);
  out << wns::sim::report_json(result);
  out.close();
  if (!out) {
    std::cerr << "wns-sim: cannot write report " << report << '\n';
    return kOutputError;
  }
  if (!plot.empty()) {
    const std::string plot_error = wns::sim_cli::plot_report(result, plot);
    if (!plot_error.empty()) {
      std::cerr << "wns-sim: plot " << plot << ": " << plot_error << '\n';
      return kOutputError;
    }
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  wns::service::Config config;
  declare_keys(config);
  wns::service::CliSpec spec;
  spec.name = "wns-sim";
  spec.summary = kSummary;
  spec.flag_keys = {{"--scenario", "sim.scenario"}, {"--report", "sim.report"}, {"--plot", "sim.plot"},
                    {"--compare", "sim.compare"},   {"--filter", "sim.filter"}, {"--first-run", "sim.first_run"},
                    {"--runs", "sim.runs"},         {"--seed", "sim.seed"},     {"--threads", "sim.threads"}};
  spec.switch_flags = {{"--raw-imu", "sim.raw_imu"}, {"--smooth", "sim.smooth"}};
  if (const int status = wns::service::parse_command_line(argc, argv, spec, config, missing_key); status >= 0)
    return status;
  wns::sim::Scenario scenario;
  try {
    scenario = wns::sim::load_scenario(config.get_string("sim.scenario"));
  } catch (const wns::sim::ScenarioError& e) {
    std::cerr << "wns-sim: " << e.what() << '\n';
    return kScenarioError;
  }
  if (!config.get_string("sim.compare").empty()) {
    wns::sim_cli::CompareRequest request;
    request.poses_path = config.get_string("sim.compare");
    request.filter = config.get_string("sim.filter");
    request.first_run = static_cast<int>(config.get_int("sim.first_run"));
    request.seed = config.is_set("sim.seed") ? static_cast<std::uint64_t>(config.get_int("sim.seed")) : scenario.seed;
    request.plot_path = config.get_string("sim.plot");
    return wns::sim_cli::compare_live_run(scenario, request);
  }
  return simulate(scenario, config);
}
