#include "wns/nav/noise_scale.hpp"

#include <algorithm>
#include <cmath>

namespace wns::nav {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxIterations = 8;

}  // namespace

std::string validate(const NoiseScaleOptions& o) {
  if (o.window < 1) return "window: must be at least 1";
  if (o.min_samples < 1 || o.min_samples > o.window) return "min_samples: must be in [1, window]";
  if (!(o.cap > 1.0) || !std::isfinite(o.cap)) return "cap: must be a finite number above 1";
  if (!(o.min_scale > 0.0) || !(o.max_scale > o.min_scale) || !std::isfinite(o.max_scale))
    return "min_scale, max_scale: must be 0 < min_scale < max_scale";
  return "";
}

// (N1)
double capped_chi2_1dof_mean(double c) {
  const double r = std::sqrt(0.5 * c);
  return std::erf(r) - std::sqrt(2.0 * c / kPi) * std::exp(-0.5 * c) + c * std::erfc(r);
}

NoiseScale::NoiseScale(const NoiseScaleOptions& options)
    : o_(options),
      target_(capped_chi2_1dof_mean(options.cap)),
      scale_(std::clamp(1.0, options.min_scale, options.max_scale)) {}

void NoiseScale::add(double innovation, double predicted_variance, double nominal_variance) {
  if (!(nominal_variance > 0.0) || !(predicted_variance >= 0.0) || !std::isfinite(innovation)) return;
  samples_.push_back(Sample{innovation * innovation, predicted_variance, nominal_variance});
  if (static_cast<int>(samples_.size()) > o_.window) samples_.pop_front();
}

double NoiseScale::capped_mean(double alpha) const {
  double sum = 0.0;
  double weights = 0.0;
  for (const Sample& s : samples_) {
    const double total = s.hph + alpha * s.r0;
    const double w = alpha * s.r0 / total;
    sum += w * std::min(s.nu2 / total, o_.cap);
    weights += w;
  }
  return sum / weights;
}

// (N2) by the fixed point alpha <- alpha g(alpha) / E[min(u, c)], g = capped_mean: at the fixed point
// sum w_i min(u_i, c) = E[min(u, c)] sum w_i, which is (N2). With every h P h' = 0 and no sample at the cap it
// is exact in one step; the terms h P h' and the capped samples slow it, a few percent of the weight in a
// filter that has settled. Started from the last alpha, which moves little from epoch to epoch.
void NoiseScale::refresh() {
  if (samples() < o_.min_samples) return;
  double alpha = scale_;
  for (int k = 0; k < kMaxIterations; ++k) {
    const double next = std::clamp(alpha * capped_mean(alpha) / target_, o_.min_scale, o_.max_scale);
    const bool converged = std::abs(std::log(next / alpha)) < 1e-4;
    alpha = next;
    if (converged) break;
  }
  scale_ = alpha;
  at_limit_ = alpha <= o_.min_scale || alpha >= o_.max_scale;
}

}  // namespace wns::nav
