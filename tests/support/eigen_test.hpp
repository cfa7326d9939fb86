// Test helpers shared by every test: a numerical Jacobian by central
// differences and a matrix-near assertion that prints both matrices.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <functional>
#include <sstream>

namespace wns::test {

/// d f / d x at x by central differences with per-component steps h.
inline Eigen::MatrixXd numerical_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                          const Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd j(f0.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd xp = x;
    Eigen::VectorXd xm = x;
    xp(i) += h(i);
    xm(i) -= h(i);
    j.col(i) = (f(xp) - f(xm)) / (2.0 * h(i));
  }
  return j;
}

inline Eigen::MatrixXd numerical_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                          const Eigen::VectorXd& x, double h) {
  return numerical_jacobian(f, x, Eigen::VectorXd::Constant(x.size(), h));
}

/// Passes when every element of a and b differs by at most tol.
inline ::testing::AssertionResult matrix_near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x"
                                         << b.cols();
  }
  const double worst = (a - b).cwiseAbs().maxCoeff();
  if (worst <= tol) return ::testing::AssertionSuccess();
  std::ostringstream os;
  const Eigen::IOFormat fmt(6, 0, " ", "\n", "  [", "]");
  os << "max |a - b| = " << worst << " > " << tol << "\na =\n"
     << a.format(fmt) << "\nb =\n"
     << b.format(fmt) << "\na - b =\n"
     << (a - b).format(fmt);
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace wns::test

#define EXPECT_MATRIX_NEAR(a, b, tol) EXPECT_TRUE(::wns::test::matrix_near((a), (b), (tol)))
