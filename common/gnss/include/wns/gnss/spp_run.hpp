// Single point over a whole observation file.
#pragma once

#include "wns/gnss/iono_levelling.hpp"
#include "wns/gnss/rinex_nav.hpp"
#include "wns/gnss/rinex_obs.hpp"
#include "wns/gnss/spp_fde.hpp"

#include <vector>

namespace wns::gnss {

struct SppRunOptions {
  MeasurementOptions measurements;
  SppFdeOptions solver;
  bool keep_failed_chi2 = false;  ///< keep solutions whose chi-square test fails after exclusions
  bool carrier_levelling = true;  ///< the carrier-levelled ionosphere of satellites with two bands and carrier
  LevellingOptions levelling;
};

struct EpochSolution {
  GpsTime time;
  SppFdeResult result;
};

struct SppRunSummary {
  int epochs = 0;
  int solved = 0;
  int failed = 0;                        ///< no solution (too few satellites, geometry, convergence)
  int rejected_chi2 = 0;                 ///< solved but the chi-square test still failed
  int exclusions = 0;                    ///< satellites excluded by FDE over the run
  std::vector<EpochSolution> solutions;  ///< accepted solutions only
};

SppRunSummary run_spp(const ObsFile& obs, const NavFile& nav, const SppRunOptions& options);

/// The same run fed one epoch at a time (for streamed files and live data);
/// each epoch starts from the last accepted solution.
class SppRunner {
 public:
  SppRunner(const NavFile& nav, const SppRunOptions& options, const Eigen::Vector3d& first_guess_ecef_m)
      : nav_(nav), options_(options), guess_(first_guess_ecef_m), levelling_(options.levelling) {}

  void add(const ObsEpoch& epoch);
  const SppRunSummary& summary() const { return summary_; }
  SppRunSummary take_summary() { return std::move(summary_); }

 private:
  const NavFile& nav_;
  SppRunOptions options_;
  Eigen::Vector3d guess_;
  SppRunSummary summary_;
  IonosphereLevelling levelling_;
};

}  // namespace wns::gnss
