#include "wns/gnss/measurements.hpp"

#include "wns/gnss/group_delay.hpp"
#include "wns/nav/constants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace wns::gnss {

namespace {

struct PickedCode {
  const BandInfo* band = nullptr;
  char attribute = 0;
  const ObsValue* code = nullptr;
  int preference = 0;  ///< index of the attribute in the band's list
};

bool allowed(const MeasurementOptions& o, Band b) {
  return o.bands.empty() || std::find(o.bands.begin(), o.bands.end(), b) != o.bands.end();
}

// One code per band: the attribute first in the band's preference list; bands in rank order.
std::vector<PickedCode> pick_codes(const ObsSatellite& sat, const MeasurementOptions& o) {
  std::vector<PickedCode> picked;
  picked.reserve(4);
  for (const ObsValue& v : sat.values) {
    if (v.code.empty() || (v.code[0] != 'C' && v.code[0] != 'P')) continue;
    const ObsCode c = parse_obs_code(sat.system, v.code);
    if (c.kind != ObsCode::Kind::kSignal || c.type != 'C' || !allowed(o, c.band)) continue;
    const BandInfo& b = band_info(c.band);
    const int pref = static_cast<int>(std::strchr(b.attributes, c.attribute) - b.attributes);
    auto it = std::find_if(picked.begin(), picked.end(), [&](const PickedCode& p) { return p.band == &b; });
    if (it == picked.end()) {
      picked.push_back(PickedCode{&b, c.attribute, &v, pref});
    } else if (pref < it->preference) {
      *it = PickedCode{&b, c.attribute, &v, pref};
    }
  }
  std::sort(picked.begin(), picked.end(),
            [](const PickedCode& a, const PickedCode& b) { return a.band->rank < b.band->rank; });
  return picked;
}

// The Doppler or strength of the same signal: the code's first letter replaced (P1 -> D1).
const ObsValue* companion(const ObsSatellite& sat, const std::string& code, char type) {
  char c[8];
  if (code.empty() || code.size() > sizeof c) return nullptr;
  code.copy(c, code.size());
  c[0] = type;
  return sat.find(std::string_view(c, code.size()));
}

bool plausible(const ObsValue& v, const ObsSatellite& sat, CandidateSet& out) {
  if (v.value >= kMinPseudorange_m && v.value <= kMaxPseudorange_m) return true;
  ++out.rejected_codes;
  char buf[128];
  std::snprintf(buf, sizeof buf, "%c%02d %s %.3f m outside [%.0f, %.0f] m; code rejected", sat.system, sat.prn,
                v.code.c_str(), v.value, kMinPseudorange_m, kMaxPseudorange_m);
  out.warnings.push_back(buf);
  return false;
}

SignalMeasurement measurement_of(const ObsSatellite& sat, const PickedCode& p, const Ephemeris& eph, double clock_s) {
  SignalMeasurement m;
  m.band = p.band->band;
  m.code = p.code->code;
  m.attribute = p.attribute;
  m.frequency_hz = p.band->frequency_hz;
  m.pseudorange_m = p.code->value;
  if (const ObsValue* d = companion(sat, m.code, 'D')) {
    m.has_doppler = true;
    m.doppler_hz = d->value;
  }
  if (const ObsValue* s = companion(sat, m.code, 'S')) m.cn0_dbhz = s->value;
  if (const ObsValue* l = companion(sat, m.code, 'L'); l && l->value != 0.0) {
    m.has_phase = true;
    m.phase_m = l->value * nav::kSpeedOfLight_mps / m.frequency_hz;
    m.phase_lli = l->lli;
  }
  m.sat_clock_m = nav::kSpeedOfLight_mps * (clock_s - signal_group_delay_s(eph, m.band, m.attribute));
  return m;
}

}  // namespace

MeasurementOptions every_signal() {
  MeasurementOptions o;
  o.systems = "GECJ";
  o.max_frequencies = 0;
  return o;
}

std::string validate(const MeasurementOptions& o) {
  if (o.systems.empty()) return "systems: empty";
  for (char s : o.systems) {
    if (std::string("GECJ").find(s) == std::string::npos)
      return std::string("systems: '") + s + "' has no broadcast orbit decoder (G, E, C, J)";
  }
  if (o.max_frequencies < 0) return "max_frequencies: must be >= 0 (0: every band)";
  return std::string();
}

double signal_frequency_hz(char system) {
  switch (system) {
    case 'C': return band_info(Band::kBdsB1I).frequency_hz;
    default: return band_info(Band::kGpsL1).frequency_hz;  // GPS/QZSS L1, Galileo E1
  }
}

void set_first_band(Candidate& c, const SignalMeasurement& s) {
  c.band = s.band;
  c.code = s.code;
  c.pseudorange_m = s.pseudorange_m;
  c.has_doppler = s.has_doppler;
  c.doppler_hz = s.doppler_hz;
  c.cn0_dbhz = s.cn0_dbhz;
  c.frequency_hz = s.frequency_hz;
  c.sat_clock_m = s.sat_clock_m;
  c.first = s;
}

CandidateSet build_candidates(const ObsEpoch& epoch, const std::vector<Ephemeris>& ephemerides,
                              const MeasurementOptions& options) {
  CandidateSet out;
  out.time = epoch.time;
  out.satellites.reserve(epoch.satellites.size());
  for (const ObsSatellite& sat : epoch.satellites) {
    if (options.systems.find(sat.system) == std::string::npos) {
      ++out.skipped_system;
      continue;
    }
    const Ephemeris* eph = nullptr;
    std::vector<PickedCode> codes = pick_codes(sat, options);
    if (!codes.empty()) eph = select_ephemeris(ephemerides, sat.system, sat.prn, epoch.time, options.selection);
    std::vector<PickedCode> usable;
    usable.reserve(codes.size());
    for (const PickedCode& p : codes) {
      if (!plausible(*p.code, sat, out)) continue;
      if (eph && !signal_healthy(*eph, p.band->band)) {
        ++out.unhealthy_signals;
        continue;
      }
      if (options.max_frequencies == 0 || static_cast<int>(usable.size()) < options.max_frequencies)
        usable.push_back(p);
    }
    if (usable.empty()) {
      ++out.no_code;
      continue;
    }
    if (!eph) {
      ++out.no_ephemeris;
      continue;
    }
    Candidate c;
    c.system = sat.system;
    c.prn = sat.prn;
    c.ephemeris = eph;
    c.state = state_at_transmission(*eph, epoch.time, usable.front().code->value);
    set_first_band(c, measurement_of(sat, usable.front(), *eph, c.state.clock_s));
    c.other_signals.reserve(usable.size() - 1);
    for (std::size_t k = 1; k < usable.size(); ++k)
      c.other_signals.push_back(measurement_of(sat, usable[k], *eph, c.state.clock_s));
    out.satellites.push_back(std::move(c));
  }
  return out;
}

}  // namespace wns::gnss
