// Android raw GNSS measurements as written by Google's GnssLogger app
// (text log, one comma-separated record per line) turned into pseudoranges.
//
// Records: "# Raw,..." header comments give the column order of the Raw
// records (columns are mapped by NAME; the GnssLogger v1.4 order is used only
// when the log has no Raw header). Fix, Nav, Status and other records are
// skipped and counted per type. A Raw record with a field count other than
// its header's, or a non-numeric value in a field used here (unused columns
// are not read), is reported with file and line and dropped.
//
// Validity (GPS L1 C/A only; other constellations and signals are counted as
// skipped): State must have STATE_CODE_LOCK and STATE_TOW_DECODED,
// ReceivedSvTimeUncertaintyNanos at most the limit, Cn0DbHz and FullBiasNanos
// present. A failing measurement is dropped and counted, never repaired.
// Records with the same TimeNanos form one epoch; its time tag is the GPS
// time of reception (1)-(3).
//
// Pseudorange (Google, "Using GNSS Raw Measurements on Android Devices",
// white paper 2017, section 2.4; gps-measurement-tools ProcessGnssMeas.m):
//   (1) tRxGnss = TimeNanos + TimeOffsetNanos - (FullBiasNanos + BiasNanos)
//   (2) week    = floor(-FullBiasNanos / 604800e9)            (here: of TimeNanos - FullBiasNanos)
//   (3) tRx     = tRxGnss - week * 604800e9                   (time of week of reception)
//   (4) rho     = (tRx - ReceivedSvTimeNanos) * c             (+/- one week at a TOW roll-over)
// The receiver clock convention: FullBiasNanos and BiasNanos OF EACH EPOCH
// are used (not the first epoch's, as gps-measurement-tools does for RINEX-like
// continuous clocks). GnssLogger logs of duty-cycled chipsets re-estimate
// FullBiasNanos at every hardware clock discontinuity (the 2016 demo log
// changes it on almost every epoch), so a first-epoch bias would leave jumps
// of microseconds to seconds in the pseudoranges. With the per-epoch bias the
// epoch time tag is the receiver's own estimate of GPS time and most of the
// receiver clock offset is removed; what is left (the error of that estimate,
// typically tens of ns) stays in the pseudoranges for the solver's clock
// parameter. Nothing is subtracted beyond what the log states.
//
// The large parts of (1)-(3) are done in int64 nanoseconds (TimeNanos,
// FullBiasNanos and ReceivedSvTimeNanos need 60+ bits); only the sub-ns
// fractional terms TimeOffsetNanos and BiasNanos are doubles.
#pragma once

#include "wns/gnss/diagnostics.hpp"
#include "wns/gnss/gnss_time.hpp"
#include "wns/gnss/rinex_obs.hpp"

#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace wns::gnss {

/// Android GnssMeasurement.getState() bits (android.location.GnssMeasurement).
constexpr int kAndroidStateCodeLock = 0x1;    ///< STATE_CODE_LOCK
constexpr int kAndroidStateTowDecoded = 0x8;  ///< STATE_TOW_DECODED: ReceivedSvTimeNanos is the full GPS time of week

/// ConstellationType (android.location.GnssStatus).
constexpr int kAndroidConstellationGps = 1;
/// AccumulatedDeltaRangeState bits (android.location.GnssMeasurement ADR_STATE_*).
constexpr int kAndroidAdrValid = 1;
constexpr int kAndroidAdrReset = 2;
constexpr int kAndroidAdrCycleSlip = 4;
constexpr int kAndroidAdrHalfCycleResolved = 8;
constexpr int kAndroidAdrHalfCycleReported = 16;

struct AndroidRawOptions {
  double max_sv_time_uncertainty_ns = 500.0;  ///< ReceivedSvTimeUncertaintyNanos above this: dropped (500 ns = 150 m)
  double max_travel_time_s = 0.5;             ///< rho / c outside (0, this): dropped as implausible (GPS: 64-90 ms)
};

/// One Raw record, the fields the pseudorange needs. Empty optional fields
/// keep their has_ flag false.
struct AndroidRaw {
  long line = 0;
  std::int64_t time_nanos = 0;
  double time_offset_nanos = 0.0;
  bool has_full_bias = false;
  std::int64_t full_bias_nanos = 0;
  bool has_bias = false;
  double bias_nanos = 0.0;
  int clock_discontinuity_count = 0;
  int svid = 0;
  int state = 0;
  std::int64_t received_sv_time_nanos = 0;
  double received_sv_time_uncertainty_nanos = 0.0;
  bool has_cn0 = false;
  double cn0_dbhz = 0.0;
  bool has_pseudorange_rate = false;
  double pseudorange_rate_mps = 0.0;
  bool has_carrier_frequency = false;
  double carrier_frequency_hz = 0.0;
  int constellation = 0;
  int adr_state = 0;  ///< AccumulatedDeltaRangeState (kAndroidAdr* bits), 0 when empty
  bool has_adr = false;
  double adr_m = 0.0;  ///< AccumulatedDeltaRangeMeters: the carrier phase in metres, the sign of the pseudorange
};

/// Reception time and pseudorange of one record by (1)-(4); ok false when
/// FullBiasNanos is missing or not negative.
struct AndroidPseudorange {
  bool ok = false;
  GpsTime reception;           ///< GPS time of reception, (1)-(3) without TimeOffsetNanos (common to the epoch)
  double pseudorange_m = 0.0;  ///< (4), with TimeOffsetNanos
  bool week_rollover = false;  ///< (4) needed a +/- one week correction
};
/// Not ok without a negative FullBiasNanos, or when the reception time is not a GPS time (week outside
/// [0, 9999]) or BiasNanos is a second or more.
AndroidPseudorange android_pseudorange(const AndroidRaw& raw);

struct AndroidDecodeCounters {
  long lines = 0;
  long comment_lines = 0;
  long raw_records = 0;                         ///< Raw lines that parsed
  std::map<std::string, long> skipped_records;  ///< other record types (Fix, Nav, Status ...) by name
  long malformed_lines = 0;                     ///< wrong field count, non-numeric or missing required field
  long raw_without_header_columns = 0;          ///< Raw lines after a Raw header lacking a required column
  long epochs = 0;                              ///< observation epochs output
  long clock_discontinuities = 0;               ///< HardwareClockDiscontinuityCount changes between epochs
  // Measurements dropped, by reason (each measurement counted once, first reason in this order).
  long skipped_constellation = 0;        ///< not GPS (ConstellationType != 1)
  long skipped_not_l1 = 0;               ///< CarrierFrequencyHz given and not GPS L1
  long dropped_no_full_bias = 0;         ///< FullBiasNanos empty or not negative
  long dropped_no_code_lock = 0;         ///< State bit 0 clear
  long dropped_tow_not_decoded = 0;      ///< State bit 3 clear
  long dropped_sv_time_uncertainty = 0;  ///< ReceivedSvTimeUncertaintyNanos above the limit
  long dropped_no_cn0 = 0;               ///< Cn0DbHz empty
  long dropped_implausible_range = 0;    ///< travel time outside (0, max_travel_time_s), or no GPS time of reception
  long dropped_clock_mismatch = 0;       ///< clock fields differ from the first record of the same TimeNanos
  long dropped_duplicate = 0;            ///< same satellite twice in one epoch (the first is kept)
  long dropped_epoch_out_of_order = 0;   ///< TimeNanos not after the previous epoch's
  long bias_nanos_missing = 0;           ///< BiasNanos empty: taken as 0 (the API's value when hasBiasNanos() is false)
  long week_rollovers = 0;               ///< pseudoranges corrected by one week at a TOW roll-over
  long measurements_used = 0;            ///< pseudoranges written to the epochs
};

struct AndroidLog {
  ObsFile obs;  ///< GPS L1 C/A: C1C (m), D1C (Hz), S1C (dB-Hz)
  AndroidDecodeCounters counters;
  std::vector<ParseError> errors;  ///< malformed lines and header problems, with line numbers
};

/// The Raw column names of GnssLogger v1.4, used when the log has no "# Raw," header.
const std::vector<std::string>& android_raw_v14_columns();

AndroidLog parse_android_log(std::istream& in, const std::string& name, const AndroidRawOptions& options = {});
/// Reads a file; an unreadable file gives one error and no epochs.
AndroidLog read_android_log(const std::string& path, const AndroidRawOptions& options = {});

}  // namespace wns::gnss
