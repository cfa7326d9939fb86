// The paper's step-length model: a small feed-forward network.
//
//   x_i = (input_i - input_mean_i) / input_scale_i,  inputs (f, sqrt(var), pp^(1/4))
//   h_j = tanh(b1_j + sum_i W1_ji x_i)
//   l   = b2 + sum_j w2_j h_j                                  (m)
#pragma once

#include "wns/pdr/step_length.hpp"

#include <Eigen/Core>

#include <utility>

namespace wns::pdr {

constexpr int kNetworkInputs = 3;

struct NetworkWeights {
  Eigen::Vector3d input_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d input_scale = Eigen::Vector3d::Ones();
  Eigen::MatrixXd w1;  ///< hidden x inputs
  Eigen::VectorXd b1;  ///< hidden
  Eigen::VectorXd w2;  ///< hidden
  double b2 = 0.0;
  int hidden() const { return static_cast<int>(b1.size()); }
  bool valid() const;
};

/// Raw network inputs of one step, before normalization.
Eigen::Vector3d network_inputs(const StepFeatures& f);

class NeuralStepLength final : public StepLengthModel {
 public:
  explicit NeuralStepLength(NetworkWeights weights) : w_(std::move(weights)) {}
  double length_m(const StepFeatures& f) const override { return forward(network_inputs(f)); }
  /// Forward pass on raw inputs.
  double forward(const Eigen::Vector3d& raw_inputs) const;
  const NetworkWeights& weights() const { return w_; }

 private:
  NetworkWeights w_;
};

}  // namespace wns::pdr
