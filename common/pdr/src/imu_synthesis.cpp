#include "wns/pdr/imu_synthesis.hpp"

#include "wns/pdr/low_pass.hpp"

#include <cmath>
#include <random>

namespace wns::pdr {

std::vector<ImuSample> synthesize_imu(const std::vector<SynthesisStep>& steps, const SynthesisOptions& o) {
  std::vector<ImuSample> out;
  if (steps.empty() || !(o.rate_hz > 0.0)) return out;
  const double dt = 1.0 / o.rate_hz;
  const double walk_start_s = steps.front().t_s - 1.0 / steps.front().frequency_hz;
  const double t0 = walk_start_s - o.standing_before_s;
  const double t1 = steps.back().t_s + o.standing_after_s;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double harmonics = 1.0 + o.harmonic2 + o.harmonic3;

  std::size_t k = 0;  // step whose interval contains t
  const std::size_t n = static_cast<std::size_t>(std::floor((t1 - t0) / dt)) + 1;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * dt;
    while (k < steps.size() && t > steps[k].t_s) ++k;
    Eigen::Vector3d f_b(0.0, 0.0, -kStandardGravity_mps2);
    double yaw_rate = 0.0;
    if (k < steps.size()) {
      const SynthesisStep& s = steps[k];
      const double start = k == 0 ? walk_start_s : steps[k - 1].t_s;
      if (t > start) {
        const double duration = s.t_s - start;
        const double phi = (t - start) / duration;
        const double ratio = s.length_m / o.weinberg_k;
        const double amplitude = ratio * ratio * ratio * ratio / (2.0 * harmonics);
        double a_up = amplitude * (std::cos(2.0 * kPi * phi) + o.harmonic2 * std::cos(4.0 * kPi * phi) +
                                   o.harmonic3 * std::cos(6.0 * kPi * phi));
        if (k == 0) a_up *= std::pow(std::sin(0.5 * kPi * phi), 2);
        const double a_fwd = o.forward_ratio * amplitude * std::sin(2.0 * kPi * phi);
        const double a_lat = o.lateral_ratio * amplitude * (k % 2 == 0 ? 1.0 : -1.0) * std::sin(kPi * phi);
        f_b = Eigen::Vector3d(a_fwd, a_lat, -a_up - kStandardGravity_mps2);
        const double previous_heading = k == 0 ? s.heading_rad : steps[k - 1].heading_rad;
        yaw_rate = (s.heading_rad - previous_heading) / duration;
      }
    }
    const Eigen::Vector3d accel_noise(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d gyro_noise(normal(rng), normal(rng), normal(rng));
    ImuSample sample;
    sample.t_s = t;
    sample.accel_mps2 = o.sensor_from_body * (f_b + o.accel_noise_mps2 * accel_noise);
    sample.has_gyro = true;
    sample.gyro_radps = o.sensor_from_body *
                        (Eigen::Vector3d(0.0, 0.0, yaw_rate + o.gyro_bias_z_radps) + o.gyro_noise_radps * gyro_noise);
    out.push_back(sample);
  }
  return out;
}

}  // namespace wns::pdr
