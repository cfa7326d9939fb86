#include "wns/nav/spp.hpp"

#include "wns/nav/point_solver.hpp"

#include <algorithm>
#include <cmath>

namespace wns::nav {

// The epoch's satellites as single-frequency codes with their modelled
// delays (extra_delay_m) and one sigma, no mask and no exclusion, through
// the one point solver.
SppResult solve_spp(const GnssEpoch& epoch, const Vec3& r_guess_ecef_m, double /*clock_guess_m*/,
                    const SppOptions& options) {
  SppResult out;
  std::vector<PointSatellite> sats;
  for (const SatelliteMeasurement& m : epoch.satellites) {
    PointSatellite s;
    s.system = m.system;
    s.prn = m.prn;
    s.r_sat_ecef_m = m.r_sat_ecef_m;
    s.codes.push_back(PointCode{m.pseudorange_m, kIonoReference_hz, m.sat_clock_m, 0, 0});
    sats.push_back(s);
  }
  if (sats.size() < 4) {
    out.error = "fewer than 4 satellites";
    return out;
  }
  const PathModelFn model = [&](std::size_t i, const Geodetic&, const LookAngle&) {
    PathModel p;
    p.tropo_m = epoch.satellites[i].extra_delay_m;
    // sigma / max(sin(el), 0.1) under elevation weighting, for satellites with an elevation.
    const double el = epoch.satellites[i].elevation_rad;
    const double scale = options.elevation_weighting && el >= 0.0 ? 1.0 / std::max(std::sin(el), 0.1) : 1.0;
    p.code_sigma_m.assign(1, options.pseudorange_sigma_m * scale);
    return p;
  };
  PointSolverOptions po;
  po.max_exclusions = 0;
  po.max_iterations = options.max_iterations;
  po.convergence_m = options.convergence_m;
  po.max_gdop = 1e9;
  const PointSolution p = solve_point(sats, model, r_guess_ecef_m, po);
  if (!p.ok) {
    out.error = p.error;
    return out;
  }
  out.ok = true;
  out.r_ecef_m = p.r_ecef_m;
  out.clock_bias_m = p.clock_bias_m(0);
  out.covariance = p.covariance.topLeftCorner<4, 4>();
  out.satellites = p.satellites_used;
  double sum2 = 0.0;
  for (const PointSatelliteResult& s : p.satellites) {
    for (double v : s.residual_m) sum2 += v * v;
  }
  out.residual_rms_m = std::sqrt(sum2 / std::max(p.codes_used, 1));
  return out;
}

}  // namespace wns::nav
