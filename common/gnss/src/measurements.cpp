#include "wns/gnss/measurements.hpp"

namespace wns::gnss {

namespace {
constexpr double kC_mps = 299792458.0;
}

double signal_frequency_hz(char system) {
  switch (system) {
    case 'C': return 1561.098e6;  // B1I
    default: return 1575.42e6;    // GPS/QZSS L1, Galileo E1
  }
}

CandidateSet build_candidates(const ObsEpoch& epoch, const std::vector<Ephemeris>& ephemerides,
                              const MeasurementOptions& options) {
  CandidateSet out;
  out.time = epoch.time;
  for (const ObsSatellite& sat : epoch.satellites) {
    if (options.systems.find(sat.system) == std::string::npos) {
      ++out.skipped_system;
      continue;
    }
    const ObsValue* code = nullptr;
    const ObsValue* doppler = nullptr;
    const ObsValue* cn0 = nullptr;
    if (sat.system == 'C') {
      code = select_observation(sat, {"C2I", "C1I", "C2"});
      doppler = select_observation(sat, {"D2I", "D1I", "D2"});
      cn0 = select_observation(sat, {"S2I", "S1I", "S2"});
    } else if (sat.system == 'E') {
      code = select_observation(sat, {"C1C", "C1X", "C1B", "C1"});
      doppler = select_observation(sat, {"D1C", "D1X", "D1B", "D1"});
      cn0 = select_observation(sat, {"S1C", "S1X", "S1B", "S1"});
    } else {
      code = select_observation(sat, {"C1C", "C1"});
      doppler = select_observation(sat, {"D1C", "D1"});
      cn0 = select_observation(sat, {"S1C", "S1"});
    }
    if (!code || code->value <= 0.0) {
      ++out.no_code;
      continue;
    }
    const Ephemeris* eph = select_ephemeris(ephemerides, sat.system, sat.prn, epoch.time, options.selection);
    if (!eph) {
      ++out.no_ephemeris;
      continue;
    }
    Candidate c;
    c.system = sat.system;
    c.prn = sat.prn;
    c.pseudorange_m = code->value;
    c.frequency_hz = signal_frequency_hz(sat.system);
    if (doppler) {
      c.has_doppler = true;
      c.doppler_hz = doppler->value;
    }
    if (cn0) c.cn0_dbhz = cn0->value;
    c.ephemeris = eph;
    c.state = state_at_transmission(*eph, epoch.time, c.pseudorange_m);
    c.sat_clock_m = kC_mps * (c.state.clock_s - l1_group_delay_s(*eph));
    out.satellites.push_back(c);
  }
  return out;
}

}  // namespace wns::gnss
