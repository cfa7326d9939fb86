// Step-length models. All map the features of one step to a length in m.
//
// Weinberg:          l = k * (peak_to_peak)^(1/4)
// Frequency-linear:  l = a + b * f
// Neural network:    see neural_step_length.hpp (the paper's model).
#pragma once

#include "wns/pdr/step_features.hpp"

#include <cmath>

namespace wns::pdr {

class StepLengthModel {
 public:
  virtual ~StepLengthModel() = default;
  virtual double length_m(const StepFeatures& f) const = 0;
};

class WeinbergModel final : public StepLengthModel {
 public:
  explicit WeinbergModel(double k = 0.48) : k_(k) {}
  double length_m(const StepFeatures& f) const override {
    return k_ * std::sqrt(std::sqrt(std::max(0.0, f.peak_to_peak_mps2)));
  }
  double k() const { return k_; }

 private:
  double k_;
};

class FrequencyLinearModel final : public StepLengthModel {
 public:
  FrequencyLinearModel(double a_m = 0.3, double b_m_per_hz = 0.25) : a_m_(a_m), b_m_per_hz_(b_m_per_hz) {}
  double length_m(const StepFeatures& f) const override { return a_m_ + b_m_per_hz_ * f.frequency_hz; }

 private:
  double a_m_;
  double b_m_per_hz_;
};

/// Multiplies another model's output by a calibration factor (for example
/// fitted against a GNSS reference over the first seconds of a walk).
class ScaledModel final : public StepLengthModel {
 public:
  ScaledModel(const StepLengthModel& base, double scale) : base_(base), scale_(scale) {}
  double length_m(const StepFeatures& f) const override { return scale_ * base_.length_m(f); }

 private:
  const StepLengthModel& base_;
  double scale_;
};

}  // namespace wns::pdr
