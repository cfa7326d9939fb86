#include "wns/gnss/carrier_phase.hpp"

#include "wns/nav/constants.hpp"

#include <algorithm>
#include <cmath>

namespace wns::gnss {

std::string validate(const PhaseTrackerOptions& o) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(o.max_interval_s)) return "max_interval_s: must be > 0";
  if (!positive(o.doppler_floor_m)) return "doppler_floor_m: must be > 0";
  if (!non_negative(o.doppler_rate_mps)) return "doppler_rate_mps: must be >= 0";
  if (!positive(o.geometry_free_floor_m)) return "geometry_free_floor_m: must be > 0";
  if (!non_negative(o.geometry_free_rate_mps)) return "geometry_free_rate_mps: must be >= 0";
  if (!positive(o.phase_sigma_m)) return "phase_sigma_m: must be > 0";
  if (!non_negative(o.iono_rate_mps)) return "iono_rate_mps: must be >= 0";
  return std::string();
}

PhaseTracker::PhaseTracker(const PhaseTrackerOptions& options) : o_(options) {}

std::optional<PhaseTracker::Kept> PhaseTracker::kept_of(const Candidate& c, const GpsTime& t) {
  if (!c.first.has_phase || !(c.frequency_hz > 0.0)) return std::nullopt;
  Kept k;
  k.time = t;
  k.phase_m = c.first.phase_m;
  k.lli = c.first.phase_lli;
  k.has_doppler = c.has_doppler;
  k.doppler_hz = c.doppler_hz;
  k.wavelength_m = nav::kSpeedOfLight_mps / c.frequency_hz;
  if (c.ephemeris) {
    const Ephemeris& e = *c.ephemeris;
    k.ephemeris = {static_cast<int>(e.message), e.week, e.toe_sow_s, e.iode, e.af0_s};
  }
  k.r_sat_ecef_m = c.state.r_ecef_m;
  k.sat_clock_m = c.sat_clock_m;
  if (!c.other_signals.empty() && c.other_signals.front().has_phase) {
    k.has_second = true;
    k.second_band = c.other_signals.front().band;
    k.second_phase_m = c.other_signals.front().phase_m;
    k.second_frequency_hz = c.other_signals.front().frequency_hz;
  }
  return k;
}

long* PhaseTracker::failed_test(const Kept& before, const Kept& now, double dt_s) {
  if (now.lli & 1) return &counters_.loss_of_lock;
  if ((now.lli & 2) != (before.lli & 2)) return &counters_.half_cycle_changed;
  if (!(dt_s > 0.0 && dt_s <= o_.max_interval_s)) return &counters_.interval_too_long;
  if (now.ephemeris != before.ephemeris) return &counters_.ephemeris_changed;
  if (now.has_second && before.has_second && now.second_band == before.second_band) {
    const double jump = (now.phase_m - now.second_phase_m) - (before.phase_m - before.second_phase_m);
    if (std::abs(jump) > o_.geometry_free_floor_m + o_.geometry_free_rate_mps * dt_s)
      return &counters_.geometry_free_slips;
  }
  return nullptr;
}

std::vector<PhaseStep> PhaseTracker::update(const CandidateSet& cs) {
  previous_time_ = last_time_;
  last_time_ = cs.time;
  struct Pending {
    PhaseStep step;
    double dt_s = 0.0;
    bool has_doppler_residual = false;
    double doppler_residual_m = 0.0;
  };
  std::vector<Pending> pending;
  std::vector<double> residuals;
  std::map<Key, Kept> kept;
  for (std::size_t i = 0; i < cs.satellites.size(); ++i) {
    const Candidate& c = cs.satellites[i];
    const std::optional<Kept> now = kept_of(c, cs.time);
    if (!now) continue;
    const Key key{c.system, c.prn, static_cast<int>(c.band)};
    kept[key] = *now;
    const auto it = kept_.find(key);
    if (it == kept_.end()) continue;
    const Kept& before = it->second;
    const double dt = seconds_between(now->time, before.time);
    if (long* counter = failed_test(before, *now, dt)) {
      ++*counter;
      continue;
    }
    Pending p;
    p.step = PhaseStep{i, now->phase_m - before.phase_m, before.r_sat_ecef_m, before.sat_clock_m, false, 1.0};
    p.dt_s = dt;
    if (now->has_doppler && before.has_doppler) {
      // Doppler is positive when the range shrinks: d(phi) = -lambda (D0 + D1) / 2 dt.
      p.has_doppler_residual = true;
      p.doppler_residual_m = p.step.delta_m + now->wavelength_m * 0.5 * (before.doppler_hz + now->doppler_hz) * dt;
      residuals.push_back(p.doppler_residual_m);
    }
    if (now->has_second && before.has_second && now->second_band == before.second_band &&
        now->second_frequency_hz > 0.0 && now->second_frequency_hz != c.frequency_hz) {
      const double f1 = c.frequency_hz * c.frequency_hz;
      const double f2 = now->second_frequency_hz * now->second_frequency_hz;
      const double c1 = f1 / (f1 - f2);
      const double c2 = f2 / (f1 - f2);
      const double factor2 = c1 * c1 + c2 * c2;
      const double s2 = o_.phase_sigma_m * o_.phase_sigma_m;
      const double rate = o_.iono_rate_mps * dt;
      if (2.0 * factor2 * s2 < 2.0 * s2 + rate * rate) {
        p.step.ionosphere_free = true;
        p.step.delta_m = c1 * p.step.delta_m - c2 * (now->second_phase_m - before.second_phase_m);
        p.step.noise_factor = std::sqrt(factor2);
      }
    }
    pending.push_back(p);
  }
  kept_ = std::move(kept);
  double common = 0.0;
  if (residuals.size() >= 3) {
    std::nth_element(residuals.begin(), residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2),
                     residuals.end());
    common = residuals[residuals.size() / 2];
  }
  std::vector<PhaseStep> out;
  for (const Pending& p : pending) {
    if (p.has_doppler_residual) {
      if (std::abs(p.doppler_residual_m - common) > o_.doppler_floor_m + o_.doppler_rate_mps * p.dt_s) {
        ++counters_.doppler_slips;
        continue;
      }
    }
    ++counters_.differences;
    out.push_back(p.step);
  }
  return out;
}

}  // namespace wns::gnss
