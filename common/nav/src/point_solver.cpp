#include "wns/nav/point_solver.hpp"

#include "wns/nav/chi2.hpp"
#include "wns/nav/range_model.hpp"

#include <Eigen/Cholesky>

#include <cmath>

namespace wns::nav {

namespace {

constexpr std::size_t kPriorRow = static_cast<std::size_t>(-1);  // row_sat of q's prior rows

// The global unknowns: position increment, a clock per system, a bias per (system, non-reference band), q.
struct Layout {
  IonoVector q_sigma = IonoVector::Zero();
  std::vector<int> q_used;  // the estimated components of q
  std::string systems;
  std::string bias_systems;
  std::vector<int> bias_bands;
  std::string ref_systems;
  std::vector<int> ref_bands;

  Eigen::Index size() const { return q() + static_cast<Eigen::Index>(q_used.size()); }
  Eigen::Index q() const { return 3 + static_cast<Eigen::Index>(systems.size() + bias_bands.size()); }
  Eigen::Index clock(char s) const { return 3 + static_cast<Eigen::Index>(systems.find(s)); }
  int ref_band(char s) const { return ref_bands[ref_systems.find(s)]; }  // s has used codes
  Eigen::Index bias(char s, int band) const {
    for (std::size_t k = 0; k < bias_bands.size(); ++k) {
      if (bias_systems[k] == s && bias_bands[k] == band) return 3 + static_cast<Eigen::Index>(systems.size() + k);
    }
    return -1;
  }
};

struct SatRows {
  bool used = false;
  PathModel model;
  LookAngle look;
  Eigen::MatrixXd a;  // design, codes x unknowns
  Eigen::VectorXd y;  // P - (range - sat clock + T + k I_model)
  Eigen::VectorXd k;  // (f_ref / f_j)^2
  Eigen::VectorXd u;  // 1 for a code, 0 for an (S3) row
  Eigen::MatrixXd c;  // (S2)
  Eigen::MatrixXd l;  // chol(C)
};

struct Step {
  bool ok = false;
  std::string error;
  Layout layout;
  std::vector<SatRows> sats;
  Eigen::MatrixXd aw;  // whitened design
  Eigen::VectorXd yw;
  std::vector<std::size_t> row_sat;
  Eigen::VectorXd x;  // [dr, clocks, biases]
  Eigen::MatrixXd n_inv;
};

LookAngle look_from(const Vec3& r_sat, const Vec3& r_user, bool located, const Eigen::Matrix3d& ned) {
  LookAngle look;
  if (!located) return look;
  const Vec3 u = ned * (r_sat - r_user).normalized();  // user to satellite, NED
  look.located = true;
  look.elevation_rad = -std::asin(u.z());
  look.azimuth_rad = std::atan2(u.y(), u.x());
  return look;
}

Layout layout_of(const std::vector<PointSatellite>& sats, const std::vector<SatRows>& rows, const IonoVector& q_sigma) {
  Layout l;
  l.q_sigma = q_sigma;
  for (int m = 0; m < kMaxIonoParameters; ++m) {
    if (q_sigma(m) > 0.0) l.q_used.push_back(m);
  }
  std::vector<int> ref_ranks;
  for (std::size_t i = 0; i < sats.size(); ++i) {
    if (!rows[i].used) continue;
    const char s = sats[i].system;
    if (l.systems.find(s) == std::string::npos) l.systems.push_back(s);
    for (const PointCode& c : sats[i].codes) {
      if (c.ionosphere_only) continue;
      const std::size_t r = l.ref_systems.find(s);
      if (r == std::string::npos) {
        l.ref_systems.push_back(s);
        l.ref_bands.push_back(c.band);
        ref_ranks.push_back(c.band_rank);
      } else if (c.band_rank < ref_ranks[r]) {
        l.ref_bands[r] = c.band;
        ref_ranks[r] = c.band_rank;
      }
    }
  }
  for (std::size_t i = 0; i < sats.size(); ++i) {
    if (!rows[i].used) continue;
    for (const PointCode& c : sats[i].codes) {
      if (c.band == l.ref_band(sats[i].system) || l.bias(sats[i].system, c.band) >= 0) continue;
      l.bias_systems.push_back(sats[i].system);
      l.bias_bands.push_back(c.band);
    }
  }
  return l;
}

// The rows of one satellite at r: (S1) linearised, (S2) and its Cholesky factor.
void fill_rows(const PointSatellite& sat, const Layout& l, const Vec3& r, SatRows& rows) {
  const RangeGeometry g = range_geometry(sat.r_sat_ecef_m, r);
  const Eigen::Index n = static_cast<Eigen::Index>(sat.codes.size());
  const PathModel& m = rows.model;
  rows.a = Eigen::MatrixXd::Zero(n, l.size());
  rows.y.resize(n);
  rows.k.resize(n);
  rows.u.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const PointCode& c = sat.codes[static_cast<std::size_t>(j)];
    const Eigen::Index b = l.bias(sat.system, c.band);
    if (b >= 0) rows.a(j, b) = 1.0;
    if (c.ionosphere_only) {
      // (S3): d L / d beta = 1, d L / d q = g (S4).
      for (std::size_t q = 0; q < l.q_used.size(); ++q)
        rows.a(j, l.q() + static_cast<Eigen::Index>(q)) = m.iono_shape(l.q_used[q]);
      rows.k(j) = 1.0;
      rows.u(j) = 0.0;
      rows.y(j) = c.pseudorange_m - m.iono_ref_m;
      continue;
    }
    const double ratio = kIonoReference_hz / c.frequency_hz;
    rows.k(j) = ratio * ratio;
    rows.u(j) = 1.0;
    // d P / d r_u = e (unit line of sight, satellite to user); d P / d c_s = d P / d b = 1.
    rows.a.block(j, 0, 1, 3) = g.los_sat_to_user.transpose();
    rows.a(j, l.clock(sat.system)) = 1.0;
    // (S1) with (S4): d P / d q = k g.
    for (std::size_t q = 0; q < l.q_used.size(); ++q)
      rows.a(j, l.q() + static_cast<Eigen::Index>(q)) = rows.k(j) * m.iono_shape(l.q_used[q]);
    rows.y(j) = c.pseudorange_m - predicted_pseudorange_m(g, 0.0, c.sat_clock_m, m.tropo_m + rows.k(j) * m.iono_ref_m);
  }
  rows.c = satellite_covariance(sat, m);
  rows.l = Eigen::LLT<Eigen::MatrixXd>(rows.c).matrixL();
}

// One Gauss-Newton step from r over the active satellites.
Step step_at(const std::vector<PointSatellite>& sats, const std::vector<bool>& active, const Vec3& r,
             const PathModelFn& model, const IonoVector& q_sigma) {
  Step s;
  const bool located = r.norm() > 6.0e6;
  const Geodetic user = located ? geodetic_from_ecef(r) : Geodetic{};
  const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(user);
  s.sats.resize(sats.size());
  for (std::size_t i = 0; i < sats.size(); ++i) {
    if (!active[i]) continue;
    s.sats[i].look = look_from(sats[i].r_sat_ecef_m, r, located, ned);
    s.sats[i].model = model(i, user, s.sats[i].look);
    s.sats[i].used = s.sats[i].model.usable && s.sats[i].model.code_sigma_m.size() == sats[i].codes.size();
  }
  s.layout = layout_of(sats, s.sats, q_sigma);
  Eigen::Index n = static_cast<Eigen::Index>(s.layout.q_used.size());
  for (std::size_t i = 0; i < sats.size(); ++i)
    n += s.sats[i].used ? static_cast<Eigen::Index>(sats[i].codes.size()) : 0;
  const Eigen::Index m = s.layout.size();
  if (n < m) {
    s.error = "too few satellites (" + std::to_string(n) + " codes for " + std::to_string(m) + " unknowns)";
    return s;
  }
  s.aw.resize(n, m);
  s.yw.resize(n);
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < sats.size(); ++i) {
    SatRows& sr = s.sats[i];
    if (!sr.used) continue;
    fill_rows(sats[i], s.layout, r, sr);
    const Eigen::Index k = sr.y.size();
    s.aw.middleRows(row, k) = sr.l.triangularView<Eigen::Lower>().solve(sr.a);
    s.yw.segment(row, k) = sr.l.triangularView<Eigen::Lower>().solve(sr.y);
    for (Eigen::Index j = 0; j < k; ++j) s.row_sat.push_back(i);
    row += k;
  }
  for (std::size_t q = 0; q < s.layout.q_used.size(); ++q, ++row) {
    // q's prior: 0 = q_m + e, e ~ N(0, sigma_q,m^2).
    s.aw.row(row).setZero();
    s.aw(row, s.layout.q() + static_cast<Eigen::Index>(q)) = 1.0 / q_sigma(s.layout.q_used[q]);
    s.yw(row) = 0.0;
    s.row_sat.push_back(kPriorRow);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(s.aw.transpose() * s.aw);
  if (llt.info() != Eigen::Success) {
    s.error = "singular geometry";
    return s;
  }
  s.x = llt.solve(s.aw.transpose() * s.yw);
  s.n_inv = llt.solve(Eigen::MatrixXd::Identity(m, m));
  s.ok = s.x.allFinite();
  if (!s.ok) s.error = "singular geometry";
  return s;
}

struct Fit {
  bool ok = false;
  std::string error;
  Vec3 r = Vec3::Zero();
  Step step;  // the last step, at r minus its own increment
};

Fit iterate(const std::vector<PointSatellite>& sats, const std::vector<bool>& active, const Vec3& r0,
            const PathModelFn& model, const PointSolverOptions& o) {
  Fit f;
  Vec3 r = r0;
  for (int it = 0; it < o.max_iterations; ++it) {
    Step s = step_at(sats, active, r, model, o.iono_parameter_sigma);
    if (!s.ok) {
      f.error = s.error;
      return f;
    }
    r += s.x.head<3>();
    if (s.x.head<3>().norm() < o.convergence_m) {
      f.ok = true;
      f.r = r;
      f.step = std::move(s);
      return f;
    }
  }
  f.error = "no convergence";
  return f;
}

// The code with the largest standardised residual, -1 when none can be tested.
int worst_satellite(const Step& s, const Eigen::VectorXd& w) {
  int worst = -1;
  double worst_value = -1.0;
  for (Eigen::Index j = 0; j < w.size(); ++j) {
    if (s.row_sat[static_cast<std::size_t>(j)] == kPriorRow) continue;
    const double q = 1.0 - s.aw.row(j) * s.n_inv * s.aw.row(j).transpose();
    if (q <= 1e-9) continue;
    const double t = std::abs(w(j)) / std::sqrt(q);
    if (t > worst_value) {
      worst_value = t;
      worst = static_cast<int>(s.row_sat[static_cast<std::size_t>(j)]);
    }
  }
  return worst;
}

void fill_solution(const std::vector<PointSatellite>& sats, const std::vector<bool>& active, const Fit& f,
                   PointSolution& out) {
  const Step& s = f.step;
  const Layout& l = s.layout;
  const Eigen::Index nc = static_cast<Eigen::Index>(l.systems.size());
  out.r_ecef_m = f.r;
  out.clock_systems = l.systems;
  out.clock_bias_m = s.x.segment(3, nc);
  out.covariance = s.n_inv.topLeftCorner(3 + nc, 3 + nc);
  const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(geodetic_from_ecef(f.r));
  out.covariance_ned_m2 = ned * out.covariance.topLeftCorner<3, 3>() * ned.transpose();
  for (std::size_t k = 0; k < l.bias_bands.size(); ++k)
    out.band_biases.push_back(BandBias{l.bias_systems[k], l.bias_bands[k], s.x(3 + nc + static_cast<Eigen::Index>(k))});
  for (std::size_t q = 0; q < l.q_used.size(); ++q) {
    const Eigen::Index k = l.q() + static_cast<Eigen::Index>(q);
    out.iono_parameter(l.q_used[q]) = s.x(k);
    out.iono_parameter_sigma(l.q_used[q]) = std::sqrt(s.n_inv(k, k));
  }
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(3 + nc, 3 + nc);  // one unweighted row per satellite, for GDOP
  out.satellites.assign(sats.size(), PointSatelliteResult());
  for (std::size_t i = 0; i < sats.size(); ++i) {
    PointSatelliteResult& r = out.satellites[i];
    const SatRows& sr = s.sats[i];
    r.look = sr.look;
    r.status = !active[i] ? "excluded by FDE" : sr.used ? "used" : "below mask";
    if (!sr.used) continue;
    r.used = true;
    ++out.satellites_used;
    out.codes_used += static_cast<int>(sr.u.sum());
    // Residuals at the solution; I_i = I_model + g q + sigma_I^2 k^T C^-1 v.
    const Eigen::VectorXd v = sr.y - sr.a * s.x;
    r.tropo_m = sr.model.tropo_m;
    r.iono_ref_m = sr.model.iono_ref_m + sr.model.iono_shape.dot(out.iono_parameter) +
                   sr.model.iono_sigma_m * sr.model.iono_sigma_m * sr.k.dot(Eigen::LLT<Eigen::MatrixXd>(sr.c).solve(v));
    r.residual_m.assign(v.data(), v.data() + v.size());
    for (Eigen::Index j = 0; j < v.size(); ++j) r.sigma_m.push_back(std::sqrt(sr.c(j, j)));
    Eigen::RowVectorXd h = sr.a.row(0).head(3 + nc);
    g += h.transpose() * h;
  }
  out.gdop = std::sqrt(g.llt().solve(Eigen::MatrixXd::Identity(g.rows(), g.cols())).trace());
}

}  // namespace

Eigen::MatrixXd satellite_covariance(const PointSatellite& sat, const PathModel& m) {
  Eigen::MatrixXd c;
  satellite_covariance(sat, m, c);
  return c;
}

// (S2), with k_j = (f_ref / f_j)^2 (1 for an ionosphere-only row) and u_j = 1 (0 for one).
void satellite_covariance(const PointSatellite& sat, const PathModel& m, Eigen::MatrixXd& c) {
  const Eigen::Index n = static_cast<Eigen::Index>(sat.codes.size());
  const auto k = [&](Eigen::Index j) {
    const PointCode& code = sat.codes[static_cast<std::size_t>(j)];
    const double ratio = kIonoReference_hz / code.frequency_hz;
    return code.ionosphere_only ? 1.0 : ratio * ratio;
  };
  const auto u = [&](Eigen::Index j) { return sat.codes[static_cast<std::size_t>(j)].ionosphere_only ? 0.0 : 1.0; };
  const double iono_var = m.iono_sigma_m * m.iono_sigma_m;
  const double common_var = m.common_sigma_m * m.common_sigma_m;
  c.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) c(i, j) = iono_var * k(i) * k(j) + common_var * u(i) * u(j);
    const double sigma = m.code_sigma_m[static_cast<std::size_t>(j)];
    c(j, j) += sigma * sigma;
  }
}

LookAngle look_angle(const Vec3& r_sat, const Vec3& r_user, const Eigen::Matrix3d& ned_from_ecef) {
  return look_from(r_sat, r_user, r_user.norm() > 6.0e6, ned_from_ecef);
}

LookAngle look_angle(const Vec3& r_sat, const Vec3& r_user) {
  const bool located = r_user.norm() > 6.0e6;
  return look_from(r_sat, r_user, located,
                   LocalFrame::ned_from_ecef_rotation(located ? geodetic_from_ecef(r_user) : Geodetic{}));
}

std::string validate(const PointSolverOptions& o) {
  if (!(o.false_alarm > 0.0 && o.false_alarm < 1.0)) return "false_alarm: must be in (0, 1)";
  if (o.max_exclusions < 0) return "max_exclusions: must be >= 0";
  if (o.max_iterations < 1) return "max_iterations: must be >= 1";
  if (!(o.convergence_m > 0.0)) return "convergence_m: must be > 0";
  if (!(o.max_gdop > 0.0)) return "max_gdop: must be > 0";
  if (!(o.iono_parameter_sigma.array() >= 0.0).all()) return "iono_parameter_sigma: must be >= 0";
  return std::string();
}

PointSolution solve_point(const std::vector<PointSatellite>& sats, const PathModelFn& model, const Vec3& r_guess,
                          const PointSolverOptions& o) {
  PointSolution out;
  std::vector<bool> active(sats.size(), true);
  Fit f = iterate(sats, active, r_guess, model, o);
  if (!f.ok && r_guess.norm() > 0.0) f = iterate(sats, active, Vec3::Zero(), model, o);
  for (;;) {
    if (!f.ok) {
      out.error = f.error;
      return out;
    }
    const Eigen::VectorXd w = f.step.yw - f.step.aw * f.step.x;
    const int n = static_cast<int>(w.size());
    const int m = static_cast<int>(f.step.layout.size());
    out.chi2 = w.squaredNorm();
    out.chi2_threshold = n > m ? chi2_quantile(n - m, 1.0 - o.false_alarm) : 0.0;
    out.chi2_passed = n > m && out.chi2 <= out.chi2_threshold;
    // A failed test can only be repaired while excluding one more satellite keeps a test possible.
    if (out.chi2_passed || n - m < 2 || out.exclusions >= o.max_exclusions) break;
    const int worst = worst_satellite(f.step, w);
    if (worst < 0) break;
    active[static_cast<std::size_t>(worst)] = false;
    ++out.exclusions;
    f = iterate(sats, active, f.r, model, o);
  }
  fill_solution(sats, active, f, out);
  if (out.gdop > o.max_gdop) {
    out.error = "GDOP " + std::to_string(out.gdop) + " above the limit";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace wns::nav
