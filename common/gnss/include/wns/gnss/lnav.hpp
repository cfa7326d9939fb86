// GPS L1 C/A legacy navigation message (LNAV, IS-GPS-200 20.3.2-20.3.3):
// word parity (20.3.5, Table 20-XIV), subframe identification from the HOW,
// and subframes 1-3 to a broadcast ephemeris with the IODC / IODE match
// across subframes; subframe 4 page 18 to the Klobuchar parameters.
//
// Words are 30 bits, transmitted bit D1 first; here a word is held in the
// low 30 bits of a uint32 with D1 at bit 29 and D30 at bit 0. The two bits
// above (31, 30) carry D29* and D30* of the preceding word, as u-blox
// RXM-SFRBX delivers them.
#pragma once

#include "wns/gnss/ephemeris.hpp"
#include "wns/gnss/rinex_nav.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace wns::gnss {

/// The six parity bits D25..D30 of a word from its 24 transmitted data bits
/// D1..D24 (in bits 29..6 of word_30) and D29*, D30* of the previous word.
/// Returns them in the low 6 bits (D25 at bit 5).
std::uint32_t lnav_parity_bits(std::uint32_t word_30, int d29_star, int d30_star);

/// True when the word's parity bits match; d30_star = 1 means the transmitted
/// data bits are inverted (IS-GPS-200 20.3.5.2).
bool lnav_word_parity_ok(std::uint32_t word_30, int d29_star, int d30_star);

/// The 24 source data bits d1..d24 of a transmitted word (inverted back when D30* = 1).
std::uint32_t lnav_source_data(std::uint32_t word_30, int d30_star);

/// One subframe after the parity check: 10 words of 24 source data bits (d1 at bit 23).
struct LnavSubframe {
  int prn = 0;
  std::array<std::uint32_t, 10> data{};
  int subframe_id = 0;      ///< HOW bits 20-22
  double tow_next_s = 0.0;  ///< HOW TOW count * 6: GPS time of week of the start of the next subframe
};

/// Checks the ten words (D29*/D30* in bits 31-30 of each) and the TLM
/// preamble; on failure returns nullopt and names the word in error.
std::optional<LnavSubframe> check_lnav_subframe(int prn, const std::array<std::uint32_t, 10>& words_u32,
                                                std::string& error);

/// Collects subframes 1-3 per satellite and emits an ephemeris when the three
/// agree (IODC low 8 bits = IODE of subframe 2 = IODE of subframe 3).
class LnavAssembler {
 public:
  /// reference_week: a full GPS week near the data (e.g. from the receiver's
  /// raw measurements), used to resolve the 10-bit week number.
  explicit LnavAssembler(int reference_week) : reference_week_(reference_week) {}
  void set_reference_week(int week) { reference_week_ = week; }

  /// Adds a checked subframe; returns an ephemeris when this subframe
  /// completes a matching set that differs from the last one emitted.
  std::optional<Ephemeris> add(const LnavSubframe& sf);

  int iode_mismatches() const { return iode_mismatches_; }
  const KlobucharParameters& klobuchar() const { return klobuchar_; }

 private:
  struct Pending {
    std::optional<LnavSubframe> sf[3];
    double last_iode = -1.0;
    double last_toe_s = -1.0;
  };
  int reference_week_;
  std::map<int, Pending> pending_;
  int iode_mismatches_ = 0;
  KlobucharParameters klobuchar_;
};

/// Decodes three subframes already known to match (exposed for tests).
Ephemeris lnav_ephemeris(const LnavSubframe& sf1, const LnavSubframe& sf2, const LnavSubframe& sf3, int reference_week);

/// IS-GPS-200 20.3.3.3.1.3: nominal URA in m of a URA index (index 15: no accuracy prediction, 6144 m).
double lnav_ura_m(int index);

}  // namespace wns::gnss
