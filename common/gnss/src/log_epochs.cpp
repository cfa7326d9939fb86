#include "wns/gnss/log_epochs.hpp"

#include "wns/gnss/filter_epoch.hpp"
#include "wns/gnss/iono_dual_frequency.hpp"
#include "wns/gnss/spp_fde.hpp"

#include <wns/nav/geodesy.hpp>

#include <cmath>
#include <set>

namespace wns::gnss {

std::vector<std::string> LogEpochOptions::validate(const std::string& prefix) const {
  std::vector<std::string> out;
  if (systems.empty()) out.push_back(prefix + ".systems: empty");
  for (char c : systems) {
    if (c != 'G' && c != 'E' && c != 'C')
      out.push_back(prefix + ".systems: unsupported system '" + std::string(1, c) + "' (G, E, C)");
  }
  if (!(elevation_mask_deg >= 0.0 && elevation_mask_deg < 90.0))
    out.push_back(prefix + ".elevation_mask_deg: not an angle in [0, 90) deg");
  return out;
}

namespace {

CandidateSet corrected_for_spp(CandidateSet cs, const DualFrequencyIonosphere& dfi) {
  for (Candidate& c : cs.satellites) {
    if (const auto i = dfi.l1_delay_m(c.system, c.prn, cs.time)) c.pseudorange_m -= *i;
  }
  return cs;
}

void note_sources(const UbxLog& log, const NavFile& nav, const DualFrequencyIonosphere& dfi, const LogEpochOptions& o,
                  LogEpochs& out) {
  std::set<char> with_eph;
  for (const Ephemeris& e : log.ephemerides) with_eph.insert(e.system);
  for (char s : o.systems) {
    if (!with_eph.count(s))
      out.notes.push_back(std::string("no ") + s + " ephemeris decoded from the log; " + s +
                          " satellites are not used");
  }
  if (out.dual_frequency_ionosphere) {
    out.notes.push_back(
        "ionosphere: L1 delay from the code pairs GPS L1 C/A - L2C, Galileo E1 - E5a and BeiDou B1C - B2a (" +
        std::to_string(dfi.samples()) + " samples, 60 s mean)" +
        (nav.klobuchar_gps.valid ? "" : "; the log has no Klobuchar parameters"));
  } else if (nav.klobuchar_gps.valid) {
    out.notes.push_back("ionosphere: broadcast Klobuchar");
  } else {
    out.notes.push_back("ionosphere: not modelled (no Klobuchar parameters and no second frequency)");
  }
}

}  // namespace

LogEpochs prepare_log_epochs(const UbxLog& log, const LogEpochOptions& o) {
  LogEpochs out;
  const ObsFile obs = obs_file_from_ubx(log);
  const NavFile nav = nav_file_from_ubx(log);
  const DualFrequencyIonosphere dfi(obs, nav.ephemerides);
  out.dual_frequency_ionosphere = dfi.samples() > 0;
  out.counters.ionosphere_samples = dfi.samples();
  out.counters.ionosphere_samples_rejected = dfi.rejected();
  note_sources(log, nav, dfi, o, out);
  const DualFrequencyIonosphere* measured = out.dual_frequency_ionosphere ? &dfi : nullptr;

  MeasurementOptions mopt;
  mopt.systems = o.systems;
  SppFdeOptions sopt;
  sopt.elevation_mask_rad = o.elevation_mask_deg * wns::nav::kDegToRad;
  sopt.ionosphere = measured == nullptr;
  FilterEpochOptions fopt;
  fopt.elevation_mask_rad = sopt.elevation_mask_rad;
  Eigen::Vector3d guess = Eigen::Vector3d::Zero();
  bool has_position = false;
  PhaseTracker tracker;
  for (const ObsEpoch& e : obs.epochs) {
    LogEpoch le;
    le.time = e.time;
    const CandidateSet cs = build_candidates(e, nav.ephemerides, mopt);
    const std::vector<PhaseStep> steps = tracker.update(cs);  // every epoch, for the next one's differences
    const SppFdeResult s = solve_spp_fde(measured ? corrected_for_spp(cs, dfi) : cs, nav.klobuchar_gps, guess, sopt);
    if (s.ok && (s.chi2_passed || s.chi2_threshold <= 0.0)) {
      le.has_fix = true;
      le.fix = LogFix{e.time, s.r_ecef_m, s.clock_bias_m.size() ? s.clock_bias_m(0) : 0.0};
      guess = s.r_ecef_m;
      has_position = true;
    } else {
      ++out.counters.spp_failures;
    }
    if (has_position) {
      FilterEpochResult fe = filter_epoch(cs, wns::nav::geodetic_from_ecef(guess), nav.klobuchar_gps, measured, fopt);
      out.counters.below_mask += fe.below_mask;
      out.counters.without_ionosphere += fe.without_ionosphere;
      out.counters.off_reference_band += fe.off_reference_band;
      le.usable = !fe.epoch.satellites.empty();
      le.epoch = std::move(fe.epoch);
      if (o.phase_differences) {
        le.epoch.phase =
            tracked_phase_differences(tracker, cs, steps, wns::nav::geodetic_from_ecef(guess), nav.klobuchar_gps, fopt);
      }
    }
    out.epochs.push_back(std::move(le));
  }
  out.counters.phase_tracker = tracker.counters();
  if (out.counters.off_reference_band > 0)
    out.notes.push_back(std::to_string(out.counters.off_reference_band) +
                        " satellite-epochs left out: no code on their system's band of the epoch (a receiver "
                        "inter-frequency bias the filter has no state for)");
  return out;
}

}  // namespace wns::gnss
