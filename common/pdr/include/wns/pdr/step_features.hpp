// Features of the IMU pattern over one step, the inputs of the step-length
// models (the paper: step frequency and the pattern of the IMU signal).
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>

namespace wns::pdr {

struct StepFeatures {
  double frequency_hz = 0.0;       ///< 1 / step interval
  double variance_m2ps4 = 0.0;     ///< variance of the vertical acceleration over the step, (m/s^2)^2
  double peak_to_peak_mps2 = 0.0;  ///< max - min of the vertical acceleration over the step
};

/// Running sums over one step window; reset at every step boundary.
class FeatureAccumulator {
 public:
  void add(double a_mps2) {
    ++n_;
    sum_ += a_mps2;
    sum_sq_ += a_mps2 * a_mps2;
    min_ = std::min(min_, a_mps2);
    max_ = std::max(max_, a_mps2);
  }
  void reset() { *this = FeatureAccumulator{}; }
  std::size_t count() const { return n_; }
  /// Features of the window; frequency from the given interval.
  StepFeatures features(double interval_s) const {
    StepFeatures f;
    f.frequency_hz = interval_s > 0.0 ? 1.0 / interval_s : 0.0;
    if (n_ > 0) {
      const double mean = sum_ / static_cast<double>(n_);
      f.variance_m2ps4 = std::max(0.0, sum_sq_ / static_cast<double>(n_) - mean * mean);
      f.peak_to_peak_mps2 = max_ - min_;
    }
    return f;
  }

 private:
  std::size_t n_ = 0;
  double sum_ = 0.0;
  double sum_sq_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace wns::pdr
