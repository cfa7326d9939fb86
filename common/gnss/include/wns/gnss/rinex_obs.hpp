// RINEX observation files, versions 2.10/2.11 and 3.0x.
//
// Observation codes are kept as the file spells them ("C1", "P2" in
// version 2; "C1C", "D1C", "S1C" in version 3); select_observation() takes
// a preference list. Event records (flags 2-5) are returned with their
// text; flag 4 header records that redefine the observation types are
// applied; flag 6 (cycle slip) records are read and not returned as epochs.
#pragma once

#include "wns/gnss/diagnostics.hpp"
#include "wns/gnss/gnss_time.hpp"

#include <Eigen/Core>

#include <functional>
#include <initializer_list>
#include <istream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace wns::gnss {

struct ObsValue {
  std::string code;    ///< observation code as in the header
  double value = 0.0;  ///< m for code, cycles for phase, Hz for Doppler, dB-Hz (or file unit) for strength
  int lli = 0;         ///< loss-of-lock indicator, 0 when blank
  int ssi = 0;         ///< signal strength indicator 1-9, 0 when blank
};

struct ObsSatellite {
  char system = 'G';  ///< G, R, E, C, J, S, I
  int prn = 0;
  std::vector<ObsValue> values;  ///< only the fields present in the file

  const ObsValue* find(std::string_view code) const;
};

/// The first code of the list the satellite has.
const ObsValue* select_observation(const ObsSatellite& sat, std::initializer_list<const char*> codes);

struct ObsEpoch {
  GpsTime time;                   ///< receiver time, GPS time scale
  int flag = 0;                   ///< 0 OK, 1 power failure before this epoch
  double receiver_clock_s = 0.0;  ///< optional receiver clock offset field, 0 when blank
  /// The receiver says its clock (bias and drift) is not continuous with its previous epoch's: RINEX epoch
  /// flag 1 (power failure), Android HardwareClockDiscontinuityCount changed.
  bool receiver_clock_reset = false;
  long line = 0;  ///< line of the epoch record
  std::vector<ObsSatellite> satellites;
};

/// An event record: flags 2 (start moving), 3 (new occupation), 4 (header
/// information), 5 (external event), 6 (cycle slips).
struct ObsEvent {
  int flag = 0;
  bool has_time = false;
  GpsTime time;
  long line = 0;
  std::vector<std::string> records;  ///< the special records (or cycle slip lines) as read
};

struct ObsHeader {
  double version = 0.0;
  char file_system = 'G';  ///< 'G', 'R', 'E', 'M' (mixed) ...
  std::string marker_name;
  std::string receiver_type;
  bool has_approx_position = false;
  Eigen::Vector3d approx_position_ecef_m = Eigen::Vector3d::Zero();
  double interval_s = 0.0;
  std::string time_system = "GPS";
  std::string signal_strength_unit;                    ///< "DBHZ" when the file says so
  std::map<char, std::vector<std::string>> obs_types;  ///< per system letter (version 2: same list under every letter)
  std::vector<std::string> comments;
};

/// What the reader rejected, by kind (each also in ObsFile::errors with its line).
struct ObsDecodeCounters {
  int unknown_codes = 0;  ///< header observation codes that are no code of their system (kept, never used)
  int bad_lli = 0;        ///< loss-of-lock indicators other than blank or 0-7 (the value is dropped)
  int bad_ssi = 0;        ///< signal strength indicators other than blank or 0-9 (the value is dropped)
};

struct ObsFile {
  ObsHeader header;
  ObsDecodeCounters counters;
  std::vector<ObsEpoch> epochs;
  std::vector<ObsEvent> events;
  std::vector<ParseError> errors;
  std::vector<std::string> comments_in_body;  ///< COMMENT lines between epochs
};

ObsFile parse_rinex_obs(std::istream& in, const std::string& file_name);
/// Reads a file; an unreadable file gives one error and no epochs.
ObsFile read_rinex_obs(const std::string& path);

/// Receives each observation epoch as soon as it is complete, in file order,
/// with the header read before it.
using ObsEpochSink = std::function<void(const ObsHeader&, ObsEpoch&&)>;

/// The same reading, epoch by epoch: header, events, comments and errors are
/// returned, the epochs go to the sink and are not kept (a long file is
/// processed in the memory of one epoch).
ObsFile stream_rinex_obs(std::istream& in, const std::string& file_name, const ObsEpochSink& sink);
ObsFile stream_rinex_obs(const std::string& path, const ObsEpochSink& sink);

}  // namespace wns::gnss
