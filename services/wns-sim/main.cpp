// wns-sim: Monte Carlo simulation of a wns-scenario/1 walk with the
// tightly coupled filter, its baselines and variants.
#include "compare.hpp"
#include "plot.hpp"
#include "wns/service/shutdown.hpp"
#include "wns/sim/raw_imu.hpp"
#include "wns/sim/report.hpp"
#include "wns/sim/runner.hpp"
#include "wns/sim/scenario.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

namespace {

constexpr const char* kUsage =
    "usage: wns-sim --scenario FILE [--runs N] [--seed S] [--threads T] [--raw-imu] --report OUT.json [--plot OUT.png]\n"
    "       wns-sim --scenario FILE --compare POSES.jsonl [--filter NAME] [--first-run K] [--seed S] [--plot OUT.png]\n"
    "\n"
    "Runs N Monte Carlo runs (default: the scenario's monte_carlo.runs) of the walk in FILE\n"
    "(format wns-scenario/1) through the filters tightly_coupled (the paper's), loosely_coupled,\n"
    "wns_only and the variants tightly_coupled_exact and tightly_coupled_multipath, prints a summary table, writes the wns-sim-report/1\n"
    "JSON to OUT.json and, with --plot, a PNG of the errors against step (gnuplot).\n"
    "With --compare, scores the poses of a live run (wns-echo --format json) of wearers\n"
    "wearer-000.. (walking runs K, K+1, ..) against their truth, beside the same filter offline\n"
    "and dead reckoning alone, and plots the first wearer's track.\n"
    "With --raw-imu, every run goes through synthesized waist IMU samples and the WNS front end\n"
    "(step detection, step length with a Weinberg constant calibrated on a separate walk,\n"
    "gyro heading) before the filters.\n"
    "\n"
    "exit status: 0 success, 1 cannot write an output, 2 bad command line, 3 bad scenario,\n"
    "5 nothing usable in the --compare file\n";

enum Exit {
  kOk = wns::service::kExitOk,
  kUsageError = wns::service::kExitUsage,
  kScenarioError = wns::service::kExitConfig,
  kOutputError = wns::service::kExitRuntimeError,
};

struct Args {
  std::string scenario;
  std::string report;
  std::string plot;
  std::string compare;
  std::string filter = "tightly_coupled_multipath";
  std::optional<int> first_run;
  bool raw_imu = false;
  std::optional<int> runs;
  std::optional<unsigned long long> seed;
  int threads = 0;
};

bool parse_int(const std::string& s, long long& out) {
  try {
    std::size_t pos = 0;
    out = std::stoll(s, &pos);
    return pos == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

std::optional<Args> parse_args(int argc, char** argv, std::string& error) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(kOk);
    }
    if (flag == "--raw-imu") {
      a.raw_imu = true;
      continue;
    }
    if (flag == "--version") {
      std::cout << "wns-sim 0.1.0\n";
      std::exit(kOk);
    }
    if (i + 1 >= argc) {
      error = "option " + flag + " needs a value";
      return std::nullopt;
    }
    const std::string value = argv[++i];
    long long n = 0;
    if (flag == "--scenario") {
      a.scenario = value;
    } else if (flag == "--report") {
      a.report = value;
    } else if (flag == "--plot") {
      a.plot = value;
    } else if (flag == "--compare") {
      a.compare = value;
    } else if (flag == "--filter") {
      a.filter = value;
    } else if (flag == "--first-run") {
      if (!parse_int(value, n) || n < 0) {
        error = "--first-run must be a non-negative integer, got '" + value + "'";
        return std::nullopt;
      }
      a.first_run = static_cast<int>(n);
    } else if (flag == "--runs") {
      if (!parse_int(value, n) || n < 1 || n > 1000000) {
        error = "--runs must be a positive integer, got '" + value + "'";
        return std::nullopt;
      }
      a.runs = static_cast<int>(n);
    } else if (flag == "--seed") {
      if (!parse_int(value, n) || n < 0) {
        error = "--seed must be a non-negative integer, got '" + value + "'";
        return std::nullopt;
      }
      a.seed = static_cast<unsigned long long>(n);
    } else if (flag == "--threads") {
      if (!parse_int(value, n) || n < 1 || n > 256) {
        error = "--threads must be an integer in 1..256, got '" + value + "'";
        return std::nullopt;
      }
      a.threads = static_cast<int>(n);
    } else {
      error = "unknown option " + flag;
      return std::nullopt;
    }
  }
  if (a.scenario.empty()) error = "--scenario is required";
  else if (a.report.empty() && a.compare.empty()) error = "--report is required";
  if (!error.empty()) return std::nullopt;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  std::string error;
  const std::optional<Args> args = parse_args(argc, argv, error);
  if (!args) {
    std::cerr << "wns-sim: " << error << "\n\n" << kUsage;
    return kUsageError;
  }
  wns::sim::Scenario scenario;
  try {
    scenario = wns::sim::load_scenario(args->scenario);
  } catch (const wns::sim::ScenarioError& e) {
    std::cerr << "wns-sim: " << e.what() << '\n';
    return kScenarioError;
  }
  if (!args->compare.empty()) {
    wns::sim::CompareRequest request;
    request.poses_path = args->compare;
    request.filter = args->filter;
    request.first_run = args->first_run.value_or(0);
    request.seed = args->seed.value_or(scenario.seed);
    request.plot_path = args->plot;
    return wns::sim::compare_live_run(scenario, request);
  }
  const int runs = args->runs.value_or(scenario.runs);
  const std::uint64_t seed = args->seed.value_or(scenario.seed);
  const int threads = args->threads > 0 ? args->threads
                                        : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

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
  if (args->raw_imu) {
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
  const wns::sim::MonteCarloResult result = wns::sim::run_monte_carlo(scenario, wns::sim::default_filters(scenario),
                                                                      runs, seed, threads, progress, transform);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  std::cout << wns::sim::summary_table(result);
  std::cout << "wall time " << elapsed << " s\n";

  std::ofstream out(args->report);
  out << wns::sim::report_json(result);
  out.close();
  if (!out) {
    std::cerr << "wns-sim: cannot write report " << args->report << '\n';
    return kOutputError;
  }
  if (!args->plot.empty()) {
    const std::string plot_error = wns::sim::plot_report(result, args->plot);
    if (!plot_error.empty()) {
      std::cerr << "wns-sim: plot " << args->plot << ": " << plot_error << '\n';
      return kOutputError;
    }
  }
  return kOk;
}
