#include "wns/io/sample_check.hpp"

#include <cmath>
#include <sstream>

namespace wns::io {

bool is_finite_sample(const wns::pdr::ImuSample& s) {
  return std::isfinite(s.t_s) && s.accel_mps2.allFinite() && (!s.has_gyro || s.gyro_radps.allFinite());
}

std::string check_samples(const std::vector<wns::pdr::ImuSample>& samples, bool* non_finite) {
  *non_finite = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const wns::pdr::ImuSample& s = samples[i];
    if (!is_finite_sample(s)) {
      *non_finite = true;
      std::ostringstream m;
      m << "sample " << i << ": non-finite value (t_s " << s.t_s << ", accel " << s.accel_mps2.transpose();
      if (s.has_gyro) m << ", gyro " << s.gyro_radps.transpose();
      m << ")";
      return m.str();
    }
    if (i > 0 && !(s.t_s > samples[i - 1].t_s)) {
      std::ostringstream m;
      m.precision(12);
      m << "sample " << i << ": t_s " << s.t_s << " not after " << samples[i - 1].t_s;
      return m.str();
    }
  }
  return {};
}

}  // namespace wns::io
