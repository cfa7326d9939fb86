// The covariance kernels of the two filters' updates (common/nav/src/covariance_kernels.hpp) against
// Eigen's dense products on random matrices.
#include "covariance_kernels.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <random>

namespace wns::nav {
namespace {

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = g(rng);
  }
  return m;
}

Eigen::MatrixXd random_covariance(Eigen::Index n, std::mt19937& rng) {
  const Eigen::MatrixXd a = random_matrix(n, n, rng);
  return a * a.transpose() + Eigen::MatrixXd::Identity(n, n);
}

TEST(CovarianceKernels, TimesTransposeOverTheNonzeroEntriesIsTheDenseProduct) {
  std::mt19937 rng(11);
  for (const Eigen::Index n : {9, 11, 22}) {
    const Eigen::MatrixXd p = random_covariance(n, rng);
    Eigen::MatrixXd h = random_matrix(6, n, rng);
    // Rows that touch some of the states only, as measurement rows do.
    for (Eigen::Index j = 0; j < n; j += 3) h(j % 6, j) = 0.0;
    h.col(n - 1).setZero();
    const Eigen::MatrixXd dense = p * h.transpose();
    EXPECT_LE((covariance_times_transpose(p, h) - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff())
        << "n = " << n;
  }
}

TEST(CovarianceKernels, TheLowerRankUpdateMirroredIsTheDenseUpdate) {
  std::mt19937 rng(12);
  for (const Eigen::Index m : {1, 2, 3, 5, 6, 7}) {
    const Eigen::Index n = 11;
    Eigen::MatrixXd p = random_covariance(n, rng);
    const Eigen::MatrixXd w_t = 0.1 * random_matrix(n, m, rng);
    const Eigen::MatrixXd dense = p - w_t * w_t.transpose();
    p.triangularView<Eigen::StrictlyUpper>().setConstant(1e9);  // stale: only the lower triangle is read
    subtract_lower_product(p.data(), n, w_t.data(), w_t.outerStride(), w_t.data(), w_t.outerStride(), m);
    mirror_lower(p);
    EXPECT_LE((p - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff()) << "m = " << m;
  }
}

TEST(CovarianceKernels, TheRightSolveGivesTheTransposedTriangularSolve) {
  std::mt19937 rng(13);
  const Eigen::MatrixXd s = random_covariance(5, rng);
  const Eigen::LLT<Eigen::MatrixXd> llt(s);
  const Eigen::MatrixXd pht = random_matrix(11, 5, rng);
  Eigen::MatrixXd w_t = pht;
  solve_lower_transposed_right(llt.matrixLLT(), w_t);
  const Eigen::MatrixXd expected = llt.matrixL().solve(pht.transpose()).transpose();
  EXPECT_LE((w_t - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace wns::nav
