// BeiDou D1 (MEO/IGSO) and D2 (GEO) navigation messages of B1I/B2I/B3I
// (BDS-SIS-ICD-B1I-3.0, 5.1-5.3) as u-blox RXM-SFRBX delivers them: one
// subframe per message, ten words of 30 bits in the low 30 bits of each
// 32-bit word (the 2 high bits are padding, u-blox integration manual
// "BeiDou"), in received order, first bit at bit 29. The receiver has
// already deinterleaved words 2-10: each holds the 11 information bits of
// its first BCH(15,11,1) codeword, the 11 of its second, then the 4 parity
// bits of the first and the 4 of the second. (Checked on the Longmont log:
// all 1377 words 2-10 of its 153 B3I subframes pass in this arrangement,
// 134 read as interleaved.) Word 1 is 15 uncoded bits (preamble, 4 reserved)
// followed by one codeword.
//
// Checks (rejected subframes name the failing word): BCH(15,11,1) of every
// codeword (5.1.3, g(X) = X^4 + X + 1), the preamble 11100010010, FraID 1-5,
// SOW < 604800 s; D2 subframe 1: page number 1-10. A D1 ephemeris is made of
// subframes 1-3 of one frame (SOW 6 s apart, so one data issue); a D2 one of
// pages 1 and 3-10 of one subframe-1 cycle (SOW 3 s apart per page). Orbits
// outside the plausible range (broadcast_record_problem) are rejected.
//
// Fields used, D1 (5.2.4): subframe 1: SOW, SatH1, AODC, URAI, WN, toc,
// TGD1, TGD2, alpha0-3 / beta0-3 (kept as the BeiDou Klobuchar parameters),
// a0-a2, AODE; subframe 2: delta n, Cuc, M0, e, Cus, Crc, Crs, sqrt(A), toe
// (2 MSBs); subframe 3: toe (15 LSBs), i0, Cic, Omega dot, Cis, IDOT, Omega0,
// omega. D2 (5.3.3), subframe 1: page 1: SatH1, AODC, URAI, WN, toc, TGD1,
// TGD2; page 3: a0, a1 (4 MSBs); page 4: a1, a2, AODE, delta n, Cuc; pages
// 5-10: the rest of the ephemeris as split by the ICD. Not used: subframes 4
// and 5 (almanac, time offsets), D2 page 2 (ionosphere) and subframes 2-5
// (integrity and differential corrections).
//
// Times: BDT converted to GPS time on output (gps_time_from_bdt): toe, toc in
// GPS time, week = the BDT week of toe as broadcast, toe_sow_s in BDT.
//
// B-CNAV1 (B1C data component, BDS-SIS-ICD-B1C-1.0 6.2.3) as u-blox delivers
// it: subframe 2 in 19 words (600 bits, first bit at bit 31 of word 0),
// checked by its CRC-24Q over bits 1-576 (6.1.2). Fields used: WN, HOW,
// IODC, IODE, ephemeris I (toe, SatType, Delta A, A dot, Delta n0, Delta n0
// dot, M0, e, omega), ephemeris II (Omega0, i0, Omega dot, IDOT, Cis, Cic,
// Crs, Crc, Cus, Cuc), clock (toc, a0, a1, a2), TGD_B2ap, ISC_B1Cd,
// TGD_B1Cp. A = A_ref + Delta A, A_ref 27 906 100 m (MEO), 42 162 200 m
// (IGSO, GEO) (7.8.2). Not decoded: subframe 1 (seconds of hour: the
// transmission time is taken as the start of the hour, HOW * 3600 s, which
// only places toe in its week) and subframe 3 (health HS, SISA, the BDGIM
// ionosphere): the records carry health 0 and accuracy -1 (unknown), which
// is why select_ephemeris takes them only when asked (beidou_bcnav).
// B-CNAV2 (B2a) is not decoded.
#pragma once

#include "wns/gnss/ephemeris.hpp"
#include "wns/gnss/rinex_nav.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wns::gnss {

/// u-blox RXM-SFRBX sigIds of D1/D2: 0, 1 B1I D1, D2; 2, 3 B2I D1, D2; 4 B3I
/// (as the Longmont receiver sends it). D1 or D2 is decided by the PRN.
constexpr int kSigIdBdsB3I = 4;

/// The 4 BCH(15,11,1) parity bits of 11 information bits (MSB first).
std::uint32_t bds_bch_parity(std::uint32_t info_11);
/// True when a 15-bit codeword (11 information bits then 4 parity bits) checks.
bool bds_bch_ok(std::uint32_t codeword_15);

/// True for the GEO satellites (PRN 1-5, 59-63), which broadcast D2.
bool is_bds_geo(int prn);

/// One subframe after the checks: the 224 information bits (26 of word 1,
/// 22 of each of words 2-10), bit 0 at bit 31 of info[0].
struct BdsSubframe {
  int prn = 0;
  int signal_id = 0;
  bool d2 = false;     ///< a GEO's D2 subframe
  int frame_id = 0;    ///< FraID, 1-5
  int page = 0;        ///< D2 subframe 1: page number 1-10; 0 otherwise
  double sow_s = 0.0;  ///< BDT seconds of week of the subframe's start
  std::array<std::uint32_t, 7> info{};
};

/// Checks one SFRBX subframe (10 words); on failure returns nullopt and says why.
std::optional<BdsSubframe> check_bds_subframe(int prn, int signal_id, const std::vector<std::uint32_t>& words,
                                              std::string& error);

/// Decodes D1 subframes 1-3 of one frame (exposed for tests); reference_week: a GPS week near the data.
Ephemeris bds_d1_ephemeris(const BdsSubframe& sf1, const BdsSubframe& sf2, const BdsSubframe& sf3, int reference_week);
/// Decodes D2 subframe 1 pages 1-10 (page 2 unused; index k holds page k + 1).
Ephemeris bds_d2_ephemeris(const std::array<BdsSubframe, 10>& pages, int reference_week);

/// Places toe and toc (BDT seconds of week, set in e.toe_sow_s and toc_s)
/// within half a week of the transmission (broadcast BDT week, SOW) and
/// converts them to GPS time; sets week, transmission_sow_s, toe, toc.
void place_bdt_times(Ephemeris& e, int bdt_week_broadcast, double sow_s, double toc_s, int reference_week);

/// u-blox RXM-SFRBX sigId and word count of the B-CNAV1 subframe 2.
constexpr int kSigIdBdsB1Cd = 6;
constexpr std::size_t kBcnav1Subframe2Words = 19;

/// Decodes one B-CNAV1 subframe 2; nullopt with the reason on a bad CRC,
/// length or orbit.
std::optional<Ephemeris> bcnav1_ephemeris(int prn, const std::vector<std::uint32_t>& words, int reference_week,
                                          std::string& error);

/// Collects D1 subframes and D2 pages per satellite and emits an ephemeris
/// when a consistent set completes with a new AODE / toe.
class BdsAssembler {
 public:
  explicit BdsAssembler(int reference_week) : reference_week_(reference_week) {}
  void set_reference_week(int week) { reference_week_ = week; }

  /// Returns the ephemeris, or nullopt; error names the reason when a set
  /// completed but was rejected (implausible orbit).
  std::optional<Ephemeris> add(const BdsSubframe& sf, std::string& error);

  const KlobucharParameters& klobuchar() const { return klobuchar_; }

 private:
  struct Pending {
    std::optional<BdsSubframe> d1[3];
    std::optional<BdsSubframe> d2[10];
    double last_aode = -1.0;
    double last_toe_s = -1.0;
  };
  std::optional<Ephemeris> complete(Pending& p, std::string& error);
  int reference_week_;
  std::map<int, Pending> pending_;
  KlobucharParameters klobuchar_;
};

}  // namespace wns::gnss
