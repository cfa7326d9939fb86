#include "wns/gnss/ubx_nav.hpp"

#include "ubx_layout.hpp"
#include "wns/gnss/inav.hpp"
#include "wns/gnss/lnav.hpp"

#include <array>
#include <cstring>

namespace wns::gnss {

bool decode_sfrbx(const UbxFrame& f, SfrbxMessage& out, std::string& error) {
  // An 8-byte header, numWords at byte 4, then the 4-byte words.
  constexpr UbxBlockLayout kSfrbx{kUbxClassRxm, kUbxIdRxmSfrbx, "RXM-SFRBX", 8, 4, 4, "words"};
  const std::optional<std::size_t> count = ubx_block_count(f, kSfrbx, error);
  if (!count) return false;
  const std::vector<std::uint8_t>& p = f.payload;
  const std::size_t num = *count;
  out = SfrbxMessage();
  out.system = ubx_system_of(p[0]);
  out.prn = p[1];
  out.signal_id = p[2];
  out.frequency_id = p[3];
  out.channel = p[5];
  out.version = p[6];
  out.words.resize(num);
  for (std::size_t k = 0; k < num; ++k) std::memcpy(&out.words[k], p.data() + 8 + 4 * k, 4);  // little-endian host
  return true;
}

// Measurements of a gnssId / sigId the F9 interface description does not
// define (signals.hpp): counted, and named once per frame; the observation
// conversion leaves them out.
void UbxNavDecoder::count_unknown_signals(const RawxEpoch& e, long offset, UbxLog& log) const {
  std::string which;
  int n = 0;
  for (const RawxMeasurement& m : e.measurements) {
    if (!rawx_signal_code(m.system, m.signal_id).empty()) continue;
    ++n;
    which += std::string(which.empty() ? "" : ", ") + m.system + std::to_string(m.prn) + " sigId " +
             std::to_string(m.signal_id);
  }
  if (n == 0) return;
  log.counters.rawx_unknown_signals += n;
  log.errors.push_back(ParseError{name_, offset,
                                  "RAWX: " + std::to_string(n) +
                                      " measurement(s) of a signal the "
                                      "interface description does not define (" +
                                      which + "); not used"});
}

UbxNavDecoder::UbxNavDecoder(std::string name, int reference_week)
    : name_(std::move(name)),
      gps_(reference_week),
      gal_(reference_week),
      cnav_(reference_week),
      fnav_(reference_week),
      bds_(reference_week),
      reference_week_(reference_week) {}

UbxNavDecoder::~UbxNavDecoder() = default;

void UbxNavDecoder::add(const UbxFrame& f, UbxLog& log) {
  std::string err;
  if (f.msg_class == kUbxClassRxm && f.msg_id == kUbxIdRxmRawx) {
    RawxEpoch e;
    if (!decode_rawx(f, e, err)) return reject(log.counters.rejected_frames, f.offset, err + "; epoch dropped", log);
    count_unknown_signals(e, f.offset, log);
    gps_.set_reference_week(e.time.week);
    gal_.set_reference_week(e.time.week);
    cnav_.set_reference_week(e.time.week);
    fnav_.set_reference_week(e.time.week);
    bds_.set_reference_week(e.time.week);
    reference_week_ = e.time.week;
    log.rawx.push_back(std::move(e));
  } else if (f.msg_class == kUbxClassNav && f.msg_id == kUbxIdNavPvt) {
    NavPvt pvt;
    if (!decode_nav_pvt(f, pvt, err))
      return reject(log.counters.rejected_frames, f.offset, err + "; solution dropped", log);
    log.pvt.push_back(pvt);
  } else if (f.msg_class == kUbxClassRxm && f.msg_id == kUbxIdRxmSfrbx) {
    SfrbxMessage m;
    if (!decode_sfrbx(f, m, err))
      return reject(log.counters.rejected_frames, f.offset, err + "; subframe dropped", log);
    add_sfrbx(m, f.offset, log);
  }
}

void UbxNavDecoder::add_sfrbx(const SfrbxMessage& m, long offset, UbxLog& log) {
  const bool gps = m.system == 'G';
  const bool gal = m.system == 'E';
  const bool bds = m.system == 'C';
  if (gps && m.signal_id == 0 && m.words.size() == 10) {
    add_gps_lnav(m, offset, log);
  } else if (gps && (m.signal_id == kSigIdGpsL2Cl || m.signal_id == kSigIdGpsL2Cm || m.signal_id == kSigIdGpsL5I ||
                     m.signal_id == kSigIdGpsL5Q)) {
    add_gps_cnav(m, offset, log);
  } else if (gal && (m.signal_id == kSigIdGalE1B || m.signal_id == kSigIdGalE5bI)) {
    add_gal_inav(m, offset, log);
  } else if (gal && m.signal_id == kSigIdGalE5aI) {
    add_gal_fnav(m, offset, log);
  } else if (bds && m.signal_id <= kSigIdBdsB3I) {
    add_bds(m, offset, log);
  } else if (bds && m.signal_id == kSigIdBdsB1Cd && m.words.size() == kBcnav1Subframe2Words) {
    add_bds_cnav1(m, offset, log);
  } else {
    ++log.counters.other_messages;
  }
}

void UbxNavDecoder::reject(int& counter, long offset, const std::string& why, UbxLog& log) const {
  ++counter;
  log.errors.push_back(ParseError{name_, offset, why});
}

void UbxNavDecoder::emit(std::optional<Ephemeris> eph, const std::string& rejection, long offset, UbxLog& log,
                         int& counter) {
  if (eph) {
    eph->line = offset;
    log.ephemerides.push_back(*eph);
    ++counter;
  } else if (!rejection.empty()) {
    reject(log.counters.ephemerides_rejected, offset, rejection + "; ephemeris dropped", log);
  }
}

void UbxNavDecoder::add_gps_lnav(const SfrbxMessage& m, long offset, UbxLog& log) {
  std::string err;
  std::array<std::uint32_t, 10> w{};
  std::copy(m.words.begin(), m.words.end(), w.begin());
  const auto sf = check_lnav_subframe(m.prn, w, err);
  if (!sf) return reject(log.counters.gps_parity_failures, offset, err + "; subframe dropped", log);
  ++log.counters.gps_lnav_subframes;
  const int mismatches_before = gps_.iode_mismatches();
  if (auto eph = gps_.add(*sf)) {
    eph->message = NavMessage::kGpsLnav;
    eph->line = offset;
    log.ephemerides.push_back(*eph);
  }
  if (gps_.iode_mismatches() != mismatches_before) ++log.counters.gps_iode_mismatches;
  if (gps_.klobuchar().valid) {
    log.klobuchar_gps = gps_.klobuchar();
    lnav_klobuchar_ = true;
  }
}

void UbxNavDecoder::add_gps_cnav(const SfrbxMessage& m, long offset, UbxLog& log) {
  std::string err;
  const auto msg = check_cnav_message(m.prn, m.signal_id, m.words, err);
  if (!msg) return reject(log.counters.gps_cnav_rejected, offset, err + "; message dropped", log);
  ++log.counters.gps_cnav_messages;
  emit(cnav_.add(*msg, err), err, offset, log, log.counters.gps_cnav_ephemerides);
  // The same parameters as LNAV subframe 4 page 18: taken until LNAV gives them.
  if (!lnav_klobuchar_ && cnav_.klobuchar().valid) log.klobuchar_gps = cnav_.klobuchar();
}

void UbxNavDecoder::add_gal_inav(const SfrbxMessage& m, long offset, UbxLog& log) {
  std::string err;
  const auto w = check_inav_page(m.prn, m.signal_id, m.words, err);
  if (!w) return reject(log.counters.gal_inav_rejected, offset, err + "; page dropped", log);
  ++log.counters.gal_inav_words;
  const int mismatches_before = gal_.iodnav_mismatches();
  if (auto eph = gal_.add(*w)) {
    eph->message = NavMessage::kGalInav;
    emit(eph, "", offset, log, log.counters.gal_inav_ephemerides);
  }
  log.counters.gal_iodnav_mismatches += gal_.iodnav_mismatches() - mismatches_before;
  if (w->word_type == 5) {
    log.nequick_gal_valid = true;
    log.nequick_gal = gal_.nequick().ai;
  }
}

void UbxNavDecoder::add_gal_fnav(const SfrbxMessage& m, long offset, UbxLog& log) {
  std::string err;
  const auto page = check_fnav_page(m.prn, m.words, err);
  if (!page) return reject(log.counters.gal_fnav_rejected, offset, err + "; page dropped", log);
  ++log.counters.gal_fnav_pages;
  emit(fnav_.add(*page, err), err, offset, log, log.counters.gal_fnav_ephemerides);
  if (page->page_type == 1) {
    log.nequick_gal_valid = true;
    log.nequick_gal = fnav_.nequick().ai;
  }
}

void UbxNavDecoder::add_bds(const SfrbxMessage& m, long offset, UbxLog& log) {
  std::string err;
  const auto sf = check_bds_subframe(m.prn, m.signal_id, m.words, err);
  if (!sf) return reject(log.counters.bds_rejected, offset, err + "; subframe dropped", log);
  ++log.counters.bds_subframes;
  emit(bds_.add(*sf, err), err, offset, log, log.counters.bds_ephemerides);
  if (bds_.klobuchar().valid) log.klobuchar_bds = bds_.klobuchar();
}

void UbxNavDecoder::add_bds_cnav1(const SfrbxMessage& m, long offset, UbxLog& log) {
  std::string err;
  const auto eph = bcnav1_ephemeris(m.prn, m.words, reference_week_, err);
  if (!eph) return reject(log.counters.bds_cnav1_rejected, offset, err + "; subframe dropped", log);
  ++log.counters.bds_cnav1_subframes;
  // Every 18 s frame repeats the record: kept once per IODE and toe.
  const std::pair<double, double> key{eph->iode, eph->toe_sow_s};
  const auto last = bcnav1_last_.find(m.prn);
  if (last != bcnav1_last_.end() && last->second == key) return;
  bcnav1_last_[m.prn] = key;
  emit(eph, "", offset, log, log.counters.bds_cnav1_ephemerides);
}

UbxLog decode_ubx_log(const UbxStream& stream, const std::string& name) {
  UbxLog log;
  log.bytes_outside_frames = stream.bytes_outside_frames;
  log.errors = stream.errors;
  // The first RAWX week resolves the week numbers of subframes read before it.
  int reference_week = 0;
  for (const UbxFrame& f : stream.frames) {
    RawxEpoch e;
    std::string err;
    if (f.msg_class == kUbxClassRxm && f.msg_id == kUbxIdRxmRawx && decode_rawx(f, e, err)) {
      reference_week = e.time.week;
      break;
    }
  }
  UbxNavDecoder decoder(name, reference_week);
  for (const UbxFrame& f : stream.frames) decoder.add(f, log);
  return log;
}

UbxLog read_ubx_log(const std::string& path) {
  const UbxStream s = read_ubx(path);
  return decode_ubx_log(s, path);
}

ObsFile obs_file_from_ubx(const UbxLog& log) {
  ObsFile f;
  f.header.version = 3.04;
  f.header.file_system = 'M';
  f.header.receiver_type = "u-blox (UBX RXM-RAWX)";
  f.header.signal_strength_unit = "DBHZ";
  RawxObservations observations;
  for (const RawxEpoch& r : log.rawx) f.epochs.push_back(observations.next(r));
  return f;
}

NavFile nav_file_from_ubx(const UbxLog& log) {
  NavFile n;
  n.version = 3.04;
  n.klobuchar_gps = log.klobuchar_gps;
  n.nequick_gal = log.nequick_gal;
  n.ephemerides = log.ephemerides;
  return n;
}

}  // namespace wns::gnss
