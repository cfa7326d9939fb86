// A whole observation file through one of the epoch-by-epoch runners
// (internal): SppRunner, GnssFilterRunner.
#pragma once

#include "wns/gnss/rinex_nav.hpp"
#include "wns/gnss/rinex_obs.hpp"

#include <Eigen/Core>

namespace wns::gnss {

/// Every epoch of obs in order, the runner starting from the header's
/// approximate position (the Earth's centre without one); its summary.
template <typename Runner, typename Options>
auto run_over_file(const ObsFile& obs, const NavFile& nav, const Options& options) {
  Runner runner(nav, options,
                obs.header.has_approx_position ? obs.header.approx_position_ecef_m : Eigen::Vector3d::Zero());
  for (const ObsEpoch& epoch : obs.epochs) runner.add(epoch);
  return runner.take_summary();
}

}  // namespace wns::gnss
