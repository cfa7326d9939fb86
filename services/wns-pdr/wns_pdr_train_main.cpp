// wns-pdr-train: fits the step-length network from walks of known length
// and reports how well it generalizes (leave-one-out).
//
//   wns-pdr-train --out WEIGHTS.json [--report REPORT.txt] [--hidden N]
//                 [--iterations N] [--decay X]
//                 [NAVIGINE.log ...] [--walk FORMAT:FILE:DISTANCE_M ...]
//                 [--config FILE] [--set train.KEY=VALUE]
//
// Each flag sets a train.* key (declare_keys); --help lists them. The walks
// are the Navigine logs in their order, then the --walk walks in theirs. A
// Navigine log carries its true mean step length in its first line; a
// --walk gives the walked distance, divided by the detected steps.
#include "run_front_end.hpp"
#include "wns/pdr/io/network_json.hpp"
#include "wns/pdr/step_length_training.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/shutdown.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

int usage_error(const std::string& msg) {
  std::cerr << "wns-pdr-train: " << msg << " (see --help)\n";
  return wns::service::kExitUsage;
}

struct WalkSpec {
  std::string path;
  wns::pdr::io::ImuFormat format = wns::pdr::io::ImuFormat::kNavigine;
  double distance_m = -1.0;  ///< < 0: take the mean step length from the file
};

/// One --walk FORMAT:FILE:DISTANCE_M; an empty message when it parses.
std::string parse_walk(const std::string& v, WalkSpec& s) {
  const std::size_t c1 = v.find(':'), c2 = v.rfind(':');
  if (c1 == std::string::npos || c2 == c1 || !wns::pdr::io::parse_format(v.substr(0, c1), s.format))
    return "must be FORMAT:FILE:DISTANCE_M with FORMAT navigine, oxford, longmont-imu or generic, got '" + v + "'";
  s.path = v.substr(c1 + 1, c2 - c1 - 1);
  const char* distance = v.c_str() + c2 + 1;
  char* end = nullptr;
  s.distance_m = std::strtod(distance, &end);
  if (end == distance || *end != '\0' || !std::isfinite(s.distance_m) || !(s.distance_m > 0.0))
    return "needs a distance in metres > 0 after the last ':', got '" + v + "'";
  return "";
}

/// The train.* keys, beside the common ones.
void declare_keys(wns::service::Config& config) {
  const wns::pdr::TrainingOptions defaults;
  wns::service::add_common_keys(config);
  config.add_string("train.out", "", "the network weights to write, wns-pdr-network/1 JSON (required)");
  config.add_string("train.report", "", "also write the training report to this file (empty: stdout only)");
  config.add_int("train.hidden", defaults.hidden, 1, 16, "", "tanh hidden units of the network");
  config.add_int("train.iterations", defaults.iterations, 1, 100000000, "", "Adam iterations");
  config.add_double("train.decay", defaults.weight_decay, 0.0, 1e6, "", "L2 weight decay");
  config.add_string("train.logs", "",
                    "Navigine logs (their first line carries the true mean step length), ';'-separated; the "
                    "words without a flag");
  config.add_string("train.walks", "",
                    "walks of known length, FORMAT:FILE:DISTANCE_M, ';'-separated; each --walk adds one",
                    [](const std::string& joined) {
                      WalkSpec s;
                      for (const std::string& w : wns::service::split_list(joined))
                        if (std::string e = parse_walk(w, s); !e.empty()) return e;
                      return std::string();
                    });
}

/// The walks of the keys, the Navigine logs first; an empty message when there are enough.
std::string walk_specs(const wns::service::Config& config, std::vector<WalkSpec>& specs) {
  for (const std::string& path : wns::service::split_list(config.get_string("train.logs"))) {
    if (path[0] == '-') return "unknown argument " + path;
    specs.push_back(WalkSpec{path});
  }
  for (const std::string& w : wns::service::split_list(config.get_string("train.walks"))) {
    WalkSpec s;
    if (std::string e = parse_walk(w, s); !e.empty()) return "--walk " + e;
    specs.push_back(s);
  }
  if (specs.size() < 2) return "need at least two walks (NAVIGINE.log or --walk)";
  return "";
}

/// One walk through the front end into walks; an exit status when it cannot be used, 0 otherwise (a walk
/// without steps is skipped and said).
int load_walk(const WalkSpec& s, const wns::pdr::StepLengthModel& fallback,
              std::vector<wns::pdr::TrainingWalk>& walks) {
  using namespace wns::pdr;
  io::ImuLog log;
  std::string error;
  if (!io::read_imu_file(s.path, s.format, log, error)) {
    std::cerr << "wns-pdr-train: " << error << "\n";
    return wns::service::kExitInput;
  }
  const wns::pdr_cli::RunResult r = wns::pdr_cli::run_front_end(s.path, log, FrontEndOptions{}, fallback, std::cerr);
  TrainingWalk w;
  w.name = s.path.substr(s.path.find_last_of('/') + 1);
  for (const StepRecord& st : r.steps) w.inputs.push_back(network_inputs(st.features));
  if (s.distance_m > 0.0) {
    w.mean_step_length_m = w.inputs.empty() ? 0.0 : s.distance_m / static_cast<double>(w.inputs.size());
  } else if (log.has_true_mean_step_length) {
    w.mean_step_length_m = log.true_mean_step_length_m;
  } else {
    std::cerr << "wns-pdr-train: " << s.path << ": no known step length (use --walk)\n";
    return wns::service::kExitInput;
  }
  if (w.inputs.empty()) {
    std::cerr << "wns-pdr-train: " << s.path << ": no steps detected, walk skipped\n";
    return 0;
  }
  walks.push_back(w);
  return 0;
}

/// The training report: the network, its fit on every walk and the leave-one-out table.
std::string report_text(const std::vector<wns::pdr::TrainingWalk>& walks, const wns::pdr::TrainingOptions& options,
                        const wns::pdr::TrainingResult& all, const wns::pdr::LeaveOneOutReport& loo) {
  std::ostringstream rep;
  char buf[256];
  std::snprintf(buf, sizeof buf, "network: 3 inputs, %d tanh hidden units, %d Adam iterations, decay %g\n",
                options.hidden, options.iterations, options.weight_decay);
  rep << buf;
  std::snprintf(buf, sizeof buf, "trained on all %zu walks: rms relative error %.2f %%\n", walks.size(),
                100.0 * all.rms_relative_error);
  rep << buf << "leave-one-out (each walk predicted by a model trained on the others):\n";
  std::snprintf(buf, sizeof buf, "  %-28s %6s %9s %9s %8s\n", "walk", "steps", "true_m", "pred_m", "error");
  rep << buf;
  for (std::size_t k = 0; k < loo.entries.size(); ++k) {
    const wns::pdr::LeaveOneOutEntry& e = loo.entries[k];
    std::snprintf(buf, sizeof buf, "  %-28s %6zu %9.3f %9.3f %+7.1f%%\n", e.name.c_str(), walks[k].inputs.size(),
                  e.true_m, e.predicted_m, e.error_percent);
    rep << buf;
  }
  std::snprintf(buf, sizeof buf, "  mean absolute error %.2f %%, worst %.2f %%\n", loo.mean_abs_error_percent,
                loo.max_abs_error_percent);
  rep << buf;
  return rep.str();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wns::pdr;
  wns::service::Config config;
  declare_keys(config);
  wns::service::CliSpec spec;
  spec.name = "wns-pdr-train";
  spec.summary =
      "Fits the step-length network from walks of known length: Navigine logs (true mean step length in their "
      "first line) and --walk FORMAT:FILE:DISTANCE_M (the walked distance divided by the detected steps); "
      "writes the weights to --out, prints the fit and a leave-one-out table (each walk predicted by a network "
      "trained on the others). Needs two walks with steps.";
  spec.flag_keys = {{"--out", "train.out"},
                    {"--report", "train.report"},
                    {"--hidden", "train.hidden"},
                    {"--iterations", "train.iterations"},
                    {"--decay", "train.decay"}};
  spec.repeated_flags = {{"--walk", "train.walks"}};
  spec.positional_key = "train.logs";
  if (const int status = wns::service::parse_command_line(argc, argv, spec, config); status >= 0) return status;
  if (config.get_string("train.out").empty()) return usage_error("--out WEIGHTS.json (train.out) is required");
  std::vector<WalkSpec> specs;
  if (const std::string e = walk_specs(config, specs); !e.empty()) return usage_error(e);
  TrainingOptions options;
  options.hidden = static_cast<int>(config.get_int("train.hidden"));
  options.iterations = static_cast<int>(config.get_int("train.iterations"));
  options.weight_decay = config.get_double("train.decay");
  const WeinbergModel fallback;
  std::vector<TrainingWalk> walks;
  for (const WalkSpec& s : specs)
    if (const int status = load_walk(s, fallback, walks); status != 0) return status;
  if (walks.size() < 2) {
    std::cerr << "wns-pdr-train: " << walks.size() << " of " << specs.size()
              << " walks have steps; training needs two\n";
    return wns::service::kExitInput;
  }
  const TrainingResult all = train_network(walks, options);
  std::string error;
  if (!io::write_network_json(config.get_string("train.out"), all.weights, error)) {
    std::cerr << "wns-pdr-train: " << error << "\n";
    return 1;
  }
  const std::string report = report_text(walks, options, all, leave_one_out(walks, options));
  std::cout << report;
  if (const std::string& report_path = config.get_string("train.report"); !report_path.empty()) {
    std::ofstream r(report_path);
    r << report;
  }
  return 0;
}
