// The joint gate of time-differenced carrier phase rows whose common term
// (the receiver clock's change) is not estimated (gnss_only_phase.cpp (T3);
// the WNS/GPS filter's phase rows, filter_phase.cpp, use it as well).
#pragma once

#include "wns/nav/types.hpp"

#include <Eigen/Core>

#include <vector>

namespace wns::nav {

/// (T2) One phase difference's own noise over an interval dt:
///   sigma^2 = 2 f^2 (a^2 + b^2 / sin^2 el) + (s dt)^2,
/// f its noise factor (1 for one band), s the rate of the atmosphere the model leaves.
double phase_difference_variance(const PhaseDifference& d, double dt_s, double a_m, double b_m, double rate_mps);

/// (T3) The statistic of the rows `keep` with the common term eliminated:
///   T = nu^T S^-1 nu - (1^T S^-1 nu)^2 / (1^T S^-1 1),  S the rows' innovation covariance.
double common_free_statistic(const Eigen::MatrixXd& s, const Eigen::VectorXd& nu, const std::vector<int>& keep);

/// (T3) The rows that pass the gate chi2_m-1(1 - alpha) together, the row whose removal lowers T most
/// excluded one by one; empty when fewer than 3 would.
std::vector<int> consistent_rows(const Eigen::MatrixXd& s, const Eigen::VectorXd& nu, double alpha);

/// (T4) The kept rows differenced against the one of smallest own variance r_i, D = [-1 | I]:
/// ref, the other kept rows in order, D nu and D S D^T.
struct DifferencedRows {
  int ref = -1;
  std::vector<int> rows;
  Eigen::VectorXd nu;
  Eigen::MatrixXd s;
};
DifferencedRows difference_rows(const Eigen::MatrixXd& s, const Eigen::VectorXd& nu, const Eigen::VectorXd& r,
                                const std::vector<int>& keep);

/// A D^T: each column of a (one per row) less the reference row's column.
Eigen::MatrixXd differenced_columns(const Eigen::MatrixXd& a, const DifferencedRows& d);

}  // namespace wns::nav
