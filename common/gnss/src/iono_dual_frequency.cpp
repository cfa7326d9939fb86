#include "wns/gnss/iono_dual_frequency.hpp"

namespace wns::gnss {

namespace {
constexpr double kC_mps = 299792458.0;
constexpr double kL1_hz = 1575.42e6;
constexpr double kL2_hz = 1227.60e6;
}  // namespace

DualFrequencyIonosphere::DualFrequencyIonosphere(const ObsFile& obs, const std::vector<Ephemeris>& ephemerides,
                                                 const DualFrequencyOptions& options)
    : options_(options) {
  const double gamma = (kL1_hz / kL2_hz) * (kL1_hz / kL2_hz);
  for (const ObsEpoch& e : obs.epochs) {
    for (const ObsSatellite& s : e.satellites) {
      if (s.system != 'G') continue;
      const ObsValue* p1 = select_observation(s, {"C1C"});
      const ObsValue* p2 = select_observation(s, {"C2L", "C2S", "C2X"});
      if (!p1 || !p2 || p1->value <= 0.0 || p2->value <= 0.0) continue;
      const Ephemeris* eph = select_ephemeris(ephemerides, s.system, s.prn, e.time);
      if (!eph) continue;
      const double i1_m = (p2->value - p1->value) / (gamma - 1.0) - kC_mps * eph->tgd_s;
      if (i1_m < options_.min_delay_m || i1_m > options_.max_delay_m) {
        ++rejected_;
        continue;
      }
      series_[{s.system, s.prn}].push_back(Sample{e.time, i1_m});
      ++samples_;
    }
  }
}

std::optional<double> DualFrequencyIonosphere::l1_delay_m(char system, int prn, const GpsTime& t) const {
  const auto it = series_.find({system, prn});
  if (it == series_.end()) return std::nullopt;
  double sum = 0.0;
  int n = 0;
  for (const Sample& s : it->second) {
    if (std::abs(seconds_between(s.t, t)) <= 0.5 * options_.window_s) {
      sum += s.i1_m;
      ++n;
    }
  }
  if (n < options_.min_samples) return std::nullopt;
  return sum / n;
}

}  // namespace wns::gnss
