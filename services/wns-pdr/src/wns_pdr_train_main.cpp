// wns-pdr-train: fits the step-length network from walks of known length
// and reports how well it generalizes (leave-one-out).
//
//   wns-pdr-train --out WEIGHTS.json [--report REPORT.txt] [--hidden N]
//                 [--iterations N] [--decay X]
//                 [NAVIGINE.log ...] [--walk FORMAT:FILE:DISTANCE_M ...]
//
// A Navigine log carries its true mean step length in its first line; a
// --walk gives the walked distance, divided by the detected steps.
#include "run_front_end.hpp"
#include "wns/pdr/io/network_json.hpp"
#include "wns/pdr/step_length_training.hpp"
#include "wns/service/shutdown.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

int usage(const std::string& msg) {
  std::cerr << "wns-pdr-train: " << msg << "\n"
            << "usage: wns-pdr-train --out WEIGHTS.json [--report REPORT.txt] [--hidden N] [--iterations N] "
               "[--decay X] [NAVIGINE.log ...] [--walk FORMAT:FILE:DISTANCE_M ...]\n";
  return 2;
}

struct WalkSpec {
  std::string path;
  wns::pdr::io::ImuFormat format = wns::pdr::io::ImuFormat::kNavigine;
  double distance_m = -1.0;  ///< < 0: take the mean step length from the file
};

}  // namespace

int main(int argc, char** argv) {
  using namespace wns::pdr;
  std::string out_path, report_path;
  TrainingOptions options;
  std::vector<WalkSpec> specs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--out" && has_value) out_path = argv[++i];
    else if (a == "--report" && has_value) report_path = argv[++i];
    else if (a == "--hidden" && has_value) options.hidden = std::atoi(argv[++i]);
    else if (a == "--iterations" && has_value) options.iterations = std::atoi(argv[++i]);
    else if (a == "--decay" && has_value) options.weight_decay = std::atof(argv[++i]);
    else if (a == "--walk" && has_value) {
      const std::string v = argv[++i];
      const std::size_t c1 = v.find(':'), c2 = v.rfind(':');
      WalkSpec s;
      if (c1 == std::string::npos || c2 == c1 || !io::parse_format(v.substr(0, c1), s.format))
        return usage("bad --walk '" + v + "'");
      s.path = v.substr(c1 + 1, c2 - c1 - 1);
      s.distance_m = std::atof(v.c_str() + c2 + 1);
      if (!(s.distance_m > 0.0)) return usage("bad distance in --walk '" + v + "'");
      specs.push_back(s);
    } else if (!a.empty() && a[0] == '-') return usage("unknown or incomplete argument " + a);
    else specs.push_back(WalkSpec{a});
  }
  if (out_path.empty()) return usage("--out is required");
  if (specs.size() < 2) return usage("need at least two walks");
  if (options.hidden < 1 || options.hidden > 16) return usage("--hidden must be 1 to 16");

  const WeinbergModel fallback;
  std::vector<TrainingWalk> walks;
  for (const WalkSpec& s : specs) {
    io::ImuLog log;
    std::string error;
    if (!io::read_imu_file(s.path, s.format, log, error)) {
      std::cerr << "wns-pdr-train: " << error << "\n";
      return wns::service::kExitInput;
    }
    const service::RunResult r = service::run_front_end(s.path, log, FrontEndOptions{}, fallback, std::cerr);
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
      continue;
    }
    walks.push_back(w);
  }
  if (walks.size() < 2) {
    std::cerr << "wns-pdr-train: " << walks.size() << " of " << specs.size()
              << " walks have steps; training needs two\n";
    return wns::service::kExitInput;
  }

  const TrainingResult all = train_network(walks, options);
  std::string error;
  if (!io::write_network_json(out_path, all.weights, error)) {
    std::cerr << "wns-pdr-train: " << error << "\n";
    return 1;
  }
  const LeaveOneOutReport loo = leave_one_out(walks, options);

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
    const LeaveOneOutEntry& e = loo.entries[k];
    std::snprintf(buf, sizeof buf, "  %-28s %6zu %9.3f %9.3f %+7.1f%%\n", e.name.c_str(), walks[k].inputs.size(),
                  e.true_m, e.predicted_m, e.error_percent);
    rep << buf;
  }
  std::snprintf(buf, sizeof buf, "  mean absolute error %.2f %%, worst %.2f %%\n", loo.mean_abs_error_percent,
                loo.max_abs_error_percent);
  rep << buf;
  std::cout << rep.str();
  if (!report_path.empty()) {
    std::ofstream r(report_path);
    r << rep.str();
  }
  return 0;
}
