// Low-pass filters that accept uneven sample spacing.
//
// FirstOrderLowPass: y += alpha (x - y), alpha = dt / (tau + dt), the
// backward-Euler discretization of tau y' + y = x, tau = 1 / (2 pi fc).
// SecondOrderLowPass: two first-order sections in cascade (critically
// damped, -12 dB per octave above fc, no overshoot on a step).
#pragma once

#include <Eigen/Core>

namespace wns::pdr {

constexpr double kPi = 3.14159265358979323846;

template <typename T>
class FirstOrderLowPass {
 public:
  explicit FirstOrderLowPass(double cutoff_hz = 1.0) : tau_s_(1.0 / (2.0 * kPi * cutoff_hz)) {}

  /// First call initializes the output to the input (no start-up transient).
  const T& update(const T& x, double dt_s) {
    if (!initialized_) {
      y_ = x;
      initialized_ = true;
    } else {
      const double alpha = dt_s / (tau_s_ + dt_s);
      y_ = y_ + alpha * (x - y_);
    }
    return y_;
  }
  const T& value() const { return y_; }
  bool initialized() const { return initialized_; }
  void reset() { initialized_ = false; }
  double time_constant_s() const { return tau_s_; }

 private:
  double tau_s_;
  T y_{};
  bool initialized_ = false;
};

template <typename T>
class SecondOrderLowPass {
 public:
  explicit SecondOrderLowPass(double cutoff_hz = 1.0) : a_(cutoff_hz), b_(cutoff_hz) {}
  const T& update(const T& x, double dt_s) { return b_.update(a_.update(x, dt_s), dt_s); }
  const T& value() const { return b_.value(); }
  void reset() {
    a_.reset();
    b_.reset();
  }

 private:
  FirstOrderLowPass<T> a_;
  FirstOrderLowPass<T> b_;
};

}  // namespace wns::pdr
