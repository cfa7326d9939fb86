#include "wns/gnss/filter_epoch.hpp"
#include "wns/nav/constants.hpp"

#include <wns/nav/point_solver.hpp>
#include <wns/nav/range_model.hpp>

#include <cmath>
#include <map>
#include <optional>

namespace wns::gnss {

namespace {
constexpr double kL1_hz = 1575.42e6;

/// Per system, the band most of its candidates have a code on (first band or a further one); ties: the preferred.
std::map<char, Band> reference_bands(const CandidateSet& cs) {
  std::map<char, std::map<Band, int>> count;
  for (const Candidate& c : cs.satellites) {
    ++count[c.system][c.band];
    for (const SignalMeasurement& s : c.other_signals) ++count[c.system][s.band];
  }
  std::map<char, Band> out;
  for (const auto& [system, bands] : count) {
    const auto best = std::max_element(bands.begin(), bands.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second < b.second : band_info(a.first).rank > band_info(b.first).rank;
    });
    out[system] = best->first;
  }
  return out;
}

/// The candidate with its further code on band in place of its first band's, nullopt when it has none there
/// (a candidate whose first band is band is taken as it is, without a copy).
std::optional<Candidate> on_other_band(const Candidate& c, Band band) {
  for (const SignalMeasurement& s : c.other_signals) {
    if (s.band != band) continue;
    Candidate out = c;
    set_first_band(out, s);
    return out;
  }
  return std::nullopt;
}
}  // namespace

namespace {

/// Troposphere minus the ionosphere's advance on the carrier of frequency f_hz, as modelled.
double carrier_delay_m(const wns::nav::Geodetic& user, const wns::nav::LookAngle& look, double tow_s, double f_hz,
                       const KlobucharParameters& klobuchar, const FilterEpochOptions& o) {
  double delay = o.troposphere ? troposphere_delay_m(user, look.elevation_rad) : 0.0;
  if (o.ionosphere && klobuchar.valid) {
    const double scale = (kL1_hz / f_hz) * (kL1_hz / f_hz);
    delay -= scale * klobuchar_delay_m(klobuchar, user, look.azimuth_rad, look.elevation_rad, tow_s);
  }
  return delay;
}

}  // namespace

wns::nav::PhaseDifferences phase_differences(const CandidateSet& cs, const std::vector<PhaseStep>& steps,
                                             const GpsTime& before, double t_before_s, const wns::nav::Geodetic& user,
                                             const KlobucharParameters& klobuchar, const FilterEpochOptions& o) {
  wns::nav::PhaseDifferences out;
  out.t_before_s = t_before_s;
  const Eigen::Vector3d r_user = wns::nav::ecef_from_geodetic(user);
  const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(user);
  for (const PhaseStep& step : steps) {
    const Candidate& c = cs.satellites[step.candidate];
    const wns::nav::LookAngle now = wns::nav::look_angle(c.state.r_ecef_m, r_user, ned);
    if (now.elevation_rad < o.elevation_mask_rad) continue;
    const wns::nav::LookAngle then = wns::nav::look_angle(step.r_sat_before_ecef_m, r_user, ned);
    wns::nav::PhaseDifference d;
    d.prn = c.prn;
    d.system = c.system;
    d.delta_m = step.delta_m;
    d.r_sat_ecef_m = c.state.r_ecef_m;
    d.r_sat_before_ecef_m = step.r_sat_before_ecef_m;
    d.sat_clock_m = c.sat_clock_m;
    d.sat_clock_before_m = step.sat_clock_before_m;
    d.elevation_rad = now.elevation_rad;
    d.noise_factor = step.noise_factor;
    FilterEpochOptions model = o;
    model.ionosphere = o.ionosphere && !step.ionosphere_free;  // the combination has no ionosphere left
    d.delay_change_m = carrier_delay_m(user, now, cs.time.tow_s, c.frequency_hz, klobuchar, model) -
                       carrier_delay_m(user, then, before.tow_s, c.frequency_hz, klobuchar, model);
    out.satellites.push_back(d);
  }
  return out;
}

wns::nav::PhaseDifferences tracked_phase_differences(const PhaseTracker& tracker, const CandidateSet& cs,
                                                     const std::vector<PhaseStep>& steps,
                                                     const wns::nav::Geodetic& user,
                                                     const KlobucharParameters& klobuchar,
                                                     const FilterEpochOptions& o) {
  const std::optional<GpsTime> before = tracker.previous_time();
  if (!before || steps.empty()) return {};
  return phase_differences(cs, steps, *before, before->tow_s, user, klobuchar, o);
}

wns::nav::SatelliteMeasurement satellite_measurement(const Candidate& c, double elevation_rad, double extra_delay_m) {
  wns::nav::SatelliteMeasurement s;
  s.prn = c.prn;
  s.system = c.system;
  s.pseudorange_m = c.pseudorange_m;
  s.has_doppler = c.has_doppler;
  s.pseudorange_rate_mps = -nav::kSpeedOfLight_mps / c.frequency_hz * c.doppler_hz;
  s.cn0_dbhz = c.cn0_dbhz;
  s.r_sat_ecef_m = c.state.r_ecef_m;
  s.v_sat_ecef_mps = c.state.v_ecef_mps;
  s.sat_clock_m = c.sat_clock_m;
  s.elevation_rad = elevation_rad;
  s.extra_delay_m = extra_delay_m;
  return s;
}

FilterEpochResult filter_epoch(const CandidateSet& cs, const wns::nav::Geodetic& user,
                               const KlobucharParameters& klobuchar, const DualFrequencyIonosphere* dual_frequency,
                               const FilterEpochOptions& o) {
  FilterEpochResult out;
  out.epoch.t_s = cs.time.tow_s;
  const Eigen::Vector3d r_user = wns::nav::ecef_from_geodetic(user);
  const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(user);
  const std::map<char, Band> reference = reference_bands(cs);
  for (const Candidate& candidate : cs.satellites) {
    const Band band = reference.at(candidate.system);
    const std::optional<Candidate> moved = candidate.band == band ? std::nullopt : on_other_band(candidate, band);
    if (candidate.band != band && !moved) {
      ++out.off_reference_band;
      continue;
    }
    const Candidate& c = moved ? *moved : candidate;
    const wns::nav::RangeGeometry g = wns::nav::range_geometry(c.state.r_ecef_m, r_user);
    const Eigen::Vector3d u_ned = ned * (-g.los_sat_to_user);  // user to satellite
    const double el = -std::asin(u_ned.z());
    const double az = std::atan2(u_ned.y(), u_ned.x());
    if (el < o.elevation_mask_rad) {
      ++out.below_mask;
      continue;
    }
    double iono = 0.0;
    if (o.ionosphere) {
      const double scale = (kL1_hz / c.frequency_hz) * (kL1_hz / c.frequency_hz);
      const auto measured = dual_frequency ? dual_frequency->l1_delay_m(c.system, c.prn, cs.time) : std::nullopt;
      if (measured) {
        iono = scale * *measured;  // measured on 1575.42 MHz
      } else if (klobuchar.valid) {
        iono = scale * klobuchar_delay_m(klobuchar, user, az, el, cs.time.tow_s);
      } else {
        ++out.without_ionosphere;
      }
    }
    const double tropo = o.troposphere ? troposphere_delay_m(user, el) : 0.0;
    out.epoch.satellites.push_back(satellite_measurement(c, el, iono + tropo));
  }
  return out;
}

}  // namespace wns::gnss
