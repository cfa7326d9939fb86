#include "wns/gnss/spp_fde.hpp"

#include <wns/nav/chi2.hpp>
#include <wns/nav/geodesy.hpp>
#include <wns/nav/range_model.hpp>

#include <Eigen/Cholesky>

#include <cmath>

namespace wns::gnss {

namespace {

constexpr double kL1_hz = 1575.42e6;

struct Row {
  bool used = false;
  Eigen::Vector3d los = Eigen::Vector3d::Zero();
  double v_m = 0.0;
  double var_m2 = 0.0;
  SatelliteResidual info;
};

struct Lsq {
  bool ok = false;
  std::string error;
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  std::string systems;
  Eigen::VectorXd clocks;
  Eigen::MatrixXd h;       // used rows only
  Eigen::VectorXd v;
  Eigen::VectorXd var;
  std::vector<int> used_index;  // candidate index of each used row
  Eigen::MatrixXd cov;
  std::vector<Row> rows;
};

// Residual of every active candidate at position r with the clocks of `clocks`.
std::vector<Row> linearise(const CandidateSet& cs, const std::vector<bool>& active, const Eigen::Vector3d& r,
                           const std::string& systems, const Eigen::VectorXd& clocks,
                           const KlobucharParameters& klob, const SppFdeOptions& o) {
  std::vector<Row> rows(cs.satellites.size());
  const bool located = r.norm() > 6.0e6;  // corrections and mask need a position near the Earth's surface
  const wns::nav::Geodetic user = located ? wns::nav::geodetic_from_ecef(r) : wns::nav::Geodetic{};
  const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(user);
  for (std::size_t i = 0; i < cs.satellites.size(); ++i) {
    const Candidate& c = cs.satellites[i];
    Row& row = rows[i];
    row.info.system = c.system;
    row.info.prn = c.prn;
    if (!active[i]) {
      row.info.status = "excluded by FDE";
      continue;
    }
    const wns::nav::RangeGeometry g = wns::nav::range_geometry(c.state.r_ecef_m, r);
    double el = 3.14159265358979323846 / 2.0;
    double az = 0.0;
    if (located) {
      const Eigen::Vector3d u_ned = ned * (-g.los_sat_to_user);  // user to satellite
      el = std::asin(u_ned.z() * -1.0);
      az = std::atan2(u_ned.y(), u_ned.x());
      if (el < o.elevation_mask_rad) {
        row.info.elevation_rad = el;
        row.info.azimuth_rad = az;
        row.info.status = "below mask";
        continue;
      }
    }
    double iono = 0.0;
    double tropo = 0.0;
    double mapping = 1.0;
    if (located && o.ionosphere && klob.valid) {
      const double scale = (kL1_hz / c.frequency_hz) * (kL1_hz / c.frequency_hz);
      iono = scale * klobuchar_delay_m(klob, user, az, el, cs.time.tow_s);
    }
    if (located && o.troposphere) {
      tropo = troposphere_delay_m(user, el);
      mapping = tropo_mapping(el);
    }
    const std::size_t k = systems.find(c.system);
    const double clock = k == std::string::npos ? 0.0 : clocks(static_cast<Eigen::Index>(k));
    row.used = true;
    row.los = g.los_sat_to_user;
    row.v_m = c.pseudorange_m - wns::nav::predicted_pseudorange_m(g, clock, c.sat_clock_m, iono + tropo);
    row.var_m2 = located ? pseudorange_variance_m2(o.weights, c.system, el, c.cn0_dbhz, c.ephemeris->accuracy_m, iono,
                                                   mapping)
                         : 100.0;
    row.info.elevation_rad = el;
    row.info.azimuth_rad = az;
    row.info.iono_m = iono;
    row.info.tropo_m = tropo;
    row.info.sigma_m = std::sqrt(row.var_m2);
    row.info.status = "used";
  }
  return rows;
}

Lsq least_squares(const CandidateSet& cs, const std::vector<bool>& active, const Eigen::Vector3d& r0,
                  const KlobucharParameters& klob, const SppFdeOptions& o) {
  Lsq out;
  Eigen::Vector3d r = r0;
  std::string systems;
  Eigen::VectorXd clocks;
  for (int it = 0; it < o.max_iterations; ++it) {
    std::vector<Row> rows = linearise(cs, active, r, systems, clocks, klob, o);
    // Clock parameters: the systems of the used rows, keeping the estimates of those already there.
    std::string now;
    for (const Row& row : rows) {
      if (row.used && now.find(row.info.system) == std::string::npos) now.push_back(row.info.system);
    }
    if (now != systems) {
      Eigen::VectorXd c = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(now.size()));
      for (std::size_t k = 0; k < now.size(); ++k) {
        const std::size_t old = systems.find(now[k]);
        if (old != std::string::npos) c(static_cast<Eigen::Index>(k)) = clocks(static_cast<Eigen::Index>(old));
      }
      systems = now;
      clocks = c;
      rows = linearise(cs, active, r, systems, clocks, klob, o);
    }
    const int m = 3 + static_cast<int>(systems.size());
    std::vector<int> idx;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].used) idx.push_back(static_cast<int>(i));
    }
    const int n = static_cast<int>(idx.size());
    if (n < m) {
      out.error = "too few satellites (" + std::to_string(n) + " for " + std::to_string(m) + " unknowns)";
      return out;
    }
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, m);
    Eigen::VectorXd v(n);
    Eigen::VectorXd var(n);
    for (int j = 0; j < n; ++j) {
      const Row& row = rows[static_cast<std::size_t>(idx[static_cast<std::size_t>(j)])];
      // d rho / d r_u = e (line of sight satellite to user); d rho / d clock = 1.
      h.block<1, 3>(j, 0) = row.los.transpose();
      h(j, 3 + static_cast<Eigen::Index>(systems.find(row.info.system))) = 1.0;
      v(j) = row.v_m;
      var(j) = row.var_m2;
    }
    const Eigen::VectorXd w = var.cwiseInverse();
    const Eigen::MatrixXd normal = h.transpose() * w.asDiagonal() * h;
    const Eigen::LLT<Eigen::MatrixXd> llt(normal);
    if (llt.info() != Eigen::Success) {
      out.error = "singular geometry";
      return out;
    }
    const Eigen::VectorXd dx = llt.solve(h.transpose() * w.asDiagonal() * v);
    r += dx.head<3>();
    clocks += dx.tail(m - 3);
    if (dx.norm() < o.convergence_m) {
      // Residuals at the solution.
      rows = linearise(cs, active, r, systems, clocks, klob, o);
      for (int j = 0; j < n; ++j) {
        const Row& row = rows[static_cast<std::size_t>(idx[static_cast<std::size_t>(j)])];
        if (!row.used) {
          out.error = "satellite set changed at convergence";
          return out;
        }
        v(j) = row.v_m;
      }
      out.ok = true;
      out.r = r;
      out.systems = systems;
      out.clocks = clocks;
      out.h = h;
      out.v = v;
      out.var = var;
      out.used_index = idx;
      out.cov = llt.solve(Eigen::MatrixXd::Identity(m, m));
      out.rows = rows;
      return out;
    }
  }
  out.error = "no convergence";
  return out;
}

}  // namespace

double chi2_quantile(int dof, double p) {
  if (dof == 1) return std::pow(wns::nav::normal_quantile(0.5 + p / 2.0), 2.0);
  if (dof == 2) return -2.0 * std::log(1.0 - p);
  const double k = static_cast<double>(dof);
  const double z = wns::nav::normal_quantile(p);
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

SppFdeResult solve_spp_fde(const CandidateSet& cs, const KlobucharParameters& klob, const Eigen::Vector3d& r_guess,
                           const SppFdeOptions& o) {
  SppFdeResult out;
  std::vector<bool> active(cs.satellites.size(), true);
  Lsq lsq = least_squares(cs, active, r_guess, klob, o);
  if (!lsq.ok && r_guess.norm() > 0.0) lsq = least_squares(cs, active, Eigen::Vector3d::Zero(), klob, o);
  for (int excluded = 0;; ++excluded) {
    if (!lsq.ok) {
      out.error = lsq.error;
      return out;
    }
    const int n = static_cast<int>(lsq.v.size());
    const int m = static_cast<int>(lsq.h.cols());
    const Eigen::VectorXd w = lsq.var.cwiseInverse();
    out.chi2 = lsq.v.dot(w.asDiagonal() * lsq.v);
    out.chi2_threshold = n > m ? chi2_quantile(n - m, 1.0 - o.false_alarm) : 0.0;
    out.chi2_passed = n > m && out.chi2 <= out.chi2_threshold;
    // A failed test can only be repaired while excluding one more satellite keeps a test possible.
    if (out.chi2_passed || n - m < 2 || excluded >= o.max_exclusions) break;
    // Standardised residuals: v_i / sqrt(Q_vv,ii), Q_vv = R - H (H^T W H)^-1 H^T.
    const Eigen::MatrixXd qvv = Eigen::MatrixXd(lsq.var.asDiagonal()) - lsq.h * lsq.cov * lsq.h.transpose();
    int worst = -1;
    double worst_value = -1.0;
    for (int j = 0; j < n; ++j) {
      const double q = qvv(j, j);
      if (q <= 0.0) continue;
      const double s = std::abs(lsq.v(j)) / std::sqrt(q);
      if (s > worst_value) {
        worst_value = s;
        worst = j;
      }
    }
    if (worst < 0) break;
    active[static_cast<std::size_t>(lsq.used_index[static_cast<std::size_t>(worst)])] = false;
    lsq = least_squares(cs, active, lsq.r, klob, o);
  }
  out.r_ecef_m = lsq.r;
  out.clock_systems = lsq.systems;
  out.clock_bias_m = lsq.clocks;
  out.covariance = lsq.cov;
  out.satellites_used = static_cast<int>(lsq.v.size());
  {
    // GDOP from the unweighted geometry: sqrt(trace((H^T H)^-1)).
    const Eigen::MatrixXd g = lsq.h.transpose() * lsq.h;
    out.gdop = std::sqrt(g.llt().solve(Eigen::MatrixXd::Identity(g.rows(), g.cols())).trace());
  }
  const wns::nav::Geodetic user = wns::nav::geodetic_from_ecef(lsq.r);
  const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(user);
  out.covariance_ned_m2 = ned * lsq.cov.topLeftCorner<3, 3>() * ned.transpose();
  out.epoch.t_s = cs.time.tow_s;
  for (std::size_t i = 0; i < lsq.rows.size(); ++i) {
    const Row& row = lsq.rows[i];
    out.residuals.push_back(row.info);
    if (!row.used) continue;
    const Candidate& c = cs.satellites[i];
    out.residuals.back().residual_m = row.v_m;
    wns::nav::SatelliteMeasurement s;
    s.prn = c.prn;
    s.system = c.system;
    s.pseudorange_m = c.pseudorange_m;
    s.has_doppler = c.has_doppler;
    s.pseudorange_rate_mps = -299792458.0 / c.frequency_hz * c.doppler_hz;
    s.cn0_dbhz = c.cn0_dbhz;
    s.r_sat_ecef_m = c.state.r_ecef_m;
    s.v_sat_ecef_mps = c.state.v_ecef_mps;
    s.sat_clock_m = c.sat_clock_m;
    s.elevation_rad = row.info.elevation_rad;
    s.extra_delay_m = row.info.iono_m + row.info.tropo_m;
    out.epoch.satellites.push_back(s);
  }
  if (out.gdop > o.max_gdop) {
    out.error = "GDOP " + std::to_string(out.gdop) + " above the limit";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace wns::gnss
