#include "wns/gnss/signals.hpp"

#include <cstring>

namespace wns::gnss {

namespace {

constexpr double kMHz = 1.0e6;

// RINEX band digits that are valid for a system but carry no signal of the
// table (GLONASS CDMA G3, G1a, G2a; NavIC S band and L1).
bool other_band(char system, char digit) {
  switch (system) {
    case 'R': return digit == '3' || digit == '4' || digit == '6';
    case 'I': return digit == '9' || digit == '1';
    default: return false;
  }
}

// RINEX 2 codes (two characters): C1 (C/A), P1, P2, C2 (L2C), C5, C6, C7, C8 and L, D, S of each.
ObsCode parse_v2(char system, const std::string& code) {
  ObsCode out;
  char type = code[0];
  const char digit = code[1];
  char attribute = 0;
  if (type == 'P') {
    type = 'C';
    attribute = system == 'R' ? 'P' : 'W';
  }
  for (const BandInfo& b : all_bands()) {
    if (b.system != system || b.rinex_band != digit) continue;
    if (system == 'C' && b.band == Band::kBdsB1C) continue;  // RINEX 2.11 BeiDou '1'/'2' are B1I
    out.kind = ObsCode::Kind::kSignal;
    out.type = type;
    out.band = b.band;
    // C1 is the C/A code; C2 of GPS is L2C; elsewhere the band's first attribute.
    out.attribute = attribute ? attribute : (system == 'G' && digit == '2') ? 'X' : b.attributes[0];
    return out;
  }
  if (system == 'C' && digit == '1') {
    out.kind = ObsCode::Kind::kSignal;
    out.type = type;
    out.band = Band::kBdsB1I;
    out.attribute = 'I';
  }
  return out;
}

}  // namespace

const std::vector<BandInfo>& all_bands() {
  static const std::vector<BandInfo> t = {
      {Band::kGpsL1, 'G', "L1", 1575.42 * kMHz, '1', "CWPYSLXMN", 0},
      {Band::kGpsL2, 'G', "L2", 1227.60 * kMHz, '2', "WPYDLSXCMN", 1},
      {Band::kGpsL5, 'G', "L5", 1176.45 * kMHz, '5', "QIX", 2},
      {Band::kGalE1, 'E', "E1", 1575.42 * kMHz, '1', "CXBAZ", 0},
      {Band::kGalE5a, 'E', "E5a", 1176.45 * kMHz, '5', "QXI", 1},
      {Band::kGalE5b, 'E', "E5b", 1207.14 * kMHz, '7', "QXI", 2},
      {Band::kGalE6, 'E', "E6", 1278.75 * kMHz, '6', "CXBAZ", 3},
      {Band::kGalE5, 'E', "E5", 1191.795 * kMHz, '8', "QXI", 4},
      {Band::kBdsB1I, 'C', "B1I", 1561.098 * kMHz, '2', "IQX", 0},
      {Band::kBdsB3I, 'C', "B3I", 1268.52 * kMHz, '6', "IQXADPZ", 1},
      {Band::kBdsB2I, 'C', "B2I", 1207.14 * kMHz, '7', "IQXDPZ", 2},
      {Band::kBdsB1C, 'C', "B1C", 1575.42 * kMHz, '1', "PXDSLZ", 3},
      {Band::kBdsB2a, 'C', "B2a", 1176.45 * kMHz, '5', "PXD", 4},
      {Band::kBdsB2ab, 'C', "B2ab", 1191.795 * kMHz, '8', "PXD", 5},
      {Band::kQzsL1, 'J', "L1", 1575.42 * kMHz, '1', "CXSLZEB", 0},
      {Band::kQzsL2, 'J', "L2", 1227.60 * kMHz, '2', "LXS", 1},
      {Band::kQzsL5, 'J', "L5", 1176.45 * kMHz, '5', "QXIDPZ", 2},
      {Band::kQzsL6, 'J', "L6", 1278.75 * kMHz, '6', "LXSEZ", 3},
      {Band::kSbasL1, 'S', "L1", 1575.42 * kMHz, '1', "C", 0},
      {Band::kSbasL5, 'S', "L5", 1176.45 * kMHz, '5', "QXI", 1},
      {Band::kGloG1, 'R', "G1", 1602.0 * kMHz, '1', "CP", 0},
      {Band::kGloG2, 'R', "G2", 1246.0 * kMHz, '2', "CP", 1},
      {Band::kIrnL5, 'I', "L5", 1176.45 * kMHz, '5', "ABCX", 0},
  };
  return t;
}

const std::vector<SignalInfo>& ubx_signals() {
  // u-blox F9 interface description, 1.5.4 "Signal identifiers".
  static const std::vector<SignalInfo> t = {
      {'G', Band::kGpsL1, 'C', 0, 0, "GPS L1C/A"},       {'G', Band::kGpsL2, 'L', 0, 3, "GPS L2 CL"},
      {'G', Band::kGpsL2, 'S', 0, 4, "GPS L2 CM"},       {'G', Band::kGpsL5, 'I', 0, 6, "GPS L5 I"},
      {'G', Band::kGpsL5, 'Q', 0, 7, "GPS L5 Q"},        {'S', Band::kSbasL1, 'C', 1, 0, "SBAS L1C/A"},
      {'E', Band::kGalE1, 'C', 2, 0, "Galileo E1 C"},    {'E', Band::kGalE1, 'B', 2, 1, "Galileo E1 B"},
      {'E', Band::kGalE5a, 'I', 2, 3, "Galileo E5 aI"},  {'E', Band::kGalE5a, 'Q', 2, 4, "Galileo E5 aQ"},
      {'E', Band::kGalE5b, 'I', 2, 5, "Galileo E5 bI"},  {'E', Band::kGalE5b, 'Q', 2, 6, "Galileo E5 bQ"},
      {'E', Band::kGalE6, 'B', 2, 8, "Galileo E6 B"},    {'E', Band::kGalE6, 'C', 2, 9, "Galileo E6 C"},
      {'E', Band::kGalE6, 'A', 2, 10, "Galileo E6 A"},   {'C', Band::kBdsB1I, 'I', 3, 0, "BeiDou B1I D1"},
      {'C', Band::kBdsB1I, 'I', 3, 1, "BeiDou B1I D2"},  {'C', Band::kBdsB2I, 'I', 3, 2, "BeiDou B2I D1"},
      {'C', Band::kBdsB2I, 'I', 3, 3, "BeiDou B2I D2"},  {'C', Band::kBdsB3I, 'I', 3, 4, "BeiDou B3I D1"},
      {'C', Band::kBdsB3I, 'I', 3, 10, "BeiDou B3I D2"}, {'C', Band::kBdsB1C, 'P', 3, 5, "BeiDou B1 Cp"},
      {'C', Band::kBdsB1C, 'D', 3, 6, "BeiDou B1 Cd"},   {'C', Band::kBdsB2a, 'P', 3, 7, "BeiDou B2 ap"},
      {'C', Band::kBdsB2a, 'D', 3, 8, "BeiDou B2 ad"},   {'J', Band::kQzsL1, 'C', 5, 0, "QZSS L1C/A"},
      {'J', Band::kQzsL1, 'Z', 5, 1, "QZSS L1S"},        {'J', Band::kQzsL2, 'S', 5, 4, "QZSS L2 CM"},
      {'J', Band::kQzsL2, 'L', 5, 5, "QZSS L2 CL"},      {'J', Band::kQzsL5, 'I', 5, 8, "QZSS L5 I"},
      {'J', Band::kQzsL5, 'Q', 5, 9, "QZSS L5 Q"},       {'J', Band::kQzsL1, 'E', 5, 12, "QZSS L1C/B"},
      {'R', Band::kGloG1, 'C', 6, 0, "GLONASS L1 OF"},   {'R', Band::kGloG2, 'C', 6, 2, "GLONASS L2 OF"},
      {'I', Band::kIrnL5, 'A', 7, 0, "NavIC L5 A"},
  };
  return t;
}

const BandInfo& band_info(Band band) {
  for (const BandInfo& b : all_bands()) {
    if (b.band == band) return b;
  }
  return all_bands().front();  // unreachable: every enumerator is in the table (tested)
}

std::vector<const BandInfo*> bands_of(char system) {
  std::vector<const BandInfo*> out;
  for (const BandInfo& b : all_bands()) {
    if (b.system == system) out.push_back(&b);
  }
  return out;
}

ObsCode parse_obs_code(char system, const std::string& code) {
  ObsCode out;
  const std::string type_letters = "CLDS";
  if (code.size() == 2) {
    if (code[0] == 'P' || type_letters.find(code[0]) != std::string::npos) return parse_v2(system, code);
    if (code[0] == 'T') out.kind = ObsCode::Kind::kOther;  // RINEX 2 transit Doppler
    return out;
  }
  if (code.size() != 3) return out;
  // RINEX 3.04 X1: receiver channel numbers; I: ionosphere phase delay.
  if (code[0] == 'X' || code[0] == 'I') {
    out.kind = ObsCode::Kind::kOther;
    return out;
  }
  if (type_letters.find(code[0]) == std::string::npos) return out;
  out.type = code[0];
  out.attribute = code[2];
  if (system == 'C' && code[1] == '1' && (code[2] == 'I' || code[2] == 'Q')) {  // RINEX 3.02 B1I
    out.kind = ObsCode::Kind::kSignal;
    out.band = Band::kBdsB1I;
    return out;
  }
  for (const BandInfo& b : all_bands()) {
    if (b.system != system || b.rinex_band != code[1]) continue;
    if (std::strchr(b.attributes, code[2]) == nullptr) return out;
    out.kind = ObsCode::Kind::kSignal;
    out.band = b.band;
    return out;
  }
  if (other_band(system, code[1])) out.kind = ObsCode::Kind::kOther;
  return out;
}

const SignalInfo* ubx_signal(int gnss_id, int sig_id) {
  for (const SignalInfo& s : ubx_signals()) {
    if (s.ubx_gnss_id == gnss_id && s.ubx_sig_id == sig_id) return &s;
  }
  return nullptr;
}

std::string rinex_signal_code(const SignalInfo& s) {
  return std::string(1, band_info(s.band).rinex_band) + s.attribute;
}

std::optional<Band> band_from_name(char system, const std::string& name) {
  for (const BandInfo& b : all_bands()) {
    if (b.system == system && name == b.name) return b.band;
  }
  return std::nullopt;
}

std::optional<std::string> system_letters(const std::string& list, const std::string& allowed, std::string& error) {
  std::string letters;
  for (const char c : list) {
    if (c == ',') continue;
    if (allowed.find(c) == std::string::npos) {
      std::string names;
      for (const char a : allowed) names += (names.empty() ? "" : ", ") + std::string(1, a);
      error = std::string("unsupported system '") + c + "' (" + names + ")";
      return std::nullopt;
    }
    letters.push_back(c);
  }
  if (letters.empty()) {
    error = "empty";
    return std::nullopt;
  }
  return letters;
}

}  // namespace wns::gnss
