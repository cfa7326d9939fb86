// Rejects samples that would corrupt the filters: non-finite values,
// saturated sensors, duplicated or backwards timestamps. Gaps are accepted
// but reported, so the caller can reset its state.
#pragma once

#include "wns/pdr/imu_sample.hpp"

#include <array>
#include <cstddef>

namespace wns::pdr {

struct ValidatorOptions {
  double accel_saturation_mps2 = 156.0;  ///< |component| at or above this is saturated (about 16 g)
  double gyro_saturation_radps = 34.0;   ///< about 2000 deg/s
  double max_gap_s = 0.5;                ///< a longer interval is a gap
};

enum class SampleVerdict {
  kAccepted = 0,
  kAcceptedAfterGap,  ///< good sample, but the interval to the previous one is a gap
  kNonFinite,         ///< NaN or infinity in time, accel or gyro
  kSaturated,         ///< a component at or above the saturation limit
  kDuplicateTime,     ///< same time as the previous accepted sample
  kBackwardsTime,     ///< earlier than the previous accepted sample
  kCount
};

const char* to_string(SampleVerdict verdict);

struct ValidationCounters {
  std::array<std::size_t, static_cast<std::size_t>(SampleVerdict::kCount)> by_verdict{};
  std::size_t accepted() const;
  std::size_t dropped() const;
  std::size_t gaps() const { return by_verdict[static_cast<std::size_t>(SampleVerdict::kAcceptedAfterGap)]; }
};

class SampleValidator {
 public:
  explicit SampleValidator(const ValidatorOptions& options = {}) : options_(options) {}

  /// Classifies one sample and updates the counters; accepted samples
  /// become the reference for the next time check.
  SampleVerdict check(const ImuSample& sample);

  const ValidationCounters& counters() const { return counters_; }
  void reset_time() { has_last_ = false; }

 private:
  ValidatorOptions options_;
  ValidationCounters counters_;
  bool has_last_ = false;
  double last_t_s_ = 0.0;
};

inline bool is_accepted(SampleVerdict v) {
  return v == SampleVerdict::kAccepted || v == SampleVerdict::kAcceptedAfterGap;
}

}  // namespace wns::pdr
