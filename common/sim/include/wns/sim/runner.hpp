// Runs the filters of a comparison over generated runs and scores them.
#pragma once

#include "wns/nav/filter.hpp"
#include "wns/sim/generator.hpp"
#include "wns/sim/scenario.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wns::sim {

enum class Aiding {
  kNone,           ///< WNS alone
  kPseudoranges,   ///< tightly coupled
  kPositionFixes,  ///< loosely coupled: single-point fixes when 4 or more satellites are visible
};

struct FilterSetup {
  std::string name;
  Aiding aiding = Aiding::kPseudoranges;
  nav::FilterOptions options;
  /// Also score the fixed-interval smoothed track of each run (wns/nav/smoother.hpp).
  bool smooth = false;
};

/// The filter options the scenario's own error statistics imply (the paper's design).
nav::FilterOptions paper_filter_options(const Scenario& s);
/// wns_only, tightly_coupled, loosely_coupled and this project's variants.
std::vector<FilterSetup> default_filters(const Scenario& s);

/// One filter on one run.
struct RunScore {
  std::vector<nav::Vec2> position_ne_m;          ///< per step, the filter's moved distance
  std::vector<double> horizontal_error_m;        ///< per step
  std::vector<double> heading_error_rad;         ///< per step, wrapped to (-pi, pi]
  std::vector<double> gyro_bias_error_radps;     ///< per step: estimated minus true
  std::vector<double> gyro_bias_estimate_radps;  ///< per step
  std::vector<double> nees;                      ///< per step
  int nees_dof = 0;
  std::vector<double> nees_position;       ///< per step, 2 dof (dD_N, dD_E)
  std::vector<double> protection_level_m;  ///< per step, the filter's horizontal protection level
  std::vector<double> nis;                 ///< per applied epoch
  std::vector<int> nis_dof;
  int updates = 0;
  int measurements_used = 0;
  int measurements_rejected = 0;
  int epochs_without_update = 0;
  int warnings = 0;
  int phase_used = 0;  ///< carrier phase differences applied (scenario errors.carrier_phase_sigma_m)
  int phase_rejected = 0;
};

/// The forward filter's score; with setup.smooth and `smoothed`, the smoothed track's score there too.
RunScore run_filter(const FilterSetup& setup, const Scenario& s, const nav::LocalFrame& frame, const RunData& data,
                    RunScore* smoothed = nullptr);

struct FilterSummary {
  std::string name;
  double max_mean_horizontal_error_m = 0.0;
  double rms_horizontal_error_m = 0.0;
  double p95_horizontal_error_m = 0.0;
  double final_heading_error_deg_rms = 0.0;
  std::optional<double> final_gyro_bias_error_dps_rms;
  std::optional<double> nees_mean;
  int nees_dof = 0;
  double nees_band_low = 0.0;  ///< 95% two-sided band of the run-averaged NEES
  double nees_band_high = 0.0;
  double nees_steps_in_band_fraction = 0.0;
  double coverage_95_horizontal = 0.0;  ///< fraction of run-steps inside the 95% ellipse of the 2x2 covariance
  double nees_position_mean = 0.0;      ///< 2-dof position NEES over all run-steps
  double hpl_bound_fraction = 0.0;      ///< fraction of run-steps whose horizontal error is within the protection level
  double hpl_median_m = 0.0;            ///< median protection level over all run-steps
  std::optional<double> nis_mean;       ///< per degree of freedom
  double nis_band_low = 0.0;
  double nis_band_high = 0.0;
  long updates = 0;
  long measurements_used = 0;
  long measurements_rejected = 0;
  long epochs_without_update = 0;
  long phase_used = 0;
  long phase_rejected = 0;
  std::vector<double> mean_horizontal_error_m;  ///< per step, over runs
  std::vector<double> mean_abs_heading_error_deg;
  std::vector<double> rms_gyro_bias_error_dps;
  std::vector<double> example_gyro_bias_estimate_dps;  ///< run 0
  /// With FilterSetup::smooth: the same figures for the smoothed track (the update and NIS figures are the forward
  /// filter's).
  std::shared_ptr<const FilterSummary> smoothed;
};

struct MonteCarloResult {
  std::string scenario;
  int runs = 0;
  std::uint64_t seed = 0;
  std::vector<FilterSummary> filters;
  std::vector<int> visible_per_step;  ///< satellites visible at each step's epoch
  double example_gyro_bias_true_dps = 0.0;
};

using Progress = std::function<void(int done, int total)>;
/// Applied to each generated run before the filters see it (e.g. with_front_end_steps).
using RunTransform = std::function<RunData(const RunData& run, int run_index)>;

/// Runs every filter on runs 0..runs-1; runs are spread over `threads`
/// threads, and the result does not depend on their number. Per-step
/// figures cover the steps every run has (runs differ in length only when
/// a transform changes their steps).
MonteCarloResult run_monte_carlo(const Scenario& s, const std::vector<FilterSetup>& filters, int runs,
                                 std::uint64_t seed, int threads = 1, const Progress& progress = {},
                                 const RunTransform& transform = {});

}  // namespace wns::sim
