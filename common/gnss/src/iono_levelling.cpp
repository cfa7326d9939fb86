#include "wns/gnss/iono_levelling.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

double k_of(double frequency_hz) {
  const double r = band_info(Band::kGpsL1).frequency_hz / frequency_hz;
  return r * r;
}

}  // namespace

std::string validate(const LevellingOptions& o) {
  if (!(o.max_gap_s > 0.0)) return "max_gap_s: must be > 0";
  if (!(o.slip_threshold_m > 0.0)) return "slip_threshold_m: must be > 0";
  if (!(o.code_gf_sigma_m > 0.0)) return "code_gf_sigma_m: must be > 0";
  if (!(o.floor_m >= 0.0)) return "floor_m: must be >= 0";
  return std::string();
}

void IonosphereLevelling::apply(CandidateSet& cs) {
  for (Candidate& c : cs.satellites) {
    const auto key = std::make_pair(c.system, c.prn);
    if (c.other_signals.empty() || !c.first.has_phase || !c.other_signals.front().has_phase) {
      arcs_.erase(key);
      continue;
    }
    const SignalMeasurement& a = c.first;
    const SignalMeasurement& b = c.other_signals.front();
    const double dk = k_of(b.frequency_hz) - k_of(a.frequency_hz);
    const double gp = (b.pseudorange_m + b.sat_clock_m) - (a.pseudorange_m + a.sat_clock_m);  // (L1)
    const double gl = a.phase_m - b.phase_m;                                                  // (L2)
    auto it = arcs_.find(key);
    if (it != arcs_.end()) {
      const Arc& arc = it->second;
      const bool flagged = (a.phase_lli & 1) != 0 || (b.phase_lli & 1) != 0;
      const bool stepped = std::abs(gl - arc.last_gl_m) > o_.slip_threshold_m;
      const bool gap = seconds_between(cs.time, arc.last) > o_.max_gap_s || seconds_between(cs.time, arc.last) <= 0.0;
      if (flagged || stepped) ++slips_;
      if (flagged || stepped || gap || arc.a != a.band || arc.b != b.band) {
        arcs_.erase(it);
        it = arcs_.end();
      }
    }
    if (it == arcs_.end()) {
      it = arcs_.emplace(key, Arc{a.band, b.band, cs.time, gl, 0.0, 0}).first;
      ++arcs_started_;
    }
    Arc& arc = it->second;
    arc.last = cs.time;
    arc.last_gl_m = gl;
    arc.sum_m += gp - gl;
    ++arc.n;
    // (L3) and its sigma.
    c.has_levelled_iono = true;
    c.levelled_iono_m = (gl + arc.sum_m / arc.n) / dk;
    c.levelled_iono_sigma_m =
        std::sqrt(o_.code_gf_sigma_m * o_.code_gf_sigma_m / (arc.n * dk * dk) + o_.floor_m * o_.floor_m);
  }
}

}  // namespace wns::gnss
