#include "wns/pdr/sample_validator.hpp"

#include <cmath>

namespace wns::pdr {

const char* to_string(SampleVerdict verdict) {
  switch (verdict) {
    case SampleVerdict::kAccepted: return "accepted";
    case SampleVerdict::kAcceptedAfterGap: return "accepted after a gap";
    case SampleVerdict::kNonFinite: return "non-finite value";
    case SampleVerdict::kSaturated: return "saturated sensor";
    case SampleVerdict::kDuplicateTime: return "duplicated timestamp";
    case SampleVerdict::kBackwardsTime: return "backwards timestamp";
    case SampleVerdict::kCount: break;
  }
  return "unknown";
}

std::size_t ValidationCounters::accepted() const {
  return by_verdict[static_cast<std::size_t>(SampleVerdict::kAccepted)] +
         by_verdict[static_cast<std::size_t>(SampleVerdict::kAcceptedAfterGap)];
}

std::size_t ValidationCounters::dropped() const {
  std::size_t total = 0;
  for (std::size_t i = 0; i < by_verdict.size(); ++i) total += by_verdict[i];
  return total - accepted();
}

SampleVerdict SampleValidator::check(const ImuSample& s) {
  SampleVerdict verdict = SampleVerdict::kAccepted;
  const bool finite = std::isfinite(s.t_s) && s.accel_mps2.allFinite() && (!s.has_gyro || s.gyro_radps.allFinite());
  if (!finite) {
    verdict = SampleVerdict::kNonFinite;
  } else if (s.accel_mps2.cwiseAbs().maxCoeff() >= options_.accel_saturation_mps2 ||
             (s.has_gyro && s.gyro_radps.cwiseAbs().maxCoeff() >= options_.gyro_saturation_radps)) {
    verdict = SampleVerdict::kSaturated;
  } else if (has_last_ && s.t_s == last_t_s_) {
    verdict = SampleVerdict::kDuplicateTime;
  } else if (has_last_ && s.t_s < last_t_s_) {
    verdict = SampleVerdict::kBackwardsTime;
  } else if (has_last_ && s.t_s - last_t_s_ > options_.max_gap_s) {
    verdict = SampleVerdict::kAcceptedAfterGap;
  }
  if (is_accepted(verdict)) {
    has_last_ = true;
    last_t_s_ = s.t_s;
  }
  ++counters_.by_verdict[static_cast<std::size_t>(verdict)];
  return verdict;
}

}  // namespace wns::pdr
