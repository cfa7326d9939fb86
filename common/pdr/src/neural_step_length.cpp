#include "wns/pdr/neural_step_length.hpp"

#include <cmath>

namespace wns::pdr {

bool NetworkWeights::valid() const {
  const int h = hidden();
  return h > 0 && w1.rows() == h && w1.cols() == kNetworkInputs && w2.size() == h &&
         (input_scale.array() > 0.0).all() && w1.allFinite() && b1.allFinite() && w2.allFinite() && std::isfinite(b2);
}

Eigen::Vector3d network_inputs(const StepFeatures& f) {
  return {f.frequency_hz, std::sqrt(std::max(0.0, f.variance_m2ps4)),
          std::sqrt(std::sqrt(std::max(0.0, f.peak_to_peak_mps2)))};
}

double NeuralStepLength::forward(const Eigen::Vector3d& raw) const {
  const Eigen::Vector3d x = (raw - w_.input_mean).cwiseQuotient(w_.input_scale);
  double l = w_.b2;
  for (int j = 0; j < w_.hidden(); ++j) l += w_.w2(j) * std::tanh(w_.b1(j) + w_.w1.row(j).dot(x));
  return l;
}

}  // namespace wns::pdr
