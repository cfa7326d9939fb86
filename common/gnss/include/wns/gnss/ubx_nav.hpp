// u-blox RXM-SFRBX (broadcast navigation data) and a whole UBX log read into
// what positioning needs: raw measurement epochs, broadcast ephemerides,
// ionosphere parameters and the receiver's own NAV-PVT solutions.
//
// Navigation messages decoded from SFRBX: GPS LNAV (L1 C/A, lnav.hpp), GPS
// CNAV (L2C, L5; cnav.hpp), Galileo I/NAV (E1-B, E5b-I; inav.hpp) and F/NAV
// (E5a-I; fnav.hpp), BeiDou D1/D2 (B1I, B2I, B3I) and B-CNAV1 subframe 2
// (B1C; beidou_nav.hpp). Counted as other_messages: SBAS, GLONASS, QZSS,
// Galileo E6 (C/NAV, HAS), BeiDou B-CNAV1 subframes 1 and 3 and B-CNAV2 (B2a).
#pragma once

#include "wns/gnss/beidou_nav.hpp"
#include "wns/gnss/cnav.hpp"
#include "wns/gnss/diagnostics.hpp"
#include "wns/gnss/ephemeris.hpp"
#include "wns/gnss/fnav.hpp"
#include "wns/gnss/inav.hpp"
#include "wns/gnss/lnav.hpp"
#include "wns/gnss/rinex_nav.hpp"
#include "wns/gnss/ubx.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace wns::gnss {

struct SfrbxMessage {
  char system = 'G';  ///< from gnssId as in RXM-RAWX
  int prn = 0;
  int signal_id = 0;  ///< sigId (the F9 "reserved1" byte); GPS L1 C/A = 0, Galileo E1-B = 1, E5b-I = 5
  int frequency_id = 0;
  int channel = 0;
  int version = 0;
  std::vector<std::uint32_t> words;
};

/// Decodes the payload layout of RXM-SFRBX (version 2, u-blox F9 interface description).
bool decode_sfrbx(const UbxFrame& f, SfrbxMessage& out, std::string& error);

struct NavDecodeCounters {
  int gps_lnav_subframes = 0;     ///< GPS L1 C/A subframes that passed parity
  int gps_parity_failures = 0;    ///< subframes rejected by a word's parity (or the preamble / subframe id)
  int gps_iode_mismatches = 0;    ///< completed subframe sets whose IODC/IODE did not match
  int gps_cnav_messages = 0;      ///< GPS CNAV messages (L2C, L5) that passed the CRC
  int gps_cnav_rejected = 0;      ///< CNAV messages rejected (CRC, preamble, PRN, length)
  int gps_cnav_ephemerides = 0;   ///< GPS ephemerides completed from CNAV
  int gal_inav_words = 0;         ///< Galileo I/NAV words accepted
  int gal_inav_rejected = 0;      ///< Galileo I/NAV pages rejected (CRC, page type, layout)
  int gal_iodnav_mismatches = 0;  ///< complete Galileo word 1-4 sets whose IODnav did not match
  int gal_inav_ephemerides = 0;   ///< Galileo ephemerides completed from I/NAV
  int gal_fnav_pages = 0;         ///< Galileo F/NAV pages that passed the CRC
  int gal_fnav_rejected = 0;      ///< F/NAV pages rejected (CRC, page type, SVID, length)
  int gal_fnav_ephemerides = 0;   ///< Galileo ephemerides completed from F/NAV
  int bds_subframes = 0;          ///< BeiDou D1/D2 subframes that passed the BCH parity
  int bds_rejected = 0;           ///< D1/D2 subframes rejected (parity, preamble, FraID, SOW, page, length)
  int bds_ephemerides = 0;        ///< BeiDou ephemerides completed from D1/D2
  int bds_cnav1_subframes = 0;    ///< B-CNAV1 subframes 2 that passed the CRC
  int bds_cnav1_rejected = 0;     ///< B-CNAV1 subframes 2 rejected (CRC, length, orbit)
  int bds_cnav1_ephemerides = 0;  ///< new BeiDou ephemerides from B-CNAV1
  int ephemerides_rejected = 0;   ///< completed sets whose orbit was implausible (broadcast_record_problem)
  int other_messages = 0;         ///< navigation data of signals not decoded (SBAS, GLONASS, E6, B-CNAV2 ...)
  int rejected_frames = 0;        ///< RAWX / NAV-PVT / SFRBX payloads that did not decode
  int rawx_unknown_signals = 0;   ///< RAWX measurements of an undefined gnssId / sigId (not used)

  /// SFRBX messages accounted for: each is accepted, rejected or other exactly once.
  int sfrbx_messages() const {
    return gps_lnav_subframes + gps_parity_failures + gps_cnav_messages + gps_cnav_rejected + gal_inav_words +
           gal_inav_rejected + gal_fnav_pages + gal_fnav_rejected + bds_subframes + bds_rejected + bds_cnav1_subframes +
           bds_cnav1_rejected + other_messages;
  }
};

struct UbxLog {
  std::vector<RawxEpoch> rawx;
  std::vector<NavPvt> pvt;
  std::vector<Ephemeris>
      ephemerides;  ///< in the order they were completed (Galileo: line = byte offset of the completing page)
  KlobucharParameters klobuchar_gps;    ///< LNAV subframe 4 page 18, else CNAV type 30 (valid when one was in the log)
  KlobucharParameters klobuchar_bds;    ///< BeiDou D1 subframe 1 (valid when one was in the log; not used)
  bool nequick_gal_valid = false;       ///< a Galileo I/NAV word type 5 or F/NAV page type 1 was in the log
  std::array<double, 3> nequick_gal{};  ///< ai0, ai1, ai2 of the last one (not used: see fnav.hpp)
  NavDecodeCounters counters;
  long bytes_outside_frames = 0;
  std::vector<ParseError> errors;  ///< framing and decoding errors, with byte offsets
};

/// Decodes frames one at a time into a log, as decode_ubx_log does for a
/// whole one: for byte streams that arrive in pieces (serial port, TCP).
/// reference_week resolves the broadcast week numbers until the first RAWX
/// epoch gives the receiver's own.
class UbxNavDecoder {
 public:
  UbxNavDecoder(std::string name, int reference_week);
  ~UbxNavDecoder();
  UbxNavDecoder(const UbxNavDecoder&) = delete;
  UbxNavDecoder& operator=(const UbxNavDecoder&) = delete;

  /// Appends what the frame holds to log (an epoch, a solution, an
  /// ephemeris when a set completes), with its counters and errors.
  void add(const UbxFrame& frame, UbxLog& log);

 private:
  void add_sfrbx(const SfrbxMessage& m, long offset, UbxLog& log);
  void add_gps_lnav(const SfrbxMessage& m, long offset, UbxLog& log);
  void add_gps_cnav(const SfrbxMessage& m, long offset, UbxLog& log);
  void add_gal_inav(const SfrbxMessage& m, long offset, UbxLog& log);
  void add_gal_fnav(const SfrbxMessage& m, long offset, UbxLog& log);
  void add_bds(const SfrbxMessage& m, long offset, UbxLog& log);
  void add_bds_cnav1(const SfrbxMessage& m, long offset, UbxLog& log);
  /// Counts a rejected payload, message or record and reports why at its offset.
  void reject(int& counter, long offset, const std::string& why, UbxLog& log) const;
  /// Appends a completed record, or counts and reports its rejection.
  void emit(std::optional<Ephemeris> eph, const std::string& rejection, long offset, UbxLog& log, int& counter);

  void count_unknown_signals(const RawxEpoch& e, long offset, UbxLog& log) const;
  std::string name_;
  LnavAssembler gps_;
  InavAssembler gal_;
  CnavAssembler cnav_;
  FnavAssembler fnav_;
  BdsAssembler bds_;
  std::map<int, std::pair<double, double>> bcnav1_last_;  ///< PRN -> IODE, toe of the last B-CNAV1 record
  bool lnav_klobuchar_ = false;
  int reference_week_;  ///< GPS week of the last RAWX epoch (or the constructor's)
};

/// Reads every frame of a UBX stream; bad frames and subframes are reported and counted, never repaired.
UbxLog decode_ubx_log(const UbxStream& stream, const std::string& name);
UbxLog read_ubx_log(const std::string& path);

/// The log as the RINEX-side structures the single point run takes: one
/// observation epoch per RAWX epoch (header without a position), and the
/// decoded ephemerides with the ionosphere parameters (invalid when absent).
ObsFile obs_file_from_ubx(const UbxLog& log);
NavFile nav_file_from_ubx(const UbxLog& log);

}  // namespace wns::gnss
