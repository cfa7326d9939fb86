#include "wns/pdr/tilt.hpp"

#include <algorithm>
#include <cmath>

namespace wns::pdr {

double TiltCompensator::update(const Eigen::Vector3d& accel_mps2, double dt_s) {
  const Eigen::Vector3d& g = gravity_.update(accel_mps2, dt_s);
  const double norm = g.norm();
  if (norm > 1e-3) {
    up_ = g / norm;
    gravity_norm_mps2_ = norm;
  }
  return accel_mps2.dot(up_) - gravity_norm_mps2_;
}

void HeadingIntegrator::update(double t_s, double yaw_rate_radps) {
  if (has_last_) {
    const double dt = t_s - last_t_s_;
    if (dt > 0.0 && dt <= max_dt_s_) {
      heading_rad_ += 0.5 * (last_rate_radps_ + yaw_rate_radps) * dt;
    } else if (dt > max_dt_s_) {
      ++gaps_;
    }
  }
  has_last_ = true;
  last_t_s_ = t_s;
  last_rate_radps_ = yaw_rate_radps;
}

}  // namespace wns::pdr
