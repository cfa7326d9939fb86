#include "wns/nav/smoother.hpp"

#include "wns/nav/geodesy.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace wns::nav {

namespace {

/// (R1) C = P_k|k Phi^T P_k+1|k^-1 and (R2) M = P_k|k - C P_k+1|k C^T = P_k|k - C (Phi P_k|k)
/// (P_k+1|k C^T = Phi P_k|k), through the Cholesky factor of P_k+1|k scaled to a unit diagonal,
/// D P_k+1|k D + j I = L L^T: with W = L^-1 D (Phi P_k|k),
///   M = P_k|k - W^T W   and   C^T = D L^-T W.
/// P_k+1|k is singular by construction: the step sets the velocity from the heading and the step
/// length, so D P D has an eigenvalue at the rounding level. Unjittered (bench_smoother's long walk),
/// the factorization failed at 12% (9 states) to 44% (16 states) of the steps, each then solved by a
/// complete orthogonal decomposition; where it passed with 16 states it took pivots of 1e-8, by which
/// the solves divided rounding errors: gains of norm 25 to 1100 against the pseudo-inverse's 4. With
/// the jitter j = 1e-12 the factorization passes, the gain is the pseudo-inverse's to 1e-3 and M to
/// 1e-12 (of 0.04).
constexpr double kScaledJitter = 1e-12;

void gain_and_conditional(const Eigen::MatrixXd& p_filtered, const Eigen::MatrixXd& phi_p,
                          const Eigen::MatrixXd& p_predicted, Eigen::MatrixXd& gain, Eigen::MatrixXd& conditional) {
  // The scaling matters: the entries span clock variances of 1e10 m^2 and gyro bias ones of 1e-10.
  const Eigen::VectorXd d = p_predicted.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd scaled = d.asDiagonal() * p_predicted * d.asDiagonal();
  scaled.diagonal().array() += kScaledJitter;
  const Eigen::LLT<Eigen::MatrixXd> llt(scaled);
  if (llt.info() !=
      Eigen::Success) {  // not positive definite: C^T = D S^+ D (Phi P) by a complete orthogonal decomposition
    gain = (d.asDiagonal() * scaled.completeOrthogonalDecomposition().solve(d.asDiagonal() * phi_p)).transpose();
    conditional = p_filtered;
    conditional.noalias() -= gain * phi_p;
    conditional = (0.5 * (conditional + conditional.transpose())).eval();
    return;
  }
  Eigen::MatrixXd w = d.asDiagonal() * phi_p;
  llt.matrixL().solveInPlace(w);
  conditional = p_filtered;
  conditional.selfadjointView<Eigen::Lower>().rankUpdate(w.transpose(), -1.0);
  const Eigen::MatrixXd lower_filled = conditional.selfadjointView<Eigen::Lower>();
  conditional = lower_filled;
  llt.matrixU().solveInPlace(w);
  gain = (d.asDiagonal() * w).transpose();
}

/// (R4) P_k|N = M_k + C_k P_k+1|N C_k^T over node k's n states.
Eigen::MatrixXd smoothed_covariance(const Eigen::MatrixXd& gain, const Eigen::MatrixXd& conditional,
                                    const Eigen::MatrixXd& p_next) {
  const Eigen::Index n = gain.rows();
  const Eigen::MatrixXd gp = gain * p_next.topLeftCorner(n, n);
  Eigen::MatrixXd p = conditional;
  p.noalias() += gp * gain.transpose();
  return (0.5 * (p + p.transpose())).eval();
}

}  // namespace

SmoothedWalk smooth_walk(SmootherStore& store, const SmootherNode& last) {
  SmoothedWalk w;
  w.nominal.resize(store.size() + 1);
  w.covariance.resize(store.size() + 1);
  const SmootherRun run = smooth(store, last, [&](const SmoothedNode& n) {
    w.nominal[n.index] = n.node.nominal;
    w.covariance[n.index] = n.node.covariance.topLeftCorner<kStateSize, kStateSize>();
  });
  w.ok = run.ok;
  w.error = run.error;
  if (!w.ok) {
    w.nominal.clear();
    w.covariance.clear();
  }
  return w;
}

VectorSmootherRecord vector_joint_record(const Eigen::VectorXd& x_k, const Eigen::MatrixXd& p_kk,
                                         const Eigen::MatrixXd& p_next_k, const Eigen::VectorXd& x_next,
                                         const Eigen::MatrixXd& p_next) {
  VectorSmootherRecord r;
  r.filtered = x_k;
  r.predicted = x_next;
  gain_and_conditional(p_kk, p_next_k, p_next, r.gain, r.conditional);
  return r;
}

VectorSmootherRecord vector_transition_record(const Eigen::VectorXd& x_filtered, const Eigen::MatrixXd& p_filtered,
                                              const Eigen::MatrixXd& phi, const Eigen::VectorXd& x_predicted,
                                              const Eigen::MatrixXd& p_predicted) {
  return vector_joint_record(x_filtered, p_filtered, phi * p_filtered, x_predicted, p_predicted);
}

SmootherRun smooth_vector(const std::vector<VectorSmootherRecord>& records, const Eigen::VectorXd& x_last,
                          const Eigen::MatrixXd& p_last, const std::function<void(const VectorSmoothedNode&)>& emit) {
  SmootherRun run;
  VectorSmoothedNode s{records.size(), x_last, p_last};
  emit(s);
  run.nodes = 1;
  for (std::size_t k = records.size(); k-- > 0;) {
    const VectorSmootherRecord& r = records[k];
    const Eigen::Index n = r.gain.rows();
    if (r.filtered.size() != n || r.predicted.size() != n || s.x.size() < n) {
      run.error = "smoother record " + std::to_string(k) + ": its state size disagrees with the next node's";
      return run;
    }
    // (R3) e_k = C_k (x_k+1|k - x_k+1|N), x_k|N = x_k|k - e_k.
    s.x = r.filtered - r.gain * (r.predicted - s.x.head(n));
    s.covariance = smoothed_covariance(r.gain, r.conditional, s.covariance);
    s.index = k;
    emit(s);
    ++run.nodes;
  }
  run.ok = true;
  return run;
}

SmootherRecord transition_record(const SmootherNode& filtered, const Mat9& phi, const Eigen::VectorXd& a,
                                 const SmootherNode& predicted, const std::vector<AugmentedReset>& resets) {
  const Eigen::Index n = filtered.covariance.rows();
  const Eigen::Index k = n - kStateSize;
  // F P_k|k with F = diag(Phi_WNS, a) T, T the resets (identity but for each reset's row):
  // T P's reset rows are row P_WNS,all; then the WNS rows through Phi, each augmented row scaled by its a_i.
  const Eigen::MatrixXd* p = &filtered.covariance;
  Eigen::MatrixXd tp;
  if (!resets.empty()) {
    tp = filtered.covariance;
    for (const AugmentedReset& r : resets) {
      tp.row(kStateSize + r.index) = r.row * filtered.covariance.topRows<kStateSize>();
    }
    p = &tp;
  }
  Eigen::MatrixXd phi_p(n, n);
  phi_p.topRows<kStateSize>().noalias() = phi * p->topRows<kStateSize>();
  phi_p.bottomRows(k) = a.asDiagonal() * p->bottomRows(k);
  SmootherRecord r;
  r.filtered = filtered.nominal;
  r.augmented_filtered = filtered.augmented;
  r.predicted = predicted.nominal;
  r.augmented_predicted = predicted.augmented;
  gain_and_conditional(filtered.covariance, phi_p, predicted.covariance, r.gain, r.conditional);
  return r;
}

Eigen::VectorXd error_between(const WnsNominal& x, const Eigen::VectorXd& xa, const WnsNominal& y,
                              const Eigen::VectorXd& ya) {
  const Eigen::Index k = std::min(xa.size(), ya.size());
  Eigen::VectorXd e(kStateSize + k);
  // The inverse of correct_nominal(): nominal minus corrected, the compensations the other way.
  e.segment<2>(kDn) = x.d_ne_m - y.d_ne_m;
  e.segment<2>(kVn) = x.v_ne_mps - y.v_ne_mps;
  e(kPsi) = std::remainder(x.heading_rad - y.heading_rad, 2.0 * kPi);
  e(kL) = y.step_length_correction_m - x.step_length_correction_m;
  e(kEps) = y.gyro_bias_radps - x.gyro_bias_radps;
  e(kCb) = x.clock_bias_m - y.clock_bias_m;
  e(kCd) = x.clock_drift_mps - y.clock_drift_mps;
  e.tail(k) = xa.head(k) - ya.head(k);
  return e;
}

void correct_nominal(WnsNominal& x, const Vec9& dx) {
  x.d_ne_m -= dx.segment<2>(kDn);
  x.v_ne_mps -= dx.segment<2>(kVn);
  x.heading_rad -= dx(kPsi);
  x.step_length_correction_m += dx(kL);
  x.step_length_m -= dx(kL);
  x.gyro_bias_radps += dx(kEps);
  x.clock_bias_m -= dx(kCb);
  x.clock_drift_mps -= dx(kCd);
}

std::string MemorySmootherStore::push(const SmootherRecord& record) {
  records_.push_back(record);
  return {};
}

std::string MemorySmootherStore::read(std::size_t k, SmootherRecord& record) {
  if (k >= records_.size()) return "smoother record " + std::to_string(k) + " not stored";
  record = records_[k];
  return {};
}

SmootherRun smooth(SmootherStore& store, const SmootherNode& last,
                   const std::function<void(const SmoothedNode&)>& emit) {
  SmootherRun run;
  SmoothedNode s;
  s.index = store.size();
  s.node = last;
  emit(s);
  run.nodes = 1;
  SmootherRecord r;
  for (std::size_t k = store.size(); k-- > 0;) {
    run.error = store.read(k, r);
    if (!run.error.empty()) return run;
    const Eigen::Index n = r.gain.rows();
    if (r.augmented_filtered.size() != n - kStateSize || r.augmented_predicted.size() != n - kStateSize ||
        s.node.covariance.rows() < n || s.node.augmented.size() < n - kStateSize) {
      run.error = "smoother record " + std::to_string(k) + ": its state size disagrees with the next node's";
      return run;
    }
    // (R3) e_k = C_k e_k+1, e_k+1 = x_k+1|k [-] x_k+1|N over node k's states.
    const Eigen::VectorXd e = r.gain * error_between(r.predicted, r.augmented_predicted, s.node.nominal,
                                                     s.node.augmented.head(n - kStateSize));
    s.node.nominal = r.filtered;
    correct_nominal(s.node.nominal, e.head<kStateSize>());
    s.node.augmented = r.augmented_filtered - e.tail(n - kStateSize);
    s.node.covariance = smoothed_covariance(r.gain, r.conditional, s.node.covariance);
    s.index = k;
    emit(s);
    ++run.nodes;
  }
  run.ok = true;
  return run;
}

}  // namespace wns::nav
