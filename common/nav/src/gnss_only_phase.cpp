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
// H_d = D H, nu_d = D nu, S_d = D S D^T. x, P and x0 are updated, and, when
// the filter records for its smoother, X and P0 too, so that the epoch's
// record (smoother.hpp, vector_joint_record) holds the joint the difference
// left. H touches the two positions only, so the joint is never formed, and
// the update's outer products have rank 6 (the two positions' columns)
// however many rows there are.
#include "phase_gate.hpp"
#include "wns/nav/gnss_only_filter.hpp"
#include "wns/nav/range_model.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wns::nav {

namespace {

constexpr double kSameEpoch_s = 1.0e-3;

}  // namespace

GnssOnlyFilter::PhaseRow GnssOnlyFilter::phase_difference_at(const Eigen::VectorXd& x, const Eigen::VectorXd& x0,
                                                             const PhaseDifference& d) {
  const RangeGeometry now = range_geometry(d.r_sat_ecef_m, x.segment<3>(kRx));
  const RangeGeometry before = range_geometry(d.r_sat_before_ecef_m, x0.segment<3>(kRx));
  PhaseRow r;
  r.h_now = now.los_sat_to_user.transpose();
  r.h_before = -before.los_sat_to_user.transpose();
  // (T1) without the common clock change.
  r.predicted = now.range_m - before.range_m - (d.sat_clock_m - d.sat_clock_before_m) + d.delay_change_m;
  return r;
}

GnssOnlyFilter::Row GnssOnlyFilter::phase_difference_row(const Eigen::VectorXd& x, const Eigen::VectorXd& x0,
                                                         const PhaseDifference& d) {
  const PhaseRow at = phase_difference_at(x, x0, d);
  Row r;
  r.h = Eigen::RowVectorXd::Zero(x.size() + x0.size());
  r.h.segment<3>(kRx) = at.h_now;
  r.h.segment<3>(x.size() + kRx) = at.h_before;
  r.predicted = at.predicted;
  return r;
}

void GnssOnlyFilter::apply_phase_differences(const PhaseDifferences& phase, double dt_s, GnssOnlyReport& rep) {
  const int given = static_cast<int>(phase.satellites.size());
  if (!o_.use_phase_differences || given == 0) return;
  if (std::abs(phase.t_before_s - before_t_s_) > kSameEpoch_s || given < 3) {
    rep.phase_skipped += given;
    return;
  }
  const Eigen::Index m = given;
  // The rows touch the two positions only: H = [G_now at x's position, G_before at x0's].
  Eigen::MatrixXd g_now(m, 3);
  Eigen::MatrixXd g_before(m, 3);
  Eigen::VectorXd nu(m);
  Eigen::VectorXd r(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const PhaseDifference& d = phase.satellites[static_cast<std::size_t>(i)];
    const PhaseRow row = phase_difference_at(x_, before_x_, d);
    g_now.row(i) = row.h_now;
    g_before.row(i) = row.h_before;
    nu(i) = d.delta_m - row.predicted;
    r(i) = phase_difference_variance(d, dt_s, o_.phase_sigma_a_m, o_.phase_sigma_b_m, o_.phase_delay_rate_sigma_mps);
  }
  // The joint's covariance with the rows through the positions' columns: A = cov(x, H y) = F G^T (n x m)
  // and B = cov(x0, H y) = E G^T (n0 x m), with G = [G_now | G_before] (m x 6),
  // F = [P(:, r) X(:, r0)] and E = [X(r, :)^T P0(:, r0)].
  Eigen::MatrixXd f(x_.size(), 6);
  f << p_.middleCols<3>(kRx), cross_.middleCols<3>(kRx);
  Eigen::MatrixXd e(before_x_.size(), 6);
  e << cross_.middleRows<3>(kRx).transpose(), before_p_.middleCols<3>(kRx);
  Eigen::MatrixXd g(6, m);  // G^T
  g << g_now.transpose(), g_before.transpose();
  const Eigen::MatrixXd a = f * g;
  Eigen::MatrixXd s = g_now * a.middleRows<3>(kRx) + g_before * (e.middleRows<3>(kRx) * g);
  s.diagonal() += r;
  const std::vector<int> keep = consistent_rows(s, nu, o_.gate_alpha);
  if (keep.empty()) {
    rep.phase_rejected += given;
    return;
  }
  // (T4) differenced against the kept row of smallest variance: G^T D^T, D nu and D S D^T.
  const DifferencedRows d = difference_rows(s, nu, r, keep);
  const Eigen::MatrixXd gd = differenced_columns(g, d);
  const Eigen::LLT<Eigen::MatrixXd> llt(d.s);
  if (llt.info() != Eigen::Success) {
    rep.phase_rejected += given;
    return;
  }
  rep.phase_rejected += given - static_cast<int>(keep.size());
  rep.phase_used += static_cast<int>(keep.size());
  // x += F G_d S_d^-1 nu_d, x0 += E G_d S_d^-1 nu_d. With Z = L^-1 G_d^T and N = Z^T Z (6 x 6) the
  // update's outer products, W^T W = F N F^T for W = L^-1 (F G_d)^T, have rank 6 whatever the rows:
  // P -= F N F^T, X -= F N E^T, P0 -= E N E^T (the last two only for the smoother's record).
  const Eigen::VectorXd k_nu = gd * llt.solve(d.nu);
  x_.noalias() += f * k_nu;
  before_x_.noalias() += e * k_nu;
  const Eigen::MatrixXd z = llt.matrixL().solve(gd.transpose());
  const Eigen::Matrix<double, 6, 6> n6 = z.transpose() * z;
  subtract_symmetric_product(f * n6, f);
  if (!records_) return;
  const Eigen::MatrixXd en = e * n6;
  cross_.noalias() -= f * en.transpose();
  before_p_.noalias() -= en * e.transpose();
  before_p_ = (0.5 * (before_p_ + before_p_.transpose())).eval();
}

}  // namespace wns::nav
