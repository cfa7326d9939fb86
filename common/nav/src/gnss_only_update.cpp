// The GNSS-only filter's measurement updates (gnss_only_filter.hpp (S6), (S7)): the codes' blocks on the
// pending covariance, the scalar rows, and the rates in the four dimensions they touch. Every product runs
// over the nonzero columns of H and writes into buffers the filter keeps, so that an epoch of a hundred
// rows pays the n^2 per row of the covariance and little else.
#include "wns/nav/gnss_only_filter.hpp"

#include <Eigen/Cholesky>

#include <cmath>

namespace wns::nav {

namespace {

/// a <- a L^-T for a lower-triangular L (m x m) and a (n x m), column by column: W^T for W = L^-1 a^T.
void solve_lower_transposed_right(const Eigen::Ref<const Eigen::MatrixXd>& l, Eigen::Ref<Eigen::MatrixXd> a) {
  for (Eigen::Index r = 0; r < a.cols(); ++r) {
    for (Eigen::Index q = 0; q < r; ++q) a.col(r) -= l(r, q) * a.col(q);
    a.col(r) /= l(r, r);
  }
}

}  // namespace

// P -= T B^T where T B^T is symmetric (T = B M, or T = B = W^T), on the lower triangle column by
// column, mirrored: P stays exactly symmetric.
void GnssOnlyFilter::subtract_symmetric_product(const Eigen::Ref<const Eigen::MatrixXd>& t,
                                                const Eigen::Ref<const Eigen::MatrixXd>& b) {
  const Eigen::Index n = p_.rows();
  for (Eigen::Index j = 0; j < n; ++j) p_.col(j).tail(n - j).noalias() -= t.bottomRows(n - j) * b.row(j).transpose();
  p_.triangularView<Eigen::StrictlyUpper>() = p_.transpose();
}

// (S6) P - U U' as one rank-k update.
void GnssOnlyFilter::subtract_outer(const Eigen::Ref<const Eigen::MatrixXd>& w_t) {
  subtract_symmetric_product(w_t, w_t);
}

void GnssOnlyFilter::defer(const Eigen::Ref<const Eigen::MatrixXd>& w_t) {
  const Eigen::Index n = p_.rows();
  if (u_.rows() != n || u_.cols() < kPendingColumns) u_.resize(n, kPendingColumns);
  // A pending column costs each later row n more; past about n / 2 of them the flush is the cheaper.
  const Eigen::Index cap = std::min(kPendingColumns, std::max<Eigen::Index>(4, n / 2));
  if (pending_ + w_t.cols() > cap) flush_pending();
  if (w_t.cols() > cap) {
    subtract_outer(w_t);
    return;
  }
  u_.middleCols(pending_, w_t.cols()) = w_t;
  pending_ += w_t.cols();
}

void GnssOnlyFilter::flush_pending() {
  if (pending_ == 0) return;
  subtract_outer(u_.leftCols(pending_));
  pending_ = 0;
}

// P H^T over H's nonzero columns `cols` (a satellite's codes touch a dozen of the states), on the pending
// covariance (S6): P0 H^T - U (U^T H^T), into a (n x m). Plain loops over contiguous columns: at a
// dozen columns and a few rows, a product's set-up would cost more than its arithmetic.
void GnssOnlyFilter::covariance_times_transpose(const Eigen::Ref<const Eigen::MatrixXd>& h,
                                                const std::vector<Eigen::Index>& cols, Eigen::Ref<Eigen::MatrixXd> a) {
  const Eigen::Index n = p_.rows();
  const Eigen::Index m = h.rows();
  a.setZero();
  for (const Eigen::Index j : cols) {
    const double* pj = p_.col(j).data();
    for (Eigen::Index r = 0; r < m; ++r) {
      const double c = h(r, j);
      if (c == 0.0) continue;
      double* ar = a.col(r).data();
      for (Eigen::Index i = 0; i < n; ++i) ar[i] += c * pj[i];
    }
  }
  for (Eigen::Index q = 0; q < pending_; ++q) {
    const double* uq = u_.col(q).data();
    for (Eigen::Index r = 0; r < m; ++r) {
      double c = 0.0;  // (U^T H^T)(q, r)
      for (const Eigen::Index j : cols) c += uq[j] * h(r, j);
      if (c == 0.0) continue;
      double* ar = a.col(r).data();
      for (Eigen::Index i = 0; i < n; ++i) ar[i] -= c * uq[i];
    }
  }
}

Eigen::Ref<Eigen::MatrixXd> GnssOnlyFilter::gain_buffer(Eigen::Index m) {
  if (gain_.rows() != p_.rows() || gain_.cols() < m) gain_.resize(p_.rows(), std::max<Eigen::Index>(m, 8));
  return gain_.leftCols(m);
}

// h P h' of row r of a block, on the pending covariance (S6), over the block's nonzero columns.
double GnssOnlyFilter::projected_variance(const Block& b, Eigen::Index r) const {
  double s = 0.0;
  for (const Eigen::Index i : b.cols) {
    for (const Eigen::Index j : b.cols) s += b.h(r, i) * p_(i, j) * b.h(r, j);
  }
  for (Eigen::Index q = 0; q < pending_; ++q) {
    double c = 0.0;
    for (const Eigen::Index j : b.cols) c += u_(j, q) * b.h(r, j);
    s -= c * c;
  }
  return s;
}

// A scalar row on the pending covariance (S6).
bool GnssOnlyFilter::update(const Eigen::RowVectorXd& h, const std::vector<Eigen::Index>& cols, double innovation,
                            double variance, double* predicted_variance) {
  Eigen::Ref<Eigen::MatrixXd> ph = gain_buffer(1);
  covariance_times_transpose(h, cols, ph);
  double s = variance;
  for (const Eigen::Index j : cols) s += h(j) * ph(j, 0);
  if (predicted_variance) *predicted_variance = s - variance;
  if (!(s > 0.0) || innovation * innovation / s > gate_) return false;
  x_.noalias() += ph.col(0) * (innovation / s);
  // Joseph form, P = (I - K H) P (I - K H)' + K R K', for one row with K = P H' / s:
  // P - K (P H')' - (P H') K' + s K K' = P - u u' with u = P H' / sqrt(s).
  ph /= std::sqrt(s);
  defer(ph);
  return true;
}

// The block's gate: nu^T S^-1 nu <= chi2_n(1 - alpha), S = H P H^T + C; a
// rejected block leaves the state as it was. Then the update with A = P H^T
// and S = L L^T: x += A S^-1 nu, P -= W^T W with W = L^-1 A^T (the same as
// applying the rows whitened by C one by one, in one pass over P).
bool GnssOnlyFilter::update_block(const Block& b, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& c) {
  const Eigen::Index m = innovation.size();
  Eigen::Ref<Eigen::MatrixXd> a = gain_buffer(m);
  covariance_times_transpose(b.h, b.cols, a);
  Eigen::MatrixXd s = c;
  for (const Eigen::Index j : b.cols) {
    for (Eigen::Index r = 0; r < m; ++r) {
      if (b.h(r, j) != 0.0) s.row(r) += b.h(r, j) * a.row(j);
    }
  }
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(s);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::VectorXd v = llt.matrixL().solve(innovation);
  if (v.squaredNorm() > block_gate(static_cast<int>(m))) return false;
  solve_lower_transposed_right(llt.matrixLLT(), a);  // a = W^T
  x_.noalias() += a * v;
  defer(a);
  return true;
}

// (S7) The rates, gated and applied one after another in the four dimensions they touch.
void GnssOnlyFilter::apply_rates(const std::vector<SatelliteMeasurement>& rates, bool learn_noise,
                                 GnssOnlyReport& rep) {
  if (!o_.use_doppler) return;
  flush_pending();
  absorb_drift_step(rates, rep);
  const double scale = learn_noise ? rate_noise_.scale() : 1.0;
  const Eigen::MatrixXd b = p_.middleCols<4>(kVx);
  const Eigen::Matrix4d c = b.middleRows<4>(kVx);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  bool applied = false;
  for (const SatelliteMeasurement& meas : rates) {
    if (!meas.has_doppler || bias_index(meas.system) < 0) continue;
    const RateRow row = rate_at(x_, meas);
    const Eigen::Vector4d& h = row.h;
    const double sigma = rate_sigma_mps(meas);
    const double innovation = meas.pseudorange_rate_mps - row.predicted;
    const Eigen::Vector4d ch = c * h;
    const Eigen::Vector4d g = h - m * ch;
    const double hph = ch.dot(g);
    const double s = hph + scale * sigma * sigma;
    if (s > 0.0 && innovation * innovation / s <= gate_) {
      x_.noalias() += b * (g * (innovation / s));
      m += g * g.transpose() / s;
      applied = true;
      ++rep.rates_used;
    } else {
      ++rep.rates_rejected;
    }
    if (learn_noise) rate_noise_.add(innovation, hph, sigma * sigma);
  }
  if (applied) subtract_symmetric_product(b * m, b);
}

}  // namespace wns::nav
