// Broadcast satellite group delays per signal: what to subtract from the
// broadcast clock offset dt_sv for the code of one signal, and whether the
// broadcast health allows that signal.
#pragma once

#include "wns/gnss/ephemeris.hpp"
#include "wns/gnss/signals.hpp"

namespace wns::gnss {

/// Group delay of a signal in seconds, subtracted from the satellite clock:
///
/// GPS, QZSS (IS-GPS-200 20.3.3.3.3.2 and 30.3.3.3.1.1.1, IS-GPS-705
/// 20.3.3.3.1.2.2; IS-QZSS-PNT 5.8.2): L1 P(Y) TGD; L2 P(Y) gamma12 TGD,
/// gamma12 = (f_L1 / f_L2)^2; with CNAV inter-signal corrections L1 C/A
/// TGD - ISC_L1CA, L2C TGD - ISC_L2C, L5 I5/Q5 TGD - ISC_L5I5/Q5. Without
/// them (LNAV, RINEX navigation records): L1 C/A and L1C take TGD, L2C
/// gamma12 TGD and L5 gamma15 TGD, gamma15 = (f_L1 / f_L5)^2, the values for
/// a signal whose satellite delay scales with 1/f^2 as P(Y)'s does; the
/// constant part of what this leaves goes into the receiver's band bias.
///
/// Galileo (OS SIS ICD 5.1.5): the I/NAV clock is that of the E1/E5b
/// ionosphere-free pair, the F/NAV clock that of E1/E5a. With the clock of
/// pair (E1, X) and BGD_X = BGD(E1, X): E1 BGD_X; X gamma_X BGD_X; the
/// third band Y of E5a/E5b BGD_X + (gamma_Y - 1) BGD_Y, since the two
/// pairs' clocks differ by BGD_X - BGD_Y. E6 and E5 AltBOC have no
/// broadcast group delay: 0.
///
/// BeiDou (BDS-SIS-ICD B1I/B3I 5.2.4.10; B1C, B2a 7.6.2): the clock is that
/// of B3I: B1I TGD1, B2I and B2b TGD2, B3I 0; B1C TGD_B1Cp and B2a TGD_B2ap
/// from B-CNAV, without them the nearest D1/D2 signal's value (TGD1 for
/// B1C, TGD2 for B2a and B2a+b).
double signal_group_delay_s(const Ephemeris& eph, Band band, char attribute);

/// Whether the navigation message broadcasts the group delay of exactly this
/// signal (true), or signal_group_delay_s() stands in the value of a related
/// signal (false: GPS/QZSS C/A, L1C, L2C and L5 without CNAV ISCs, QZSS L6,
/// Galileo E6 and E5 AltBOC, BeiDou B1C and B2a without B-CNAV, B2a+b), so
/// that an inter-signal bias of unknown value remains in the code.
bool group_delay_broadcast(const Ephemeris& eph, Band band, char attribute);

/// The broadcast health allows the signal: Galileo by the signal's own
/// data-validity and health bits (RINEX 3: bits 0-2 E1-B, 3-5 E5a, 6-8
/// E5b; E6 with E1-B's), the other systems by is_healthy().
bool signal_healthy(const Ephemeris& eph, Band band);

}  // namespace wns::gnss
