#include "wns/gnss/spp_run.hpp"

#include "run_over_file.hpp"

namespace wns::gnss {

void SppRunner::add(const ObsEpoch& epoch) {
  SppRunSummary& s = summary_;
  ++s.epochs;
  CandidateSet cs = build_candidates(epoch, nav_.ephemerides, options_.measurements);
  if (options_.carrier_levelling) levelling_.apply(cs);
  SppFdeResult r = solve_spp_fde(cs, nav_.klobuchar_gps, guess_, options_.solver);
  if (!r.ok) {
    ++s.failed;
    return;
  }
  for (const SatelliteResidual& sr : r.residuals) {
    if (sr.status == "excluded by FDE") ++s.exclusions;
  }
  if (!r.chi2_passed && r.chi2_threshold > 0.0) {
    ++s.rejected_chi2;
    if (!options_.keep_failed_chi2) return;
  }
  ++s.solved;
  guess_ = r.r_ecef_m;
  s.solutions.push_back(EpochSolution{epoch.time, std::move(r)});
}

SppRunSummary run_spp(const ObsFile& obs, const NavFile& nav, const SppRunOptions& options) {
  return run_over_file<SppRunner>(obs, nav, options);
}

}  // namespace wns::gnss
