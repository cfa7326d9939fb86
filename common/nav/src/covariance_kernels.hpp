// Kernels of the two filters' Kalman updates on a symmetric covariance P (column-major, leading dimension
// n): P H^T over the nonzero entries of H, and P -= W^T W on the lower triangle, mirrored once. Plain
// loops: at a few rows and a few dozen states, a general product's set-up (packing, blocking) costs more
// than its arithmetic.
#pragma once

#include <Eigen/Core>

namespace wns::nav {

/// P -= T B^T on the lower triangle of P (n x n, leading dimension n), for T and B (n x m, leading
/// dimensions lt and lb) whose product is symmetric (T = B = W^T, or T = B M).
void subtract_lower_product(double* p, Eigen::Index n, const double* t, Eigen::Index lt, const double* b,
                            Eigen::Index lb, Eigen::Index m);

/// a0 += c0 P(:, j) and a1 += c1 P(:, j) for P held in its lower triangle: P(i, j) for i < j is row j's
/// element i. Each element of P is loaded once for both.
void add_lower_column_twice(const double* p, Eigen::Index n, Eigen::Index j, double c0, double* a0, double c1,
                            double* a1);

/// a += c P(:, j), the same with one column.
void add_lower_column(const double* p, Eigen::Index n, Eigen::Index j, double c, double* a);

/// a <- a L^-T for a lower-triangular L (m x m, read below and on its diagonal only) and a (n x m),
/// column by column: W^T for W = L^-1 a^T.
void solve_lower_transposed_right(const Eigen::Ref<const Eigen::MatrixXd>& l, Eigen::Ref<Eigen::MatrixXd> a);

/// P H^T for a full symmetric P (n x n) and H (m x n), over H's nonzero entries: a measurement row
/// touches the 9 WNS states and a few of the augmented ones.
Eigen::MatrixXd covariance_times_transpose(const Eigen::MatrixXd& p, const Eigen::MatrixXd& h);

/// The strict upper triangle of a square p set from its lower one.
inline void mirror_lower(Eigen::Ref<Eigen::MatrixXd> p) { p.triangularView<Eigen::StrictlyUpper>() = p.transpose(); }

}  // namespace wns::nav
