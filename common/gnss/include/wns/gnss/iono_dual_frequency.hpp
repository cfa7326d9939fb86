// The L1 ionosphere delay of each satellite measured from its two code
// signals, for logs without broadcast ionosphere parameters:
//   P1 = rho + c (dtr - dts + TGD) + I1,   P2 = rho + c (dtr - dts + gamma TGD) + gamma I1
//   I1 = (P2 - P1) / (gamma - 1) - c TGD            (IS-GPS-200 20.3.3.3.3.2-3, gamma = (f1/f2)^2)
// (the receiver's inter-frequency bias is common to all satellites and goes
// into the receiver clock), smoothed by a centred mean over a window
// because the code noise is amplified by 1 / (gamma - 1) and the delay
// changes slowly. GPS L1 C/A with L2C (C2L, C2S) only.
#pragma once

#include "wns/gnss/ephemeris.hpp"
#include "wns/gnss/rinex_obs.hpp"

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace wns::gnss {

struct DualFrequencyOptions {
  double window_s = 60.0;       ///< full width of the centred mean
  int min_samples = 20;         ///< fewer samples in the window: no estimate
  double min_delay_m = -5.0;    ///< samples outside [min, max] are rejected and counted
  double max_delay_m = 60.0;
};

class DualFrequencyIonosphere {
 public:
  DualFrequencyIonosphere(const ObsFile& obs, const std::vector<Ephemeris>& ephemerides,
                          const DualFrequencyOptions& options = DualFrequencyOptions());

  /// Smoothed L1 delay in m at t, nullopt when the window holds too few samples.
  std::optional<double> l1_delay_m(char system, int prn, const GpsTime& t) const;

  int samples() const { return samples_; }
  int rejected() const { return rejected_; }

 private:
  struct Sample {
    GpsTime t;
    double i1_m;
  };
  DualFrequencyOptions options_;
  std::map<std::pair<char, int>, std::vector<Sample>> series_;
  int samples_ = 0;
  int rejected_ = 0;
};

}  // namespace wns::gnss
