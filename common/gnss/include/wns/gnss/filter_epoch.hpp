// A receiver epoch as the WNS/GPS filter takes it: every satellite above the
// mask with its state at transmission, its clock (with the group delay of
// the signal) and its modelled atmosphere (ionosphere: broadcast Klobuchar
// when the log has the parameters, else the dual-frequency estimate; the
// Saastamoinen troposphere) in extra_delay_m, at an approximate user position.
// Each system's codes are all on one band, the one most of its satellites
// have a code on in the epoch (ties: the preferred band): the filters hold
// one receiver clock per system, and a code on another band carries the
// receiver's inter-frequency bias of metres, for which they have no state.
// A satellite with no code on that band is left out and counted.
#pragma once

#include "wns/gnss/carrier_phase.hpp"
#include "wns/gnss/corrections.hpp"
#include "wns/gnss/iono_dual_frequency.hpp"
#include "wns/gnss/measurements.hpp"

#include <wns/nav/types.hpp>

namespace wns::gnss {

struct FilterEpochOptions {
  double elevation_mask_rad = 10.0 * 3.14159265358979323846 / 180.0;
  bool ionosphere = true;
  bool troposphere = true;
};

struct FilterEpochResult {
  wns::nav::GnssEpoch epoch;
  int below_mask = 0;
  int without_ionosphere = 0;  ///< kept, but no ionosphere model or estimate was available
  int off_reference_band = 0;  ///< left out: no code on its system's band of the epoch
};

/// A candidate's first band as the filters take it: code, Doppler as a
/// pseudorange rate, C/N0, satellite state and clock, with the elevation and
/// the modelled delays given.
wns::nav::SatelliteMeasurement satellite_measurement(const Candidate& c, double elevation_rad, double extra_delay_m);

/// The filters' phase differences of an epoch from the tracker's steps since
/// the epoch at `before` (t_before_s on the filter's clock): the satellites
/// above the mask, with their states and clocks at both epochs and the
/// modelled change of the troposphere (Saastamoinen) and of the ionosphere
/// (Klobuchar, an advance on the carrier), both seen from user_approx.
wns::nav::PhaseDifferences phase_differences(const CandidateSet& candidates, const std::vector<PhaseStep>& steps,
                                             const GpsTime& before, double t_before_s,
                                             const wns::nav::Geodetic& user_approx,
                                             const KlobucharParameters& klobuchar, const FilterEpochOptions& options);

/// The same against the tracker's previous epoch, on the time of week (the epochs' t_s): none when the
/// tracker has no previous epoch or `steps` (its last update) is empty.
wns::nav::PhaseDifferences tracked_phase_differences(const PhaseTracker& tracker, const CandidateSet& candidates,
                                                     const std::vector<PhaseStep>& steps,
                                                     const wns::nav::Geodetic& user_approx,
                                                     const KlobucharParameters& klobuchar,
                                                     const FilterEpochOptions& options);

FilterEpochResult filter_epoch(const CandidateSet& candidates, const wns::nav::Geodetic& user_approx,
                               const KlobucharParameters& klobuchar, const DualFrequencyIonosphere* dual_frequency,
                               const FilterEpochOptions& options);

}  // namespace wns::gnss
