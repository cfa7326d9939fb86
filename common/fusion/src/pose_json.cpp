#include "wns/fusion/pose_json.hpp"

#include "wns/nav/state_index.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wns::fusion {

std::string pose_json_line(const Pose& p, int gps_week) {
  const nav::NavSolution& s = p.solution;
  const double sigma_n = std::sqrt(std::max(s.covariance(nav::kDn, nav::kDn), 0.0));
  const double sigma_e = std::sqrt(std::max(s.covariance(nav::kDe, nav::kDe), 0.0));
  char line[1024];
  std::snprintf(line, sizeof line,
                "{\"device_id\": \"%s\", \"gps_week\": %d, \"t_s\": %.3f, \"step\": %llu, \"lat_deg\": %.9f, "
                "\"lon_deg\": %.9f, \"height_m\": %.3f, \"north_m\": %.4f, \"east_m\": %.4f, \"heading_deg\": %.4f, "
                "\"step_length_m\": %.4f, \"gyro_bias_dps\": %.6f, \"sigma_north_m\": %.4f, \"sigma_east_m\": %.4f, "
                "\"satellites_used\": %d, \"satellites_rejected\": %d, \"mode\": \"%s\"}\n",
                p.device_id.c_str(), gps_week, s.t_s, static_cast<unsigned long long>(p.step_index),
                s.position.lat_rad * nav::kRadToDeg, s.position.lon_rad * nav::kRadToDeg, s.position.height_m,
                s.d_ne_m.x(), s.d_ne_m.y(), s.heading_rad * nav::kRadToDeg, s.step_length_m,
                s.gyro_bias_radps * nav::kRadToDeg, sigma_n, sigma_e, p.satellites_used, p.satellites_rejected,
                mode_name(p.mode));
  return line;
}

}  // namespace wns::fusion
