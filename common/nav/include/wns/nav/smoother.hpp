// Fixed-interval Rauch-Tung-Striebel smoothing of the closed-loop WNS/GPS
// filter (docs/smoother.md).
//
// The filter feeds its error estimate back into the nominal (WNS) state at
// every update, so its error state is zero after each update and what it
// carries from step to step is the nominal itself. The smoother therefore
// works on the total state, linearized about the forward filter's own
// trajectory. Node k is the state at step k's time after every update made
// before step k+1 (node 0: the start). For each transition k -> k+1 the
// forward pass stores (SmootherRecord):
//
//   x_k|k, P_k|k          node k as filtered (nominal and augmented estimates)
//   x_k+1|k               the prediction through step k+1, before its updates
//   Phi_k                 the error-state transition of the step
//   P_k+1|k = Phi P_k|k Phi^T + Qd
//
// and keeps, instead of P_k|k and P_k+1|k, the two matrices the backward pass
// needs:
//
//   (R1) C_k = P_k|k Phi_k^T P_k+1|k^-1                        smoother gain
//   (R2) M_k = P_k|k - C_k P_k+1|k C_k^T                       cov. of x_k given x_k+1
//
// Backward, from the last node (smoothed = filtered), with e_k+1 the
// smoothed state's error-state coordinates seen from the prediction
// (e = x_k+1|k [-] x_k+1|N, the same "nominal minus truth" convention as the
// filter's states, so that correcting x_k+1|k by e gives x_k+1|N):
//
//   (R3) e_k    = C_k e_k+1              x_k|N = x_k|k corrected by e_k
//   (R4) P_k|N  = M_k + C_k P_k+1|N C_k^T
//
// (R3)-(R4) are the RTS equations (Rauch, Tung & Striebel 1965; Bar-Shalom,
// Li & Kirubarajan 2001, sec. 8.6) written with x_k+1|k - x_k+1|k = 0 and
// x_k|k - x_k|k = 0, which the feedback makes exact. States the filter adds
// later (a satellite's multipath when it rises) are independent of node k
// given the data so far, so node k's recursion uses the head of node k+1's
// smoothed estimate and covariance over the states node k already had.
//
// Memory and time are linear in the number of steps; the records go to a
// SmootherStore, in memory or spilled to a file (wns/nav/smoother_file.hpp).
#pragma once

#include "wns/nav/mechanization.hpp"
#include "wns/nav/state_index.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace wns::nav {

/// A filter node: the nominal WNS state, the further (augmented) states'
/// estimates and the covariance over all of them (9 WNS states first).
struct SmootherNode {
  WnsNominal nominal;
  Eigen::VectorXd augmented;
  Eigen::MatrixXd covariance;
};

/// What the backward pass needs of one transition k -> k+1.
struct SmootherRecord {
  WnsNominal filtered;  ///< x_k|k
  Eigen::VectorXd augmented_filtered;
  WnsNominal predicted;  ///< x_k+1|k
  Eigen::VectorXd augmented_predicted;
  Eigen::MatrixXd gain;         ///< (R1) C_k
  Eigen::MatrixXd conditional;  ///< (R2) M_k
};

/// An augmented state set, at the start of a transition, to a combination of
/// the WNS error states (the clone of the moved distance at an epoch,
/// filter_phase.cpp): x_index <- row x_WNS, before the transition's Phi and a_i.
struct AugmentedReset {
  int index = 0;  ///< among the augmented states
  Eigen::Matrix<double, 1, kStateSize> row = Eigen::Matrix<double, 1, kStateSize>::Zero();
};

/// (R1), (R2) from node k as filtered, the step's transition (the resets, then
/// Phi of the WNS states and a_i of each augmented state, which evolves as
/// x_i <- a_i x_i + w_i) and the prediction. P_k+1|k, singular by construction
/// at a step, is factored with a jitter of 1e-12 on its unit-diagonal scaling;
/// one that is still not positive definite is solved by a complete orthogonal
/// decomposition.
SmootherRecord transition_record(const SmootherNode& filtered, const Mat9& phi, const Eigen::VectorXd& augmented_a,
                                 const SmootherNode& predicted, const std::vector<AugmentedReset>& resets = {});

/// x [-] y in the filter's error-state coordinates: the e with correct(x, e) = y
/// (heading wrapped to (-pi, pi]); x and y carry at least e's augmented states.
Eigen::VectorXd error_between(const WnsNominal& x, const Eigen::VectorXd& x_augmented, const WnsNominal& y,
                              const Eigen::VectorXd& y_augmented);

/// The closed-loop correction the filter applies after an update: every WNS
/// state minus its error, the residual gyro bias and the step-length error
/// into their compensations.
void correct_nominal(WnsNominal& x, const Vec9& dx);

/// Where the records go. push() returns an empty string, or what went wrong.
class SmootherStore {
 public:
  virtual ~SmootherStore() = default;
  virtual std::string push(const SmootherRecord& record) = 0;
  virtual std::size_t size() const = 0;
  /// Record k (0 <= k < size()); an empty string, or what went wrong.
  virtual std::string read(std::size_t k, SmootherRecord& record) = 0;
};

class MemorySmootherStore : public SmootherStore {
 public:
  std::string push(const SmootherRecord& record) override;
  std::size_t size() const override { return records_.size(); }
  std::string read(std::size_t k, SmootherRecord& record) override;

 private:
  std::vector<SmootherRecord> records_;
};

/// A smoothed node, handed out from the last node back to node 0.
struct SmoothedNode {
  std::size_t index = 0;  ///< 0: the start; k: after the k-th step the filter took
  SmootherNode node;
};

struct SmootherRun {
  bool ok = false;
  std::string error;
  std::size_t nodes = 0;  ///< handed out
};

/// The backward pass: `last` is the filter's final node (smoothed =
/// filtered there), then (R3)-(R4) over the store's records.
SmootherRun smooth(SmootherStore& store, const SmootherNode& last,
                   const std::function<void(const SmoothedNode&)>& emit);

/// Every node's smoothed nominal and WNS covariance, by index (0: the start); empty when the pass failed.
struct SmoothedWalk {
  bool ok = false;
  std::string error;
  std::vector<WnsNominal> nominal;
  std::vector<Mat9> covariance;  ///< over the 9 WNS states
};

/// smooth() over the store from `last`, kept by node index.
SmoothedWalk smooth_walk(SmootherStore& store, const SmootherNode& last);

/// The same smoother for a filter whose state is a plain vector estimated as a
/// whole (the GNSS-only filter, gnss_only_filter.hpp): e_k+1 = x_k+1|k - x_k+1|N
/// and x_k|N = x_k|k - e_k.
struct VectorSmootherRecord {
  Eigen::VectorXd filtered;     ///< x_k|k
  Eigen::VectorXd predicted;    ///< x_k+1|k, over node k's states
  Eigen::MatrixXd gain;         ///< (R1)
  Eigen::MatrixXd conditional;  ///< (R2)
};

/// (R1), (R2) from the joint of node k and node k+1 given the data up to node k and any measurement at
/// k+1 that involves both (a time difference): means x_k, x_k+1, covariances P_kk, P_k+1 and their
/// cross-covariance P_k+1,k (rows: node k+1). Then C = P_k+1,k^T P_k+1^-1 and M = P_kk - C P_k+1,k, and
/// the backward pass is unchanged: node k depends on what comes after only through node k+1.
VectorSmootherRecord vector_joint_record(const Eigen::VectorXd& x_k, const Eigen::MatrixXd& p_kk,
                                         const Eigen::MatrixXd& p_next_k, const Eigen::VectorXd& x_next,
                                         const Eigen::MatrixXd& p_next);

/// (R1), (R2) from x_k|k, P_k|k, the transition Phi and P_k+1|k (node k's states).
VectorSmootherRecord vector_transition_record(const Eigen::VectorXd& x_filtered, const Eigen::MatrixXd& p_filtered,
                                              const Eigen::MatrixXd& phi, const Eigen::VectorXd& x_predicted,
                                              const Eigen::MatrixXd& p_predicted);

struct VectorSmoothedNode {
  std::size_t index = 0;
  Eigen::VectorXd x;
  Eigen::MatrixXd covariance;
};

/// The backward pass over records, from the last node (x_last, p_last; it may carry states added after the
/// last record, at its end).
SmootherRun smooth_vector(const std::vector<VectorSmootherRecord>& records, const Eigen::VectorXd& x_last,
                          const Eigen::MatrixXd& p_last, const std::function<void(const VectorSmoothedNode&)>& emit);

}  // namespace wns::nav
