// Fits the step-length network from walks whose mean step length is known
// (a Navigine header, or distance from a GNSS reference over step count).
//
// Loss, every walk weighted equally:
//   J = sum_w ((mean_i net(x_wi) - L_w) / L_w)^2 / W + decay * (|W1|^2 + |w2|^2)
// minimized by full-batch Adam with hand-written back-propagation.
#pragma once

#include "wns/pdr/neural_step_length.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wns::pdr {

struct TrainingWalk {
  std::string name;
  std::vector<Eigen::Vector3d> inputs;  ///< network_inputs() of every detected step
  double mean_step_length_m = 0.0;      ///< truth
};

struct TrainingOptions {
  int hidden = 4;
  int iterations = 4000;
  double learning_rate = 0.01;
  double weight_decay = 1e-2;  /// chosen among 1e-4..1e-1 on the Navigine leave-one-out
  unsigned seed = 1;
};

struct TrainingResult {
  NetworkWeights weights;
  double final_loss = 0.0;
  double rms_relative_error = 0.0;  ///< on the training walks
};

TrainingResult train_network(const std::vector<TrainingWalk>& walks, const TrainingOptions& options);

/// Mean of the network's step lengths over one walk.
double mean_predicted_length_m(const NeuralStepLength& net, const TrainingWalk& walk);

struct LeaveOneOutEntry {
  std::string name;
  double true_m = 0.0;
  double predicted_m = 0.0;
  double error_percent = 0.0;  ///< signed, (predicted - true) / true
};

struct LeaveOneOutReport {
  std::vector<LeaveOneOutEntry> entries;
  double mean_abs_error_percent = 0.0;
  double max_abs_error_percent = 0.0;
};

/// Trains on all walks but one and predicts the one left out, for each walk.
LeaveOneOutReport leave_one_out(const std::vector<TrainingWalk>& walks, const TrainingOptions& options);

}  // namespace wns::pdr
