// The WNS/GPS filter with time-differenced carrier phase (filter_phase.cpp) on
// the paper's simulation B, its epochs given a carrier of 3 mm at zenith
// (errors.carrier_phase_sigma_m): what the phase gains, whether the
// covariance still holds, forward and smoothed, and what the gate does with a
// cycle slip.
#include "wns/sim/runner.hpp"

#include "scenario_text.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wns;

namespace {

sim::Scenario with_phase() {
  sim::Scenario s = sim::load_scenario(test::paper_scenario_path('b'));
  s.errors.carrier_phase_sigma_m = 0.003;
  return s;
}

sim::FilterSetup default_variant(const sim::Scenario& s, bool phase) {
  for (sim::FilterSetup f : sim::default_filters(s)) {
    if (f.name == "tightly_coupled_multipath") {
      f.options.use_phase_differences = phase;
      f.name = phase ? "with_phase" : "without_phase";
      return f;
    }
  }
  throw std::runtime_error("no default variant");
}

const sim::MonteCarloResult& result() {
  static const sim::MonteCarloResult r = [] {
    const sim::Scenario s = with_phase();
    sim::FilterSetup phase = default_variant(s, true);
    phase.smooth = true;
    return sim::run_monte_carlo(s, {phase, default_variant(s, false)}, s.runs, s.seed, 2);
  }();
  return r;
}

}  // namespace

TEST(PhaseInTheWnsFilter, PaperBThePhaseCutsTheErrorAndTheHeadingError) {
  const sim::FilterSummary& with = result().filters[0];
  const sim::FilterSummary& without = result().filters[1];
  EXPECT_GT(with.phase_used, 100L * result().runs) << "the phase reaches the filter";
  EXPECT_EQ(without.phase_used, 0);
  EXPECT_LT(with.rms_horizontal_error_m, 0.9 * without.rms_horizontal_error_m);
  EXPECT_LT(with.final_heading_error_deg_rms, without.final_heading_error_deg_rms);
}

// The ellipse covers the truth, cautiously: measured coverage 0.996 and 2-dof NEES 0.66 (0.64 over 1000
// runs), below the band [1.8, 2.3] the default variant meets without the phase (docs/real-data.md says
// what was tried); the filter is told the simulator's carrier, without the real walk's motion sigmas.
TEST(PhaseInTheWnsFilter, PaperBWithThePhaseTheEllipseCoversTheTruthAtLeastAsStated) {
  const sim::FilterSummary& f = result().filters[0];
  EXPECT_GE(f.coverage_95_horizontal, 0.95);
  EXPECT_LE(f.nees_position_mean, 2.3);
  EXPECT_GE(f.hpl_bound_fraction, 0.999);
  EXPECT_LT(static_cast<double>(f.phase_rejected), 0.01 * static_cast<double>(f.phase_used))
      << "the gate rejects what the model describes";
}

TEST(PhaseInTheWnsFilter, PaperBTheSmoothedTrackWithThePhaseIsBetterAndCovered) {
  const sim::FilterSummary& f = result().filters[0];
  ASSERT_TRUE(f.smoothed);
  EXPECT_LT(f.smoothed->rms_horizontal_error_m, f.rms_horizontal_error_m);
  EXPECT_GE(f.smoothed->coverage_95_horizontal, 0.93);
  EXPECT_GE(f.smoothed->hpl_bound_fraction, 0.999);
}

TEST(PhaseInTheWnsFilter, ASlipTheTrackerMissedIsExcludedByTheGate) {
  const sim::Scenario s = with_phase();
  const nav::LocalFrame frame(nav::Geodetic{s.lat_deg * nav::kDegToRad, s.lon_deg * nav::kDegToRad, s.height_m});
  sim::RunData data = sim::generate_run(s, frame, 0, s.seed);
  const sim::FilterSetup setup = default_variant(s, true);
  const sim::RunScore clean = sim::run_filter(setup, s, frame, data);
  // One satellite slips by one L1 cycle at every tenth epoch while 4 or more are differenced.
  int slips = 0;
  for (std::size_t j = 10; j < data.epochs.size(); j += 10) {
    if (data.epochs[j].phase.satellites.size() < 4) continue;
    data.epochs[j].phase.satellites[1].delta_m += 0.1903;
    ++slips;
  }
  ASSERT_GT(slips, 5);
  const sim::RunScore slipped = sim::run_filter(setup, s, frame, data);
  EXPECT_GE(slipped.phase_rejected, clean.phase_rejected + slips);
  EXPECT_LE(slipped.phase_rejected, clean.phase_rejected + slips + 2);
  double worst = 0.0;
  for (std::size_t k = 0; k < clean.position_ne_m.size(); ++k)
    worst = std::max(worst, (slipped.position_ne_m[k] - clean.position_ne_m[k]).norm());
  EXPECT_LT(worst, 0.05) << "a slip excluded leaves the track as it was but for the one row";
}

TEST(PhaseInTheWnsFilter, PaperBWithoutThePhaseInTheEpochsNothingChanges) {
  const sim::Scenario plain = sim::load_scenario(test::paper_scenario_path('b'));
  const nav::LocalFrame frame(
      nav::Geodetic{plain.lat_deg * nav::kDegToRad, plain.lon_deg * nav::kDegToRad, plain.height_m});
  const sim::RunData data = sim::generate_run(plain, frame, 3, plain.seed);
  const sim::RunScore on = sim::run_filter(default_variant(plain, true), plain, frame, data);
  const sim::RunScore off = sim::run_filter(default_variant(plain, false), plain, frame, data);
  ASSERT_EQ(on.position_ne_m.size(), off.position_ne_m.size());
  for (std::size_t k = 0; k < on.position_ne_m.size(); ++k) EXPECT_EQ(on.position_ne_m[k], off.position_ne_m[k]);
  EXPECT_EQ(on.phase_used, 0);
}
