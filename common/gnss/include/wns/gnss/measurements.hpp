// From a receiver epoch and the broadcast ephemerides to the satellites a
// single-frequency solution can use: the chosen code, Doppler and C/N0 of
// each satellite with its state at transmission.
#pragma once

#include "wns/gnss/ephemeris.hpp"
#include "wns/gnss/rinex_obs.hpp"

#include <string>
#include <vector>

namespace wns::gnss {

struct MeasurementOptions {
  std::string systems = "G";  ///< letters of the systems to use, e.g. "GE"
  EphemerisSelection selection;
};

/// The signal used per system: GPS/QZSS L1 C/A, Galileo E1, BeiDou B1I.
double signal_frequency_hz(char system);

struct Candidate {
  char system = 'G';
  int prn = 0;
  double pseudorange_m = 0.0;
  bool has_doppler = false;
  double doppler_hz = 0.0;
  double cn0_dbhz = 0.0;  ///< 0 when the file has none
  double frequency_hz = 0.0;
  const Ephemeris* ephemeris = nullptr;
  SatelliteState state;       ///< at transmission
  double sat_clock_m = 0.0;   ///< c (dt_sv - group delay of the signal)
};

struct CandidateSet {
  GpsTime time;
  std::vector<Candidate> satellites;
  int skipped_system = 0;
  int no_code = 0;
  int no_ephemeris = 0;
};

CandidateSet build_candidates(const ObsEpoch& epoch, const std::vector<Ephemeris>& ephemerides,
                              const MeasurementOptions& options);

}  // namespace wns::gnss
