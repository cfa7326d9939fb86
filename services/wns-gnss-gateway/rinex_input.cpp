#include "rinex_input.hpp"

#include "wns/gnss/carrier_phase.hpp"
#include "wns/gnss/filter_epoch.hpp"
#include "wns/gnss/rinex_nav.hpp"
#include "wns/gnss/rinex_obs.hpp"
#include "wns/nav/geodesy.hpp"
#include "wns/service/log.hpp"

namespace wns::gnss_gateway {

using service::ConfigError;

void add_rinex_keys(service::Config& c) {
  c.add_string("rinex.obs", "", "RINEX observation file (2.10, 2.11, 3.0x)");
  c.add_string("rinex.nav", "", "RINEX navigation file with the broadcast ephemerides");
  c.add_string("rinex.systems", "GEC", "systems to use: every one the filter takes by default (G, E, C); e.g. G or GE");
  c.add_string("rinex.device_id", "device-000", "the wearer the receiver belongs to");
  c.add_double("rinex.elevation_mask_deg", 10.0, 0.0, 60.0, "deg", "satellites below are left out");
  c.add_bool("rinex.phase_differences", true,
             "each epoch carries its carrier phase differenced against the previous epoch (cycle slips tested)");
}

RinexEpochs load_rinex(const service::Config& c) {
  if (c.get_string("rinex.obs").empty() || c.get_string("rinex.nav").empty()) {
    throw ConfigError("rinex.obs and rinex.nav: both files are needed for input rinex");
  }
  const gnss::ObsFile obs = gnss::read_rinex_obs(c.get_string("rinex.obs"));
  const gnss::NavFile nav = gnss::read_rinex_nav(c.get_string("rinex.nav"));
  if (obs.epochs.empty()) throw ConfigError("rinex.obs: no observation epoch read from " + c.get_string("rinex.obs"));
  if (nav.ephemerides.empty()) throw ConfigError("rinex.nav: no ephemeris read from " + c.get_string("rinex.nav"));
  RinexEpochs out;
  for (const auto& e : obs.errors) service::log_warn(e.file + ":" + std::to_string(e.line) + ": " + e.message);
  for (const auto& e : nav.errors) service::log_warn(e.file + ":" + std::to_string(e.line) + ": " + e.message);
  out.file_errors = static_cast<int>(obs.errors.size() + nav.errors.size());
  gnss::MeasurementOptions m;
  m.systems = c.get_string("rinex.systems");
  gnss::FilterEpochOptions f;
  f.elevation_mask_rad = c.get_double("rinex.elevation_mask_deg") * nav::kDegToRad;
  // The approximate position for elevations and atmosphere models: the header's (else 0, 0, 0).
  nav::Geodetic approx = obs.header.has_approx_position ? nav::geodetic_from_ecef(obs.header.approx_position_ecef_m)
                                                        : nav::Geodetic{};
  const bool phase = c.get_bool("rinex.phase_differences");
  gnss::PhaseTracker tracker;
  for (const gnss::ObsEpoch& e : obs.epochs) {
    if (e.flag > 1) continue;
    const gnss::CandidateSet candidates = gnss::build_candidates(e, nav.ephemerides, m);
    const std::vector<gnss::PhaseStep> steps = tracker.update(candidates);  // every epoch, for the next one's
    gnss::FilterEpochResult r = gnss::filter_epoch(candidates, approx, nav.klobuchar_gps, nullptr, f);
    if (r.epoch.satellites.empty()) {
      ++out.unusable_epochs;
      continue;
    }
    if (phase)
      r.epoch.phase = gnss::tracked_phase_differences(tracker, candidates, steps, approx, nav.klobuchar_gps, f);
    out.gps_week = e.time.week;
    out.epochs.push_back(std::move(r.epoch));
  }
  return out;
}

}  // namespace wns::gnss_gateway
