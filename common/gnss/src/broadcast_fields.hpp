// What the broadcast navigation message decoders share (internal): the
// length check of a message, the Klobuchar parameters and the CNAV orbit
// blocks where two messages lay them out alike, and the broadcast times
// placed in the week of the transmission.
#pragma once

#include "wns/gnss/ephemeris.hpp"
#include "wns/gnss/rinex_nav.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace wns::gnss {

/// True when words holds the `expected` words of one message; else false
/// with error "<who>: <n> words, <what> has <expected>".
bool word_count_ok(const std::vector<std::uint32_t>& words, std::size_t expected, const std::string& who,
                   const char* what, std::string& error);

/// Klobuchar alpha_0-3 and beta_0-3 as eight consecutive 8-bit two's
/// complement fields from offset first (nav_bits.hpp), as GPS CNAV message
/// type 30 and BeiDou D1 subframe 1 carry them: alpha 2^-30, 2^-27, 2^-24,
/// 2^-24 s/semicircle^n; beta 2^11, 2^14, 2^16, 2^16 s/semicircle^n.
KlobucharParameters klobuchar_fields(const std::uint32_t* words, std::size_t n_words, int first);

/// The orbit block of GPS CNAV message type 10 that BeiDou B-CNAV1
/// Ephemeris I repeats field for field, from offset first: Delta A 26
/// (2^-9 m, from a_ref_m), A dot 25 (2^-21 m/s), Delta n0 17 (2^-44 sc/s),
/// Delta n0 dot 23 (2^-57 sc/s^2), M0 33 (2^-32 sc), e 33 (2^-34), omega 33 (2^-32 sc).
void cnav_orbit_fields(Ephemeris& e, const std::vector<std::uint32_t>& words, int first, double a_ref_m);

/// The harmonic corrections of GPS CNAV message type 11 and B-CNAV1
/// Ephemeris II, from offset first: Cis 16, Cic 16 (2^-30 rad), Crs 24,
/// Crc 24 (2^-8 m), Cus 21, Cuc 21 (2^-30 rad).
void cnav_harmonic_fields(Ephemeris& e, const std::vector<std::uint32_t>& words, int first);

/// e.toe (from e.toe_sow_s) and e.toc (from toc_s) placed within half a week
/// of the transmission, e.transmission_sow_s in week; the record's week is
/// that of toe.
void place_in_transmission_week(Ephemeris& e, int week, double toc_s);

}  // namespace wns::gnss
