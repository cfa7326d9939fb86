// The signal table: every GNSS signal the decoders map, in one place, with
// its system, frequency band, carrier frequency, RINEX observation code and
// u-blox identifiers.
//
// Sources: RINEX 3.05 / 4.00 section 5.1 and Table 4-6 ("observation
// codes"); the u-blox F9 interface description, section 1.5.4 "Signal
// identifiers" (gnssId / sigId); carrier frequencies from IS-GPS-200
// 3.3.1.1 and IS-GPS-705 3.3.1.1, the Galileo OS SIS ICD 2.1, the BeiDou
// B1I, B3I, B1C and B2a ICDs, and IS-QZSS-PNT.
//
// A band is one carrier frequency of one system; a signal is one code on it
// (RINEX attribute letter). Positioning takes one code per band and
// satellite: the first attribute of the band's preference list the
// satellite has. The preference puts first the code the broadcast group
// delay is defined for (GPS: C/A on L1, P(Y) on L2 as TGD and gamma TGD are
// defined for them, IS-GPS-200 20.3.3.3.3.2; Galileo: E1 C and E5 Q pilots,
// the BGDs hold for both components; BeiDou: the I components TGD1/TGD2
// are defined for), then the other codes of the band.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace wns::gnss {

enum class Band {
  kGpsL1,
  kGpsL2,
  kGpsL5,
  kGalE1,
  kGalE5a,
  kGalE5b,
  kGalE6,
  kGalE5,  ///< E5a+b (AltBOC), band 8
  kBdsB1I,
  kBdsB1C,
  kBdsB2a,
  kBdsB2I,  ///< B2I and BDS-3 B2b, both on 1207.14 MHz
  kBdsB3I,
  kBdsB2ab,  ///< B2a+b (AltBOC), band 8
  kQzsL1,
  kQzsL2,
  kQzsL5,
  kQzsL6,
  kSbasL1,
  kSbasL5,
  kGloG1,  ///< FDMA: the nominal centre frequency; GLONASS is not used for positioning
  kGloG2,
  kIrnL5,
};

struct BandInfo {
  Band band;
  char system;             ///< RINEX system letter
  const char* name;        ///< "L1", "E5a", "B1I" ...
  double frequency_hz;     ///< carrier frequency
  char rinex_band;         ///< the band digit of RINEX 3 observation codes
  const char* attributes;  ///< RINEX attribute letters of its codes, in preference order
  int rank;                ///< the band's place in its system's preference (0 = reference band)
};

struct SignalInfo {
  char system;
  Band band;
  char attribute;    ///< RINEX attribute letter
  int ubx_gnss_id;   ///< u-blox gnssId
  int ubx_sig_id;    ///< u-blox sigId
  const char* name;  ///< as the u-blox table names it
};

/// Every band of the table, systems in the order G, E, C, J, S, R, I and
/// bands in their systems' preference order.
const std::vector<BandInfo>& all_bands();
/// Every signal u-blox F9 receivers report in RXM-RAWX.
const std::vector<SignalInfo>& ubx_signals();

const BandInfo& band_info(Band band);
/// The bands of a system in preference order (empty for an unknown system).
std::vector<const BandInfo*> bands_of(char system);

/// A RINEX observation code split into its parts.
struct ObsCode {
  enum class Kind {
    kSignal,   ///< an observation of a signal of the table
    kOther,    ///< valid RINEX, not a signal positioning uses: channel numbers (X), ionosphere (I), bands outside the
               ///< table
    kInvalid,  ///< not an observation code of this system
  };
  Kind kind = Kind::kInvalid;
  char type = 'C';  ///< C code, L phase, D Doppler, S strength
  Band band = Band::kGpsL1;
  char attribute = 'C';
};

/// The band and attribute of an observation code of a system: RINEX 3
/// ("C1C", "C7Q", "S2W") or RINEX 2 ("C1", "P2", "L5"; C1 the C/A code, P1
/// and P2 the P(Y) codes (attribute W when the file does not say), C2 L2C
/// taken as 'X'). BeiDou band 1 with attribute I or Q is RINEX 3.02's name
/// of B1I (3.03 moved it to band 2).
ObsCode parse_obs_code(char system, const std::string& code);

/// The signal of a u-blox gnssId / sigId pair, nullptr when the interface
/// description does not define it.
const SignalInfo* ubx_signal(int gnss_id, int sig_id);

/// "1C", "5Q": the RINEX band digit and attribute of a signal.
std::string rinex_signal_code(const SignalInfo& s);

/// A band name of any system ("L1", "E5a", "B3I"), nullopt when unknown.
std::optional<Band> band_from_name(char system, const std::string& name);

/// The system letters of a list such as "G,E" ("GE"): commas are skipped,
/// every other character must be one of allowed. On a bad list: nullopt and
/// error says why ("unsupported system 'X' (G, E, C)", or "empty").
std::optional<std::string> system_letters(const std::string& list, const std::string& allowed, std::string& error);

}  // namespace wns::gnss
