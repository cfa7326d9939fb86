// The GNSS-only filter's measurement updates (gnss_only_filter.hpp (S6), (S7)): the codes' blocks on the
// covariance's lower triangle, the scalar rows, and the rates in the four dimensions they touch. Every product runs
// over the nonzero columns of H and writes into buffers the filter keeps, so that an epoch of a hundred
// rows pays the n^2 per row of the covariance and little else.
#include "wns/nav/gnss_only_filter.hpp"

#include "covariance_kernels.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace wns::nav {

// P -= T B^T where T B^T is symmetric (T = B M, or T = B = W^T), on the lower triangle; mirrored once,
// at the end of the epoch, P is exactly symmetric.
void GnssOnlyFilter::subtract_symmetric_product(const Eigen::Ref<const Eigen::MatrixXd>& t,
                                                const Eigen::Ref<const Eigen::MatrixXd>& b) {
  subtract_lower_product(p_.data(), p_.rows(), t.data(), t.outerStride(), b.data(), b.outerStride(), t.cols());
  upper_stale_ = true;
}

// (S6) P -= W^T W on the lower triangle only; the upper triangle is stale until mirror_lower().
void GnssOnlyFilter::subtract_lower(const Eigen::Ref<const Eigen::MatrixXd>& w_t) {
  subtract_symmetric_product(w_t, w_t);
}

void GnssOnlyFilter::mirror_lower() {
  if (!upper_stale_) return;
  wns::nav::mirror_lower(p_);
  upper_stale_ = false;
}

// P H^T over H's nonzero columns `cols` (a satellite's codes touch a dozen of the states), from the lower
// triangle of P (S6): P(i, j) for i < j is P(j, i). Plain loops: at a dozen columns and a few rows, a
// product's set-up would cost more than its arithmetic.
void GnssOnlyFilter::covariance_times_transpose(const Eigen::Ref<const Eigen::MatrixXd>& h,
                                                const std::vector<Eigen::Index>& cols, Eigen::Ref<Eigen::MatrixXd> a) {
  a.setZero();
  for (const Eigen::Index j : cols) {
    Eigen::Index pending = -1;  // a row with h(r, j) != 0 waiting for a second one
    for (Eigen::Index r = 0; r < h.rows(); ++r) {
      if (h(r, j) == 0.0) continue;
      if (pending < 0) {
        pending = r;
        continue;
      }
      add_lower_column_twice(p_.data(), p_.rows(), j, h(pending, j), a.col(pending).data(), h(r, j), a.col(r).data());
      pending = -1;
    }
    if (pending >= 0) add_lower_column(p_.data(), p_.rows(), j, h(pending, j), a.col(pending).data());
  }
}

Eigen::Ref<Eigen::MatrixXd> GnssOnlyFilter::gain_buffer(Eigen::Index m) {
  if (gain_.rows() != p_.rows() || gain_.cols() < m) gain_.resize(p_.rows(), std::max<Eigen::Index>(m, 8));
  return gain_.leftCols(m);
}

// h P h' of row r of a block, over the block's nonzero columns.
double GnssOnlyFilter::projected_variance(const Block& b, Eigen::Index r) const {
  // h P h' = sum_i h_i^2 P_ii + 2 sum_{i > j} h_i P_ij h_j, from the lower triangle (cols ascend).
  double diagonal = 0.0;
  double below = 0.0;
  for (std::size_t a = 0; a < b.cols.size(); ++a) {
    const Eigen::Index i = b.cols[a];
    const double hi = b.h(r, i);
    if (hi == 0.0) continue;
    diagonal += hi * hi * p_(i, i);
    double row = 0.0;
    for (std::size_t q = 0; q < a; ++q) row += p_(i, b.cols[q]) * b.h(r, b.cols[q]);
    below += hi * row;
  }
  return diagonal + 2.0 * below;
}

// A scalar row on the covariance's lower triangle (S6).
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
  subtract_lower(ph);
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
  // S = H A + C over H's nonzero columns (the filter's buffer: no allocation once it has had the size).
  block_s_ = c;
  for (Eigen::Index q = 0; q < m; ++q) {
    const double* aq = a.col(q).data();
    for (Eigen::Index r = 0; r < m; ++r) {
      double sum = 0.0;
      for (const Eigen::Index j : b.cols) sum += b.h(r, j) * aq[j];
      block_s_(r, q) += sum;
    }
  }
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(block_s_);
  if (llt.info() != Eigen::Success) return false;
  block_v_ = innovation;
  llt.matrixL().solveInPlace(block_v_);
  const Eigen::VectorXd& v = block_v_;
  if (v.squaredNorm() > block_gate(static_cast<int>(m))) return false;
  solve_lower_transposed_right(llt.matrixLLT(), a);  // a = W^T
  x_.noalias() += a * v;
  subtract_lower(a);
  return true;
}

// (S7) The rates, gated and applied one after another in the four dimensions they touch.
void GnssOnlyFilter::apply_rates(const std::vector<SatelliteMeasurement>& rates, bool learn_noise,
                                 GnssOnlyReport& rep) {
  if (!o_.use_doppler) return;
  absorb_drift_step(rates, rep);
  const double scale = learn_noise ? rate_noise_.scale() : 1.0;
  // B = P(:, S) from the lower triangle (S6): the upper one is stale after the code blocks.
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(p_.rows(), 4);
  for (Eigen::Index c = 0; c < 4; ++c) add_lower_column(p_.data(), p_.rows(), kVx + c, 1.0, b.col(c).data());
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
