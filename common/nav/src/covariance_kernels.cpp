// The covariance kernels (covariance_kernels.hpp).
#include "covariance_kernels.hpp"

// The kernels below marked WNS_VECTOR_CLONES are built for the baseline x86-64 and for x86-64-v3 (AVX2, FMA), and the
// loader picks the one the processor runs (GCC function multi-versioning): a package built for every x86-64 uses the
// wider registers where they exist. Elsewhere they are built once.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define WNS_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define WNS_VECTOR_CLONES
#endif

namespace wns::nav {

/// P -= T B^T on the lower triangle of P (n x n, column-major, leading dimension n), for T and B (n x m,
/// leading dimensions lt and lb) whose product is symmetric, in threes of their columns (the last two or
/// one together) so that each element of P is loaded and stored once per three.
WNS_VECTOR_CLONES void subtract_lower_product(double* p, Eigen::Index n, const double* t, Eigen::Index lt,
                                              const double* b, Eigen::Index lb, Eigen::Index m) {
  for (Eigen::Index j = 0; j < n; ++j) {
    double* pj = p + j * n;
    Eigen::Index r = 0;
    for (; r + 2 < m; r += 3) {
      const double* t0 = t + r * lt;
      const double* t1 = t0 + lt;
      const double* t2 = t1 + lt;
      const double c0 = b[r * lb + j];
      const double c1 = b[(r + 1) * lb + j];
      const double c2 = b[(r + 2) * lb + j];
      for (Eigen::Index i = j; i < n; ++i) pj[i] -= c0 * t0[i] + c1 * t1[i] + c2 * t2[i];
    }
    if (m - r == 2) {
      const double* t0 = t + r * lt;
      const double* t1 = t0 + lt;
      const double c0 = b[r * lb + j];
      const double c1 = b[(r + 1) * lb + j];
      for (Eigen::Index i = j; i < n; ++i) pj[i] -= c0 * t0[i] + c1 * t1[i];
    } else if (m - r == 1) {
      const double* t0 = t + r * lt;
      const double c0 = b[r * lb + j];
      for (Eigen::Index i = j; i < n; ++i) pj[i] -= c0 * t0[i];
    }
  }
}

/// a0 += c0 P(:, j) and a1 += c1 P(:, j) for P held in its lower triangle (n x n, column-major, leading
/// dimension n): P(i, j) for i < j is row j's element i. Each element of P is loaded once for both.
WNS_VECTOR_CLONES void add_lower_column_twice(const double* __restrict p, Eigen::Index n, Eigen::Index j, double c0,
                                              double* __restrict a0, double c1, double* __restrict a1) {
  for (Eigen::Index i = 0; i < j; ++i) {
    const double v = p[i * n + j];
    a0[i] += c0 * v;
    a1[i] += c1 * v;
  }
  const double* pj = p + j * n;
  for (Eigen::Index i = j; i < n; ++i) {
    a0[i] += c0 * pj[i];
    a1[i] += c1 * pj[i];
  }
}

/// a += c P(:, j), the same with one column.
WNS_VECTOR_CLONES void add_lower_column(const double* __restrict p, Eigen::Index n, Eigen::Index j, double c,
                                        double* __restrict a) {
  for (Eigen::Index i = 0; i < j; ++i) a[i] += c * p[i * n + j];
  const double* pj = p + j * n;
  for (Eigen::Index i = j; i < n; ++i) a[i] += c * pj[i];
}

/// a <- a L^-T for a lower-triangular L (m x m) and a (n x m), column by column: W^T for W = L^-1 a^T.
void solve_lower_transposed_right(const Eigen::Ref<const Eigen::MatrixXd>& l, Eigen::Ref<Eigen::MatrixXd> a) {
  for (Eigen::Index r = 0; r < a.cols(); ++r) {
    for (Eigen::Index q = 0; q < r; ++q) a.col(r) -= l(r, q) * a.col(q);
    a.col(r) *= 1.0 / l(r, r);  // one division, not n
  }
}

Eigen::MatrixXd covariance_times_transpose(const Eigen::MatrixXd& p, const Eigen::MatrixXd& h) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(p.rows(), h.rows());
  for (Eigen::Index j = 0; j < h.cols(); ++j) {
    for (Eigen::Index r = 0; r < h.rows(); ++r) {
      if (h(r, j) != 0.0) a.col(r) += h(r, j) * p.col(j);
    }
  }
  return a;
}

}  // namespace wns::nav
