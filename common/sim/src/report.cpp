#include "wns/sim/report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace wns::sim {

namespace {
nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
/// One filter's figures: the forward filter's, or the smoothed track's.
nlohmann::ordered_json filter_json(const FilterSummary& f) {
  nlohmann::ordered_json j;
  j["max_mean_horizontal_error_m"] = f.max_mean_horizontal_error_m;
  j["rms_horizontal_error_m"] = f.rms_horizontal_error_m;
  j["p95_horizontal_error_m"] = f.p95_horizontal_error_m;
  j["final_heading_error_deg_rms"] = f.final_heading_error_deg_rms;
  j["final_gyro_bias_error_dps_rms"] = optional_number(f.final_gyro_bias_error_dps_rms);
  j["nees_mean"] = optional_number(f.nees_mean);
  j["nees_dof"] = f.nees_dof;
  j["nees_band_95"] = {f.nees_band_low, f.nees_band_high};
  j["nees_steps_in_band_fraction"] = f.nees_steps_in_band_fraction;
  j["coverage_95_horizontal"] = f.coverage_95_horizontal;
  j["nees_position_mean"] = f.nees_position_mean;
  j["hpl_bound_fraction"] = f.hpl_bound_fraction;
  j["hpl_median_m"] = f.hpl_median_m;
  j["nis_mean_per_dof"] = optional_number(f.nis_mean);
  if (f.nis_mean) j["nis_band_95"] = {f.nis_band_low, f.nis_band_high};
  j["updates"] = f.updates;
  j["measurements_used"] = f.measurements_used;
  j["measurements_rejected"] = f.measurements_rejected;
  j["epochs_without_update"] = f.epochs_without_update;
  j["per_step"] = {{"mean_horizontal_error_m", f.mean_horizontal_error_m},
                   {"mean_abs_heading_error_deg", f.mean_abs_heading_error_deg},
                   {"rms_gyro_bias_error_dps", f.rms_gyro_bias_error_dps},
                   {"run0_gyro_bias_estimate_dps", f.example_gyro_bias_estimate_dps}};
  return j;
}

}  // namespace

std::string report_json(const MonteCarloResult& r) {
  nlohmann::ordered_json root;
  root["format"] = "wns-sim-report/1";
  root["scenario"] = r.scenario;
  root["runs"] = r.runs;
  root["seed"] = r.seed;
  nlohmann::ordered_json filters = nlohmann::ordered_json::object();
  for (const FilterSummary& f : r.filters) {
    nlohmann::ordered_json j = filter_json(f);
    if (f.smoothed) j["smoothed"] = filter_json(*f.smoothed);
    filters[f.name] = j;
  }
  root["filters"] = filters;
  root["run0"] = {{"gyro_bias_true_dps", r.example_gyro_bias_true_dps}, {"visible_per_step", r.visible_per_step}};
  return root.dump(2) + "\n";
}

std::string summary_table(const MonteCarloResult& r) {
  std::string out;
  char line[320];
  std::vector<FilterSummary> rows;
  for (const FilterSummary& f : r.filters) {
    rows.push_back(f);
    if (f.smoothed) {
      rows.push_back(*f.smoothed);
      rows.back().name += " (smoothed)";
    }
  }
  int name_width = 24;
  for (const FilterSummary& f : rows) name_width = std::max(name_width, static_cast<int>(f.name.size()));
  std::snprintf(line, sizeof line, "scenario %s, %d runs, seed %llu\n", r.scenario.c_str(), r.runs,
                static_cast<unsigned long long>(r.seed));
  out += line;
  std::snprintf(line, sizeof line, "%-*s %9s %9s %9s %10s %12s %9s %9s %8s %7s %7s %7s %7s\n", name_width, "filter",
                "max_mean", "rms", "p95", "hdg_rms", "bias_rms", "NEES", "NIS/dof", "rejected", "cov95", "NEES_p",
                "HPL_ok", "HPL_med");
  out += line;
  std::snprintf(line, sizeof line, "%-*s %9s %9s %9s %10s %12s %9s %9s %8s %7s %7s %7s %7s\n", name_width, "", "m", "m",
                "m", "deg", "deg/s", "", "", "", "", "2 dof", "", "m");
  out += line;
  for (const FilterSummary& f : rows) {
    char bias[32] = "-";
    if (f.final_gyro_bias_error_dps_rms) std::snprintf(bias, sizeof bias, "%.4f", *f.final_gyro_bias_error_dps_rms);
    char nis[32] = "-";
    if (f.nis_mean) std::snprintf(nis, sizeof nis, "%.2f", *f.nis_mean);
    std::snprintf(line, sizeof line, "%-*s %9.2f %9.2f %9.2f %10.2f %12s %9.2f %9s %8ld %7.3f %7.2f %7.4f %7.2f\n",
                  name_width, f.name.c_str(), f.max_mean_horizontal_error_m, f.rms_horizontal_error_m,
                  f.p95_horizontal_error_m, f.final_heading_error_deg_rms, bias, f.nees_mean.value_or(0.0), nis,
                  f.measurements_rejected, f.coverage_95_horizontal, f.nees_position_mean, f.hpl_bound_fraction,
                  f.hpl_median_m);
    out += line;
  }
  return out;
}

}  // namespace wns::sim
