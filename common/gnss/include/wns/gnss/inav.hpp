// Galileo I/NAV navigation message (Galileo OS SIS ICD Issue 2.0) as u-blox
// RXM-SFRBX delivers it: one nominal page per message (E1-B, sigId 1, or
// E5b-I, sigId 5), eight 32-bit words holding the even page part (words 0-3)
// and the odd page part (words 4-7), each 120 bits transmitted MSB first
// (bit 31 of the word first) and padded with 8 bits.
//
// Page checks (ICD 4.3.2.1, nominal page): even/odd bit (0 in the
// even part, 1 in the odd part), page type (0 nominal, 1 alert; both parts),
// and the CRC-24Q over the 196 bits: even part bits 1-114 and odd part bits
// 1-82 (4.3.2.1 and 4.3.2.3). The 128-bit word is the 112 data bits of the
// even part and the first 16 data bits of the odd part.
//
// Word types 1-4 (ephemeris and clock) of one IODnav and word type 5
// (ionosphere, BGD, health, GST) give a broadcast ephemeris filled like a
// RINEX 3.04 Galileo record (rinex_nav.cpp): week = GST week + 1024 (the GPS
// week), toe/toc in GPS time (GST is steered to GPS time; no offset applied,
// as for RINEX), health as the RINEX bit field, data sources bit 0 (E1-B) /
// bit 2 (E5b-I) with bit 9 (clock for the E5b,E1 pair), BGD E1/E5a in tgd_s,
// BGD E1/E5b in tgd2_s.
#pragma once

#include "wns/gnss/ephemeris.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wns::gnss {

/// u-blox RXM-SFRBX sigId of the Galileo I/NAV components.
constexpr int kSigIdGalE1B = 1;
constexpr int kSigIdGalE5bI = 5;

/// CRC-24Q (generator polynomial 0x1864CFB, initial value 0, no final XOR;
/// OS SIS ICD 4.3.2.1, the same as RTCM 3) over bits given one per element, first bit first.
std::uint32_t crc24q(const std::vector<std::uint8_t>& bits);

/// One I/NAV word (128 bits) of a page that passed the checks.
struct InavWord {
  int prn = 0;
  int signal_id = 0;                    ///< u-blox sigId: 1 E1-B, 5 E5b-I
  int word_type = 0;                    ///< the first 6 bits of the word
  std::array<std::uint32_t, 4> data{};  ///< the 128 bits, word bit 0 at bit 31 of data[0]
};

/// Field of a word: n bits (n <= 32) from bit `first` (0-based from the start
/// of the word, as the ICD 4.3.5 bit allocation tables count them).
std::uint32_t inav_bits(const InavWord& w, int first, int n);

/// Checks one SFRBX page (8 words) and extracts its word; on failure returns
/// nullopt and says what failed in error. Word type 4 must carry the SVID of
/// the satellite it came from.
std::optional<InavWord> check_inav_page(int prn, int signal_id, const std::vector<std::uint32_t>& sfrbx_words,
                                        std::string& error);

/// Galileo broadcast ionosphere parameters (NeQuick G, word type 5; OS SIS ICD 5.1.6).
struct NequickParameters {
  bool valid = false;
  std::array<double, 3> ai{};  ///< ai0 sfu, ai1 sfu/deg, ai2 sfu/deg^2
};

/// OS SIS ICD 5.1.12: SISA in m of a SISA index; -1 for 255
/// (NAPA, no accuracy prediction available) and for the spare indices, as RINEX writes it.
double inav_sisa_m(int index);

/// Decodes word types 1-4 of one IODnav and a word type 5 (exposed for tests);
/// reference_week: a GPS week near the data, to resolve the 12-bit GST week.
Ephemeris inav_ephemeris(const InavWord& w1, const InavWord& w2, const InavWord& w3, const InavWord& w4,
                         const InavWord& w5, int reference_week);

/// Collects word types 1-5 per satellite (E1-B and E5b-I alike, the content
/// is the same) and emits an ephemeris when words 1-4 carry one IODnav and a
/// word 5 is there, once per new IODnav / toe.
class InavAssembler {
 public:
  explicit InavAssembler(int reference_week) : reference_week_(reference_week) {}
  void set_reference_week(int week) { reference_week_ = week; }

  std::optional<Ephemeris> add(const InavWord& w);

  /// Complete sets of words 1-4 whose IODnav did not agree (a data set cut over).
  int iodnav_mismatches() const { return iodnav_mismatches_; }
  const NequickParameters& nequick() const { return nequick_; }

 private:
  struct Pending {
    std::optional<InavWord> w[5];  ///< word types 1-5
    double last_iodnav = -1.0;
    double last_toe_s = -1.0;
  };
  int reference_week_;
  std::map<int, Pending> pending_;
  int iodnav_mismatches_ = 0;
  NequickParameters nequick_;
};

}  // namespace wns::gnss
