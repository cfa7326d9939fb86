#include "wns/gnss/group_delay.hpp"

namespace wns::gnss {

namespace {

// (f_L1 / f)^2 of a band.
double gamma_of(Band reference, Band band) {
  const double r = band_info(reference).frequency_hz / band_info(band).frequency_hz;
  return r * r;
}

double gps_group_delay_s(const Ephemeris& eph, Band band, char attribute, Band l1) {
  const bool p_code = attribute == 'P' || attribute == 'W' || attribute == 'Y' || attribute == 'M' ||
                      attribute == 'D' || attribute == 'N';
  const BandInfo& b = band_info(band);
  const bool is_l1 = b.rank == 0;
  const bool is_l2 = b.rinex_band == '2';
  if (b.rinex_band == '6') return 0.0;  // QZSS L6: no broadcast group delay
  if (p_code) return is_l1 ? eph.tgd_s : gamma_of(l1, band) * eph.tgd_s;
  if (eph.message == NavMessage::kGpsCnav) {
    // IS-GPS-200 30.3.3.3.1.1.1: (dt_SV)_sig = dt_SV - TGD + ISC_sig.
    if (is_l1 && attribute == 'C') return eph.tgd_s - eph.isc_s[kIscL1Ca];
    if (is_l2) return eph.tgd_s - eph.isc_s[kIscL2C];
    if (b.rinex_band == '5') return eph.tgd_s - eph.isc_s[attribute == 'I' ? kIscL5I5 : kIscL5Q5];
  }
  return is_l1 ? eph.tgd_s : gamma_of(l1, band) * eph.tgd_s;
}

bool galileo_fnav_clock(const Ephemeris& eph) { return (eph.data_sources & 0x2) != 0 && (eph.data_sources & 0x5) == 0; }

double galileo_group_delay_s(const Ephemeris& eph, Band band) {
  const bool fnav = galileo_fnav_clock(eph);
  // tgd_s: BGD(E1, E5a); tgd2_s: BGD(E1, E5b).
  const Band pair = fnav ? Band::kGalE5a : Band::kGalE5b;
  const Band third = fnav ? Band::kGalE5b : Band::kGalE5a;
  const double bgd_pair = fnav ? eph.tgd_s : eph.tgd2_s;
  const double bgd_third = fnav ? eph.tgd2_s : eph.tgd_s;
  if (band == Band::kGalE1) return bgd_pair;
  if (band == pair) return gamma_of(Band::kGalE1, pair) * bgd_pair;
  if (band == third) return bgd_pair + (gamma_of(Band::kGalE1, third) - 1.0) * bgd_third;
  return 0.0;
}

// The BeiDou clock refers to B3I. A D1/D2 record carries TGD1 (B1I) and
// TGD2 (B2I); a B-CNAV1 record carries TGD_B1Cp in tgd_s, TGD_B2ap in tgd2_s
// and ISC_B1Cd in isc_s[kIscL1Ca] (BDS-SIS-ICD-B1C 7.6: dt_B1Cd = dt - TGD_B1Cp + ISC_B1Cd).
// A signal the record has no delay for gets the nearest one it has, and
// group_delay_broadcast() says so, so its inter-signal bias keeps its sigma.
double beidou_group_delay_s(const Ephemeris& eph, Band band, char attribute) {
  const bool cnav1 = eph.message == NavMessage::kBdsCnav1;
  switch (band) {
    case Band::kBdsB1I: return eph.tgd_s;
    case Band::kBdsB2I: return eph.tgd2_s;
    case Band::kBdsB1C: return cnav1 && attribute == 'D' ? eph.tgd_s - eph.isc_s[kIscL1Ca] : eph.tgd_s;
    case Band::kBdsB2a:
    case Band::kBdsB2ab: return eph.tgd2_s;
    default: return 0.0;  // B3I: the clock's own signal
  }
}

}  // namespace

double signal_group_delay_s(const Ephemeris& eph, Band band, char attribute) {
  switch (band_info(band).system) {
    case 'G': return gps_group_delay_s(eph, band, attribute, Band::kGpsL1);
    case 'J': return gps_group_delay_s(eph, band, attribute, Band::kQzsL1);
    case 'E': return galileo_group_delay_s(eph, band);
    case 'C': return beidou_group_delay_s(eph, band, attribute);
    default: return eph.tgd_s;
  }
}

bool group_delay_broadcast(const Ephemeris& eph, Band band, char attribute) {
  const BandInfo& b = band_info(band);
  switch (b.system) {
    case 'G':
    case 'J':
      if (b.rinex_band == '6') return false;
      return attribute == 'P' || attribute == 'W' || attribute == 'Y' || attribute == 'M' || attribute == 'D' ||
             attribute == 'N' || (eph.message == NavMessage::kGpsCnav && (b.rinex_band != '1' || attribute == 'C'));
    case 'E': return band == Band::kGalE1 || band == Band::kGalE5a || band == Band::kGalE5b;
    case 'C':
      if (band == Band::kBdsB3I) return true;
      if (band == Band::kBdsB1C || band == Band::kBdsB2a) return eph.message == NavMessage::kBdsCnav1;
      return (band == Band::kBdsB1I || band == Band::kBdsB2I) && eph.message != NavMessage::kBdsCnav1;
    default: return false;
  }
}

bool signal_healthy(const Ephemeris& eph, Band band) {
  if (eph.system != 'E') return is_healthy(eph);
  switch (band) {
    case Band::kGalE5a: return (eph.health & 0x38) == 0;
    case Band::kGalE5b: return (eph.health & 0x1C0) == 0;
    case Band::kGalE5: return (eph.health & 0x1F8) == 0;
    default: return (eph.health & 0x7) == 0;
  }
}

}  // namespace wns::gnss
