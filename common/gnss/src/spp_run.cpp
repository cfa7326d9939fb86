#include "wns/gnss/spp_run.hpp"

namespace wns::gnss {

SppRunSummary run_spp(const ObsFile& obs, const NavFile& nav, const SppRunOptions& options) {
  SppRunSummary s;
  Eigen::Vector3d guess = obs.header.has_approx_position ? obs.header.approx_position_ecef_m : Eigen::Vector3d::Zero();
  for (const ObsEpoch& epoch : obs.epochs) {
    ++s.epochs;
    const CandidateSet cs = build_candidates(epoch, nav.ephemerides, options.measurements);
    SppFdeResult r = solve_spp_fde(cs, nav.klobuchar_gps, guess, options.solver);
    if (!r.ok) {
      ++s.failed;
      continue;
    }
    for (const SatelliteResidual& sr : r.residuals) {
      if (sr.status == "excluded by FDE") ++s.exclusions;
    }
    if (!r.chi2_passed && r.chi2_threshold > 0.0) {
      ++s.rejected_chi2;
      if (!options.keep_failed_chi2) continue;
    }
    ++s.solved;
    guess = r.r_ecef_m;
    s.solutions.push_back(EpochSolution{epoch.time, std::move(r)});
  }
  return s;
}

}  // namespace wns::gnss
