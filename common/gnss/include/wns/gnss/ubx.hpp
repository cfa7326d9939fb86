// u-blox UBX binary protocol: framing with the 8-bit Fletcher checksum,
// RXM-RAWX raw measurements and NAV-PVT (u-blox 8/9 interface descriptions).
// Bytes outside frames (interleaved NMEA, noise) are skipped and counted.
#pragma once

#include "wns/gnss/diagnostics.hpp"
#include "wns/gnss/gnss_time.hpp"
#include "wns/gnss/rinex_obs.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace wns::gnss {

struct UbxFrame {
  std::uint8_t msg_class = 0;
  std::uint8_t msg_id = 0;
  long offset = 0;  ///< byte offset of the sync characters
  std::vector<std::uint8_t> payload;
};

struct UbxStream {
  std::vector<UbxFrame> frames;
  long bytes_outside_frames = 0;
  std::vector<ParseError> errors;  ///< line = byte offset
};

/// Splits a byte stream into checked frames (UbxFramer over the whole of it);
/// a frame with a bad checksum or cut by the end of the data is reported and
/// dropped, and the search for the next frame resumes one byte after its sync
/// characters.
UbxStream split_ubx(const std::vector<std::uint8_t>& bytes, const std::string& name);
UbxStream read_ubx(const std::string& path);

/// Frames of a UBX byte stream that arrives in pieces (a serial port, a TCP
/// stream): the same checks as split_ubx, with an incomplete frame at the end
/// of a piece kept for the next. Offsets count from the stream's first byte.
class UbxFramer {
 public:
  explicit UbxFramer(std::string name) : name_(std::move(name)) {}

  /// Appends n bytes and returns the frames they complete, in order; bad
  /// frames go to errors() and the search resumes one byte after their sync.
  std::vector<UbxFrame> feed(const std::uint8_t* data, std::size_t n);
  /// The end of the stream: an incomplete frame still held is reported (and counted) as cut.
  void finish();

  long bytes_outside_frames() const { return outside_; }
  /// Errors since the last take_errors().
  std::vector<ParseError> take_errors() { return std::move(errors_); }
  int bad_frames() const { return bad_frames_; }

 private:
  std::string name_;
  std::vector<std::uint8_t> pending_;
  long pending_offset_ = 0;  ///< stream offset of pending_[0]
  long outside_ = 0;
  int bad_frames_ = 0;
  std::vector<ParseError> errors_;
};

/// The message classes and ids the decoders read (u-blox F9 interface description).
constexpr std::uint8_t kUbxClassNav = 0x01;
constexpr std::uint8_t kUbxIdNavPvt = 0x07;
constexpr std::uint8_t kUbxClassRxm = 0x02;
constexpr std::uint8_t kUbxIdRxmSfrbx = 0x13;
constexpr std::uint8_t kUbxIdRxmRawx = 0x15;

/// The RINEX system letter of a UBX gnssId (G, S, E, C, J, R), '?' when unknown.
char ubx_system_of(int gnss_id);

/// Fletcher checksum over class, id, length and payload (UBX protocol 3.4).
void ubx_checksum(const std::uint8_t* data, std::size_t n, std::uint8_t& ck_a, std::uint8_t& ck_b);

struct RawxMeasurement {
  char system = 'G';          ///< from gnssId: 0 G, 1 S, 2 E, 3 C, 5 J, 6 R
  int prn = 0;                ///< svId
  int signal_id = 0;          ///< sigId
  int glonass_frequency = 0;  ///< freqId - 7
  double pseudorange_m = 0.0;
  double carrier_phase_cycles = 0.0;
  double doppler_hz = 0.0;
  double cn0_dbhz = 0.0;
  double lock_time_s = 0.0;
  double pseudorange_sigma_m = 0.0;         ///< 0.01 * 2^n
  double carrier_phase_sigma_cycles = 0.0;  ///< cpStdev: 0.004 * n cycles
  bool pseudorange_valid = false;           ///< trkStat bit 0
  bool carrier_phase_valid = false;         ///< trkStat bit 1
  bool half_cycle_valid = false;            ///< trkStat bit 2
  bool half_cycle_subtracted = false;       ///< trkStat bit 3: half a cycle taken off the phase
};

struct RawxEpoch {
  GpsTime time;  ///< receiver time (rcvTow, week)
  int leap_seconds = 0;
  bool leap_seconds_valid = false;
  bool clock_reset = false;
  std::vector<RawxMeasurement> measurements;
};

struct NavPvt {
  std::uint32_t itow_ms = 0;
  CalendarTime utc;
  int fix_type = 0;  ///< 0 none, 2 2D, 3 3D, ...
  bool gnss_fix_ok = false;
  int satellites = 0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height_m = 0.0;  ///< above the ellipsoid
  double h_acc_m = 0.0;
  double v_acc_m = 0.0;
  double vel_ned_mps[3] = {0.0, 0.0, 0.0};
};

/// Decoders of one payload; false with the reason in error when the length does not fit.
bool decode_rawx(const UbxFrame& f, RawxEpoch& out, std::string& error);
bool decode_nav_pvt(const UbxFrame& f, NavPvt& out, std::string& error);

/// RINEX-style observation codes of a RAWX signal ("1C", "2L", "7Q" ...), empty when unknown.
std::string rawx_signal_code(char system, int signal_id);

/// RXM-RAWX epochs, in order, to observation epochs: per signal the code
/// (when trkStat says it is valid), Doppler, C/N0 and the carrier phase. The
/// phase is taken when trkStat says it is valid and cpStdev is at most
/// kMaxCarrierPhaseStdev (RTKLIB's rule), in cycles with a RINEX
/// loss-of-lock indicator: bit 0 when the signal's lock time is 0 or fell
/// since the last epoch that had it, or its half-cycle subtraction changed
/// (u-blox F9 interface description, RXM-RAWX); bit 1 while the half cycle is
/// not resolved.
class RawxObservations {
 public:
  static constexpr int kMaxCarrierPhaseStdev = 5;  ///< 0.02 cycles
  ObsEpoch next(const RawxEpoch& rawx);

 private:
  struct Lock {
    double lock_time_s = 0.0;
    bool half_cycle_subtracted = false;
  };
  std::map<std::tuple<char, int, int>, Lock> locks_;  ///< by system, svId, sigId
};

}  // namespace wns::gnss
