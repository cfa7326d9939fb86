#include "phase_gate.hpp"

#include "wns/nav/chi2.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wns::nav {

double phase_difference_variance(const PhaseDifference& d, double dt_s, double a_m, double b_m, double rate_mps) {
  const double sin_el = d.elevation_rad > 0.0 ? std::sin(d.elevation_rad) : 1.0;
  const double rate = rate_mps * dt_s;
  return 2.0 * d.noise_factor * d.noise_factor * (a_m * a_m + b_m * b_m / (sin_el * sin_el)) + rate * rate;
}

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

DifferencedRows difference_rows(const Eigen::MatrixXd& s, const Eigen::VectorXd& nu, const Eigen::VectorXd& r,
                                const std::vector<int>& keep) {
  DifferencedRows d;
  d.ref = *std::min_element(keep.begin(), keep.end(), [&](int i, int j) { return r(i) < r(j); });
  for (int i : keep) {
    if (i != d.ref) d.rows.push_back(i);
  }
  const auto k = static_cast<Eigen::Index>(d.rows.size());
  d.nu.resize(k);
  d.s.resize(k, k);
  for (Eigen::Index c = 0; c < k; ++c) {
    const int i = d.rows[static_cast<std::size_t>(c)];
    d.nu(c) = nu(i) - nu(d.ref);
    for (Eigen::Index e = 0; e < k; ++e) {
      const int j = d.rows[static_cast<std::size_t>(e)];
      d.s(c, e) = s(i, j) - s(i, d.ref) - s(d.ref, j) + s(d.ref, d.ref);
    }
  }
  return d;
}

Eigen::MatrixXd differenced_columns(const Eigen::MatrixXd& a, const DifferencedRows& d) {
  Eigen::MatrixXd out(a.rows(), static_cast<Eigen::Index>(d.rows.size()));
  for (Eigen::Index c = 0; c < out.cols(); ++c) out.col(c) = a.col(d.rows[static_cast<std::size_t>(c)]) - a.col(d.ref);
  return out;
}

}  // namespace wns::nav
