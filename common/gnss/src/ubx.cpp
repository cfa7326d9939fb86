#include "wns/gnss/ubx.hpp"

#include "open_file.hpp"
#include "ubx_layout.hpp"
#include "wns/gnss/signals.hpp"

#include <cmath>
#include <cstring>
#include <iterator>

namespace wns::gnss {

namespace {

constexpr std::uint8_t kSync1 = 0xB5;
constexpr std::uint8_t kSync2 = 0x62;
constexpr std::size_t kMaxPayload = 8192;  // larger lengths are taken as a corrupted header

template <typename T>
T read_le(const std::vector<std::uint8_t>& p, std::size_t at) {
  T v;
  std::memcpy(&v, p.data() + at, sizeof(T));  // UBX is little-endian, as the supported hosts are
  return v;
}

}  // namespace

char ubx_system_of(int gnss_id) {
  switch (gnss_id) {
    case 0: return 'G';
    case 1: return 'S';
    case 2: return 'E';
    case 3: return 'C';
    case 5: return 'J';
    case 6: return 'R';
    default: return '?';
  }
}

void ubx_checksum(const std::uint8_t* data, std::size_t n, std::uint8_t& ck_a, std::uint8_t& ck_b) {
  unsigned a = 0;
  unsigned b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a = (a + data[i]) & 0xFF;
    b = (b + a) & 0xFF;
  }
  ck_a = static_cast<std::uint8_t>(a);
  ck_b = static_cast<std::uint8_t>(b);
}

UbxStream split_ubx(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  UbxFramer framer(name);
  UbxStream out;
  out.frames = framer.feed(bytes.data(), bytes.size());
  framer.finish();
  out.errors = framer.take_errors();
  out.bytes_outside_frames = framer.bytes_outside_frames();
  return out;
}

void UbxFramer::finish() {
  if (pending_.empty()) return;
  if (pending_.size() < 6) {
    errors_.push_back(ParseError{name_, pending_offset_, "data ends inside a UBX header; frame dropped"});
  } else {
    const std::size_t len = static_cast<std::size_t>(pending_[4]) | (static_cast<std::size_t>(pending_[5]) << 8);
    errors_.push_back(ParseError{name_, pending_offset_,
                                 "data ends inside a UBX frame (" + std::to_string(pending_.size()) + " of " +
                                     std::to_string(len + 8) + " bytes); frame dropped"});
  }
  ++bad_frames_;
  pending_offset_ += static_cast<long>(pending_.size());
  pending_.clear();
}

std::vector<UbxFrame> UbxFramer::feed(const std::uint8_t* data, std::size_t n) {
  pending_.insert(pending_.end(), data, data + n);
  std::vector<UbxFrame> out;
  const std::vector<std::uint8_t>& b = pending_;
  std::size_t i = 0;
  while (i < b.size()) {
    if (b[i] != kSync1 || (i + 1 < b.size() && b[i + 1] != kSync2)) {
      ++outside_;
      ++i;
      continue;
    }
    if (i + 6 > b.size()) break;  // the header is not all here yet
    const std::size_t len = static_cast<std::size_t>(b[i + 4]) | (static_cast<std::size_t>(b[i + 5]) << 8);
    const long offset = pending_offset_ + static_cast<long>(i);
    if (len > kMaxPayload) {
      errors_.push_back(ParseError{name_, offset, "UBX length " + std::to_string(len) + " too large; resyncing"});
      ++bad_frames_;
      ++i;
      continue;
    }
    if (i + 8 + len > b.size()) break;  // wait for the rest of the frame
    std::uint8_t ck_a = 0;
    std::uint8_t ck_b = 0;
    ubx_checksum(b.data() + i + 2, 4 + len, ck_a, ck_b);
    if (ck_a != b[i + 6 + len] || ck_b != b[i + 7 + len]) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "UBX checksum mismatch in class 0x%02X id 0x%02X; frame dropped", b[i + 2],
                    b[i + 3]);
      errors_.push_back(ParseError{name_, offset, buf});
      ++bad_frames_;
      ++i;
      continue;
    }
    UbxFrame f;
    f.msg_class = b[i + 2];
    f.msg_id = b[i + 3];
    f.offset = offset;
    f.payload.assign(b.begin() + static_cast<long>(i + 6), b.begin() + static_cast<long>(i + 6 + len));
    out.push_back(std::move(f));
    i += 8 + len;
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(i));
  pending_offset_ += static_cast<long>(i);
  return out;
}

UbxStream read_ubx(const std::string& path) {
  const auto whole_file = [&path](std::istream& in) {
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return split_ubx(bytes, path);
  };
  return parse_opened_file<UbxStream>(path, whole_file, std::ios::binary);
}

std::optional<std::size_t> ubx_block_count(const UbxFrame& f, const UbxBlockLayout& layout, std::string& error) {
  const std::vector<std::uint8_t>& p = f.payload;
  if (f.msg_class != layout.msg_class || f.msg_id != layout.msg_id) {
    error = std::string("not ") + layout.name;
    return std::nullopt;
  }
  if (p.size() < layout.header_bytes) {
    error = std::string(layout.name) + " shorter than its " + std::to_string(layout.header_bytes) + "-byte header";
    return std::nullopt;
  }
  const std::size_t num = p[layout.count_at];
  if (p.size() != layout.header_bytes + layout.block_bytes * num) {
    error = std::string(layout.name) + " length " + std::to_string(p.size()) + " does not match " +
            std::to_string(num) + " " + layout.blocks;
    return std::nullopt;
  }
  return num;
}

bool decode_rawx(const UbxFrame& f, RawxEpoch& out, std::string& error) {
  // A 16-byte header, numMeas at byte 11, then 32 bytes per measurement.
  constexpr UbxBlockLayout kRawx{kUbxClassRxm, kUbxIdRxmRawx, "RXM-RAWX", 16, 11, 32, "measurements"};
  const std::optional<std::size_t> count = ubx_block_count(f, kRawx, error);
  if (!count) return false;
  const std::vector<std::uint8_t>& p = f.payload;
  const std::size_t num = *count;
  const double rcv_tow_s = read_le<double>(p, 0);
  if (!(rcv_tow_s >= 0.0 && rcv_tow_s <= kSecondsPerWeek_s)) {
    error = "RXM-RAWX rcvTow " + std::to_string(rcv_tow_s) + " s is not a time of week";
    return false;
  }
  out = RawxEpoch();
  out.time = add_seconds(GpsTime{read_le<std::uint16_t>(p, 8), 0.0}, rcv_tow_s);
  out.leap_seconds = static_cast<std::int8_t>(p[10]);
  out.leap_seconds_valid = (p[12] & 0x01) != 0;
  out.clock_reset = (p[12] & 0x02) != 0;
  for (std::size_t k = 0; k < num; ++k) {
    const std::size_t o = 16 + 32 * k;
    RawxMeasurement m;
    m.pseudorange_m = read_le<double>(p, o);
    m.carrier_phase_cycles = read_le<double>(p, o + 8);
    m.doppler_hz = read_le<float>(p, o + 16);
    m.system = ubx_system_of(p[o + 20]);
    m.prn = p[o + 21];
    m.signal_id = p[o + 22];
    m.glonass_frequency = static_cast<int>(p[o + 23]) - 7;
    m.lock_time_s = read_le<std::uint16_t>(p, o + 24) * 1e-3;
    m.cn0_dbhz = p[o + 26];
    m.pseudorange_sigma_m = 0.01 * std::pow(2.0, p[o + 27] & 0x0F);
    const std::uint8_t trk = p[o + 30];
    m.carrier_phase_sigma_cycles = 0.004 * (p[o + 28] & 0x0F);
    m.pseudorange_valid = (trk & 0x01) != 0;
    m.carrier_phase_valid = (trk & 0x02) != 0;
    m.half_cycle_valid = (trk & 0x04) != 0;
    m.half_cycle_subtracted = (trk & 0x08) != 0;
    out.measurements.push_back(m);
  }
  return true;
}

bool decode_nav_pvt(const UbxFrame& f, NavPvt& out, std::string& error) {
  const std::vector<std::uint8_t>& p = f.payload;
  if (f.msg_class != kUbxClassNav || f.msg_id != kUbxIdNavPvt) {
    error = "not NAV-PVT";
    return false;
  }
  if (p.size() != 92) {
    error = "NAV-PVT length " + std::to_string(p.size()) + " is not 92";
    return false;
  }
  out = NavPvt();
  out.itow_ms = read_le<std::uint32_t>(p, 0);
  out.utc =
      CalendarTime{read_le<std::uint16_t>(p, 4), p[6], p[7], p[8], p[9], p[10] + read_le<std::int32_t>(p, 16) * 1e-9};
  out.fix_type = p[20];
  out.gnss_fix_ok = (p[21] & 0x01) != 0;
  out.satellites = p[23];
  out.lon_deg = read_le<std::int32_t>(p, 24) * 1e-7;
  out.lat_deg = read_le<std::int32_t>(p, 28) * 1e-7;
  out.height_m = read_le<std::int32_t>(p, 32) * 1e-3;
  out.h_acc_m = read_le<std::uint32_t>(p, 40) * 1e-3;
  out.v_acc_m = read_le<std::uint32_t>(p, 44) * 1e-3;
  for (int k = 0; k < 3; ++k)
    out.vel_ned_mps[k] = read_le<std::int32_t>(p, 48 + 4 * static_cast<std::size_t>(k)) * 1e-3;
  return true;
}

std::string rawx_signal_code(char system, int signal_id) {
  for (const SignalInfo& sig : ubx_signals()) {
    if (sig.system == system && sig.ubx_sig_id == signal_id) return rinex_signal_code(sig);
  }
  return "";
}

ObsEpoch RawxObservations::next(const RawxEpoch& rawx) {
  ObsEpoch e;
  e.time = rawx.time;
  for (const RawxMeasurement& m : rawx.measurements) {
    const std::string code = rawx_signal_code(m.system, m.signal_id);
    if (code.empty()) continue;
    ObsSatellite* sat = nullptr;
    for (ObsSatellite& s : e.satellites) {
      if (s.system == m.system && s.prn == m.prn) sat = &s;
    }
    if (!sat) {
      e.satellites.push_back(ObsSatellite{m.system, m.prn, {}});
      sat = &e.satellites.back();
    }
    if (m.pseudorange_valid) sat->values.push_back(ObsValue{"C" + code, m.pseudorange_m, 0, 0});
    sat->values.push_back(ObsValue{"D" + code, m.doppler_hz, 0, 0});
    sat->values.push_back(ObsValue{"S" + code, m.cn0_dbhz, 0, 0});
    if (!m.carrier_phase_valid || m.carrier_phase_cycles == 0.0 ||
        m.carrier_phase_sigma_cycles > 0.004 * kMaxCarrierPhaseStdev + 1e-9)
      continue;
    const auto key = std::make_tuple(m.system, m.prn, m.signal_id);
    const auto it = locks_.find(key);
    const bool slip = m.lock_time_s <= 0.0 || it == locks_.end() || m.lock_time_s < it->second.lock_time_s ||
                      m.half_cycle_subtracted != it->second.half_cycle_subtracted;
    locks_[key] = Lock{m.lock_time_s, m.half_cycle_subtracted};
    const int lli = (slip ? 1 : 0) | (m.half_cycle_valid ? 0 : 2);
    sat->values.push_back(ObsValue{"L" + code, m.carrier_phase_cycles, lli, 0});
  }
  return e;
}

}  // namespace wns::gnss
