// Time-differenced carrier phase in the GNSS-only filter.
//
// (T1) One signal tracked without a slip from the filter's previous epoch t0 to t:
//   dphi_i = [rho_i(t) - rho_i(t0)] + c [dt_u(t) - dt_u(t0)] - [c dt_sv,i(t) - c dt_sv,i(t0)]
//            + [T_i - I_i](t) - [T_i - I_i](t0) + eps_i,
// rho from range_geometry (Sagnac included), the ambiguity and the receiver's
// carrier biases constant and gone, the ionosphere an advance on the carrier.
// Linearized in the state now x and the clone x0 of the state at t0:
//   H_i = [e_i(t)^T at x's position, -e_i(t0)^T at x0's position].
// (T2) eps_i: sigma_i^2 = 2 f_i^2 (a^2 + b^2 / sin^2 el) + (s dt)^2, f_i the
// noise factor of a combination of bands (1 for one band).
// (T3) The receiver clock change c dt_u is the same in every row (one
// oscillator for every system and band) and is not taken from the clock
// states: a receiver that steps its clock may step code and carrier
// differently. With its flat prior the rows' chi-square statistic is
//   T = nu^T S^-1 nu - (1^T S^-1 nu)^2 / (1^T S^-1 1),  S = H P H^T + R,
// with m - 1 degrees of freedom, gated at chi2_m-1(1 - alpha). When it fails,
// the row whose removal lowers T most is excluded, while 3 rows remain.
// (T4) The update of the joint [x; x0] with covariance [[P, X], [X^T, P0]] by
// the rows differenced against the one of smallest variance (D = [-1 | I]):
// H_d = D H, nu_d = D nu, S_d = D S D^T. x, P, x0, P0 and X are all updated,
// so the smoother's record of this epoch (smoother.hpp, vector_joint_record)
// holds the joint that the difference left.
#include "wns/nav/chi2.hpp"
#include "wns/nav/gnss_only_filter.hpp"
#include "wns/nav/range_model.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wns::nav {

namespace {

constexpr double kSameEpoch_s = 1.0e-3;

/// (T3) The statistic of the rows `keep` with the common term eliminated.
double common_free_statistic(const Eigen::MatrixXd& s, const Eigen::VectorXd& nu, const std::vector<int>& keep) {
  const Eigen::Index k = static_cast<Eigen::Index>(keep.size());
  Eigen::MatrixXd sk(k, k);
  Eigen::VectorXd vk(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    vk(i) = nu(keep[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < k; ++j)
      sk(i, j) = s(keep[static_cast<std::size_t>(i)], keep[static_cast<std::size_t>(j)]);
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(sk);
  if (ldlt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd a = ldlt.solve(vk);
  const Eigen::VectorXd b = ldlt.solve(Eigen::VectorXd::Ones(k));
  const double one_a = a.sum();
  return vk.dot(a) - one_a * one_a / b.sum();
}

/// (T3) The rows that pass the gate together, the worst excluded one by one; empty when fewer than 3 would.
std::vector<int> consistent_rows(const Eigen::MatrixXd& s, const Eigen::VectorXd& nu, double alpha) {
  std::vector<int> keep(static_cast<std::size_t>(nu.size()));
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = static_cast<int>(i);
  while (keep.size() >= 3) {
    const int dof = static_cast<int>(keep.size()) - 1;
    if (common_free_statistic(s, nu, keep) <= chi2_quantile(dof, 1.0 - alpha)) return keep;
    if (keep.size() == 3) break;
    std::size_t worst = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < keep.size(); ++j) {
      std::vector<int> without = keep;
      without.erase(without.begin() + static_cast<std::ptrdiff_t>(j));
      const double t = common_free_statistic(s, nu, without);
      if (t < best) {
        best = t;
        worst = j;
      }
    }
    keep.erase(keep.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  return {};
}

}  // namespace

GnssOnlyFilter::Row GnssOnlyFilter::phase_difference_row(const Eigen::VectorXd& x, const Eigen::VectorXd& x0,
                                                         const PhaseDifference& d) {
  const RangeGeometry now = range_geometry(d.r_sat_ecef_m, x.segment<3>(kRx));
  const RangeGeometry before = range_geometry(d.r_sat_before_ecef_m, x0.segment<3>(kRx));
  Row r;
  r.h = Eigen::RowVectorXd::Zero(x.size() + x0.size());
  r.h.segment<3>(kRx) = now.los_sat_to_user.transpose();
  r.h.segment<3>(x.size() + kRx) = -before.los_sat_to_user.transpose();
  // (T1) without the common clock change.
  r.predicted = now.range_m - before.range_m - (d.sat_clock_m - d.sat_clock_before_m) + d.delay_change_m;
  return r;
}

double GnssOnlyFilter::phase_difference_variance(const PhaseDifference& d, double dt_s) const {
  // (T2)
  const double a2 = o_.phase_sigma_a_m * o_.phase_sigma_a_m;
  const double b2 = o_.phase_sigma_b_m * o_.phase_sigma_b_m;
  const double sin_el = d.elevation_rad > 0.0 ? std::sin(d.elevation_rad) : 1.0;
  const double rate = o_.phase_delay_rate_sigma_mps * dt_s;
  return 2.0 * d.noise_factor * d.noise_factor * (a2 + b2 / (sin_el * sin_el)) + rate * rate;
}

void GnssOnlyFilter::apply_phase_differences(const PhaseDifferences& phase, double dt_s, GnssOnlyReport& rep) {
  const int given = static_cast<int>(phase.satellites.size());
  if (!o_.use_phase_differences || given == 0) return;
  if (std::abs(phase.t_before_s - before_t_s_) > kSameEpoch_s || given < 3) {
    rep.phase_skipped += given;
    return;
  }
  const Eigen::Index n = x_.size();
  const Eigen::Index n0 = before_x_.size();
  const Eigen::Index m = given;
  Eigen::MatrixXd h(m, n + n0);
  Eigen::VectorXd nu(m);
  Eigen::VectorXd r(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const PhaseDifference& d = phase.satellites[static_cast<std::size_t>(i)];
    const Row row = phase_difference_row(x_, before_x_, d);
    h.row(i) = row.h;
    nu(i) = d.delta_m - row.predicted;
    r(i) = phase_difference_variance(d, dt_s);
  }
  Eigen::MatrixXd pj(n + n0, n + n0);
  pj << p_, cross_, cross_.transpose(), before_p_;
  const Eigen::MatrixXd ph = h * pj;  // m x (n + n0)
  Eigen::MatrixXd s = ph * h.transpose();
  s.diagonal() += r;
  const std::vector<int> keep = consistent_rows(s, nu, o_.gate_alpha);
  if (keep.empty()) {
    rep.phase_rejected += given;
    return;
  }
  rep.phase_rejected += given - static_cast<int>(keep.size());
  rep.phase_used += static_cast<int>(keep.size());
  // (T4) differenced against the kept row of smallest variance.
  const int ref = *std::min_element(keep.begin(), keep.end(), [&](int a, int b) { return r(a) < r(b); });
  const Eigen::Index k = static_cast<Eigen::Index>(keep.size()) - 1;
  Eigen::MatrixXd phd(k, n + n0);  // D H P
  Eigen::VectorXd nud(k);
  Eigen::MatrixXd sd(k, k);
  std::vector<int> rows;
  for (int i : keep) {
    if (i != ref) rows.push_back(i);
  }
  for (Eigen::Index a = 0; a < k; ++a) {
    const int i = rows[static_cast<std::size_t>(a)];
    phd.row(a) = ph.row(i) - ph.row(ref);
    nud(a) = nu(i) - nu(ref);
    for (Eigen::Index b = 0; b < k; ++b) {
      const int j = rows[static_cast<std::size_t>(b)];
      sd(a, b) = s(i, j) - s(i, ref) - s(ref, j) + s(ref, ref);
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(sd);
  if (llt.info() != Eigen::Success) {
    rep.phase_used -= static_cast<int>(keep.size());
    rep.phase_rejected += static_cast<int>(keep.size());
    return;
  }
  // K = P H_d^T S_d^-1; y += K nu_d; P -= (H_d P)^T S_d^-1 (H_d P).
  const Eigen::MatrixXd kt = llt.solve(phd);  // S_d^-1 H_d P = K^T
  Eigen::VectorXd y(n + n0);
  y << x_, before_x_;
  y.noalias() += kt.transpose() * nud;
  pj.noalias() -= phd.transpose() * kt;
  pj = (0.5 * (pj + pj.transpose())).eval();
  x_ = y.head(n);
  before_x_ = y.tail(n0);
  p_ = pj.topLeftCorner(n, n);
  cross_ = pj.topRightCorner(n, n0);
  before_p_ = pj.bottomRightCorner(n0, n0);
}

}  // namespace wns::nav
