// The GNSS-only filter's test simulation: satellites around a site, truth
// drawn from the filter's own model, measurements with the filter's sigmas.
#pragma once

#include <wns/nav/geodesy.hpp>
#include <wns/nav/gnss_only_filter.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>
#include <vector>

namespace wns::nav::gnss_sim {

using F = GnssOnlyFilter;

inline const Geodetic kSite{35.0 * kDegToRad, 137.0 * kDegToRad, 100.0};

// A satellite 20 200 km away in the direction (azimuth, elevation) from the site.
inline SatelliteMeasurement satellite_at(double az_deg, double el_deg, int prn, char system = 'G') {
  const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(kSite);
  const double az = az_deg * kDegToRad;
  const double el = el_deg * kDegToRad;
  const Vec3 u_ned(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el));
  SatelliteMeasurement m;
  m.prn = prn;
  m.system = system;
  m.r_sat_ecef_m = ecef_from_geodetic(kSite) + 2.02e7 * (ned.transpose() * u_ned);
  m.v_sat_ecef_mps = Vec3(1200.0 * std::sin(prn), 2500.0 * std::cos(prn), 800.0);
  m.elevation_rad = el;
  m.has_doppler = true;
  return m;
}

inline std::vector<SatelliteMeasurement> six_satellites() {
  return {satellite_at(0, 75, 1),   satellite_at(60, 40, 2),  satellite_at(130, 25, 3),
          satellite_at(200, 55, 4), satellite_at(260, 15, 5), satellite_at(320, 35, 6)};
}

// A draw from N(0, c) by the symmetric square root (c may be near singular).
inline Eigen::VectorXd gaussian(const Eigen::MatrixXd& c, std::mt19937_64& rng) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(c);
  std::normal_distribution<double> n01;
  Eigen::VectorXd z(c.rows());
  for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = n01(rng);
  return es.eigenvectors() * (es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * z);
}

// Truth drawn from the filter's own model; measurements with the filter's sigmas.
struct Simulation {
  GnssOnlyOptions options;
  Eigen::VectorXd truth;
  std::mt19937_64 rng;

  GnssEpoch epoch(double t_s, const std::vector<SatelliteMeasurement>& sats) {
    std::normal_distribution<double> n01;
    GnssEpoch e;
    e.t_s = t_s;
    for (SatelliteMeasurement m : sats) {
      const double w = 1.0 / std::sin(m.elevation_rad);
      const int b = F::kFirstBias + static_cast<int>(options.systems.find(m.system));
      m.pseudorange_m = F::pseudorange_row(truth, b, m).predicted + options.pseudorange_sigma_m * w * n01(rng);
      m.pseudorange_rate_mps = F::rate_row(truth, m).predicted + options.pseudorange_rate_sigma_mps * w * n01(rng);
      e.satellites.push_back(m);
    }
    return e;
  }
};

/// The NEES of the filter's states [first, first + size) against the truth.
inline double nees(const F& f, const Eigen::VectorXd& truth, int first, int size) {
  const Eigen::VectorXd d = f.state().segment(first, size) - truth.segment(first, size);
  const Eigen::MatrixXd p = f.covariance().block(first, first, size, size);
  return d.dot(p.ldlt().solve(d));
}

/// A Monte Carlo run's start: the filter at the site (9 m^2 per axis, clock 5000 m, 3 m), and the truth
/// drawn from the filter's initial covariance about it.
inline void start_run(F& f, Simulation& sim) {
  f.start(0.0, ecef_from_geodetic(kSite), Eigen::Matrix3d::Identity() * 9.0, "G", Eigen::VectorXd::Constant(1, 5000.0),
          3.0);
  sim.truth = f.state() + gaussian(f.covariance(), sim.rng);
}

}  // namespace wns::nav::gnss_sim
