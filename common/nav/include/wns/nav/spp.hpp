// Single-point positioning on an epoch of modelled pseudoranges (the
// loosely coupled baseline and the fusion's first fix, 4 or more
// satellites): the epoch through the one point solver (point_solver.hpp),
// each satellite one code with its extra_delay_m and one sigma, a clock per
// system (clock_bias_m is the first system's), no mask and no exclusion.
#pragma once

#include "wns/nav/state_index.hpp"
#include "wns/nav/types.hpp"

#include <string>

namespace wns::nav {

struct SppOptions {
  double pseudorange_sigma_m = 1.5;
  int max_iterations = 10;
  double convergence_m = 1e-4;
  /// sigma / max(sin(el), 0.1) for satellites with an elevation, as the
  /// filter weighs them with FilterOptions::elevation_weighting.
  bool elevation_weighting = false;
};

struct SppResult {
  bool ok = false;
  Vec3 r_ecef_m = Vec3::Zero();
  double clock_bias_m = 0.0;
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();  ///< of [x, y, z, first clock bias], m^2
  int satellites = 0;
  double residual_rms_m = 0.0;
  std::string error;  ///< why ok is false
};

/// Solves from the initial position guess (the clocks enter linearly and need no guess); needs 4 or more satellites.
SppResult solve_spp(const GnssEpoch& epoch, const Vec3& r_guess_ecef_m, double clock_guess_m,
                    const SppOptions& options);

}  // namespace wns::nav
