#include "data_files.hpp"

#include <wns/gnss/ubx.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace wns::gnss {
namespace {

const char* kLongmontUbx = "walk-longmont-2025/gnss_1730.ubx";

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int count(const UbxStream& s, int cls, int id) {
  int n = 0;
  for (const UbxFrame& f : s.frames) n += f.msg_class == cls && f.msg_id == id;
  return n;
}

}  // namespace

// CFG-MSG poll for NMEA VTG (class 06 id 01, length 2, payload F0 05), summed by hand:
// a = 06+01+02+00+F0+05 = FE; b = 06+07+09+09+F9+FE = 416 = 0x16 (mod 256).
TEST(Ubx, ChecksumIsTheFletcherSumOverClassIdLengthAndPayload) {
  const std::uint8_t d[] = {0x06, 0x01, 0x02, 0x00, 0xF0, 0x05};
  std::uint8_t a = 0;
  std::uint8_t b = 0;
  ubx_checksum(d, sizeof d, a, b);
  EXPECT_EQ(a, 0xFE);
  EXPECT_EQ(b, 0x16);
}

// The Longmont log: 536 RAWX epochs at 4 Hz from 2025-08-28 17:30:40 GPST
// (GPS week 2381, Thursday: time of week 4 * 86400 + 63040 s = 408640 s), NMEA in between.
TEST(Ubx, LongmontLogSplitsIntoCheckedFramesWithKnownEpochs) {
  const UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  EXPECT_TRUE(s.errors.empty()) << (s.errors.empty() ? "" : to_string(s.errors[0]));
  EXPECT_GT(s.bytes_outside_frames, 0);  // NMEA sentences
  EXPECT_EQ(count(s, 0x02, 0x15), 536);
  EXPECT_GT(count(s, 0x02, 0x13), 0);  // RXM-SFRBX
  EXPECT_GT(count(s, 0x01, 0x07), 0);  // NAV-PVT
  RawxEpoch first;
  bool found = false;
  for (const UbxFrame& f : s.frames) {
    std::string err;
    if (f.msg_class == 0x02 && f.msg_id == 0x15) {
      ASSERT_TRUE(decode_rawx(f, first, err)) << err;
      found = true;
      break;
    }
  }
  ASSERT_TRUE(found);
  EXPECT_EQ(first.time.week, 2381);
  EXPECT_NEAR(first.time.tow_s, 408640.0, 1.0);
  EXPECT_EQ(first.leap_seconds, 18);
  ASSERT_FALSE(first.measurements.empty());
  for (const RawxMeasurement& m : first.measurements) {
    if (!m.pseudorange_valid) continue;
    EXPECT_GT(m.pseudorange_m, 1.8e7);
    EXPECT_LT(m.pseudorange_m, 4.5e7);
    EXPECT_GT(m.cn0_dbhz, 10.0);
  }
  // NAV-PVT: the receiver's own fix near the walk (40.0967 N, 105.1472 W, 1601 m).
  for (const UbxFrame& f : s.frames) {
    if (f.msg_class != 0x01 || f.msg_id != 0x07) continue;
    NavPvt pvt;
    std::string err;
    ASSERT_TRUE(decode_nav_pvt(f, pvt, err)) << err;
    if (pvt.fix_type != 3) continue;
    EXPECT_NEAR(pvt.lat_deg, 40.0967, 0.001);
    EXPECT_NEAR(pvt.lon_deg, -105.1472, 0.001);
    EXPECT_NEAR(pvt.height_m, 1601.0, 50.0);  // the first 3D fix of a cold start: 1580 m
    EXPECT_EQ(pvt.utc.year, 2025);
    break;
  }
}

TEST(Ubx, ACorruptedByteLosesOnlyItsFrame) {
  std::vector<std::uint8_t> bytes = file_bytes(test::real_data(kLongmontUbx));
  const UbxStream full = split_ubx(bytes, "walk.ubx");
  const UbxFrame& victim = full.frames[100];
  bytes[static_cast<std::size_t>(victim.offset) + 6 + victim.payload.size() / 2] ^= 0x5A;
  const UbxStream s = split_ubx(bytes, "walk.ubx");
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_EQ(s.errors[0].line, victim.offset);
  EXPECT_NE(s.errors[0].message.find("checksum"), std::string::npos);
  EXPECT_EQ(s.frames.size(), full.frames.size() - 1);
  EXPECT_EQ(s.frames[100].offset, full.frames[101].offset);
}

TEST(Ubx, TruncationKeepsEveryFrameBeforeTheCut) {
  std::vector<std::uint8_t> bytes = file_bytes(test::real_data(kLongmontUbx));
  const UbxStream full = split_ubx(bytes, "walk.ubx");
  const UbxFrame& cut_in = full.frames[500];
  bytes.resize(static_cast<std::size_t>(cut_in.offset) + 10);
  const UbxStream s = split_ubx(bytes, "walk.ubx");
  EXPECT_EQ(s.frames.size(), 500u);
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_EQ(s.errors[0].line, cut_in.offset);
  EXPECT_NE(s.errors[0].message.find("frame dropped"), std::string::npos);
}

TEST(Ubx, RawxOfTheWrongLengthIsRejectedWithTheReason) {
  UbxFrame f;
  f.msg_class = 0x02;
  f.msg_id = 0x15;
  f.payload.assign(16 + 31, 0);
  f.payload[11] = 1;
  RawxEpoch e;
  std::string err;
  EXPECT_FALSE(decode_rawx(f, e, err));
  EXPECT_NE(err.find("does not match 1 measurements"), std::string::npos);
}

// Found by fuzz_ubx: a NaN (or 1e300) rcvTow overflowed the week number (undefined behaviour).
TEST(Ubx, RawxWhoseRcvTowIsNotATimeOfWeekIsRejectedWithTheReason) {
  for (double tow_s : {std::nan(""), 1e300, -1.0, 604800.5}) {
    UbxFrame f;
    f.msg_class = 0x02;
    f.msg_id = 0x15;
    f.payload.assign(16, 0);
    std::memcpy(f.payload.data(), &tow_s, sizeof tow_s);
    RawxEpoch e;
    std::string err;
    EXPECT_FALSE(decode_rawx(f, e, err)) << tow_s;
    EXPECT_NE(err.find("is not a time of week"), std::string::npos) << err;
  }
  UbxFrame f;
  f.msg_class = 0x02;
  f.msg_id = 0x15;
  f.payload.assign(16, 0);
  const double tow_s = 604799.75;
  std::memcpy(f.payload.data(), &tow_s, sizeof tow_s);
  RawxEpoch e;
  std::string err;
  ASSERT_TRUE(decode_rawx(f, e, err)) << err;
  EXPECT_EQ(e.time.tow_s, 604799.75);
}

}  // namespace wns::gnss

#include <wns/gnss/ubx_nav.hpp>

#include <random>

namespace wns::gnss {
namespace {

// A receiver's stream read in pieces of any size (serial reads, TCP segments)
// gives the frames, epochs and ephemerides of the whole log read at once,
// with a corrupted byte costing only its frame in both.
TEST(UbxFramer, PiecesOfAnySizeGiveTheFramesEpochsAndEphemeridesOfTheWholeLog) {
  std::vector<std::uint8_t> bytes = file_bytes(test::real_data(kLongmontUbx));
  bytes[bytes.size() / 3] ^= 0x5A;
  const UbxStream whole = split_ubx(bytes, "log");
  const UbxLog whole_log = decode_ubx_log(whole, "log");
  ASSERT_FALSE(whole_log.rawx.empty());

  UbxFramer framer("log");
  UbxNavDecoder decoder("log", whole_log.rawx.front().time.week);
  UbxLog live;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::size_t> piece(1, 700);
  std::size_t frames = 0;
  for (std::size_t i = 0; i < bytes.size();) {
    const std::size_t n = std::min(piece(rng), bytes.size() - i);
    for (const UbxFrame& f : framer.feed(bytes.data() + i, n)) {
      ASSERT_LT(frames, whole.frames.size());
      EXPECT_EQ(f.offset, whole.frames[frames].offset);
      EXPECT_EQ(f.payload, whole.frames[frames].payload);
      ++frames;
      decoder.add(f, live);
    }
    i += n;
  }
  EXPECT_EQ(frames, whole.frames.size());
  EXPECT_EQ(framer.bad_frames(), 1);
  EXPECT_EQ(framer.take_errors().size(), whole.errors.size());
  EXPECT_EQ(framer.bytes_outside_frames(), whole.bytes_outside_frames);
  EXPECT_EQ(live.rawx.size(), whole_log.rawx.size());
  ASSERT_EQ(live.ephemerides.size(), whole_log.ephemerides.size());
  for (std::size_t k = 0; k < live.ephemerides.size(); ++k) {
    EXPECT_EQ(live.ephemerides[k].prn, whole_log.ephemerides[k].prn);
    EXPECT_EQ(live.ephemerides[k].toe_sow_s, whole_log.ephemerides[k].toe_sow_s);
  }
  EXPECT_EQ(live.counters.gal_inav_words, whole_log.counters.gal_inav_words);
  EXPECT_EQ(live.counters.gps_lnav_subframes, whole_log.counters.gps_lnav_subframes);
}

}  // namespace
// RXM-RAWX measurements of a gnssId / sigId the F9 interface description
// does not define are counted and named with the frame's offset, not
// silently dropped; the defined ones of the same frame are kept.
TEST(UbxNav, RawxMeasurementsOfUndefinedSignalsAreCountedAndNamedWithTheirOffset) {
  UbxFrame f;
  f.msg_class = 0x02;
  f.msg_id = 0x15;
  f.offset = 1234;
  f.payload.assign(16 + 2 * 32, 0);
  const double tow_s = 408640.0;
  std::memcpy(f.payload.data(), &tow_s, sizeof tow_s);
  const std::uint16_t week = 2381;
  std::memcpy(f.payload.data() + 8, &week, sizeof week);
  f.payload[11] = 2;
  for (int k = 0; k < 2; ++k) {
    std::uint8_t* m = f.payload.data() + 16 + 32 * k;
    const double pr_m = 2.2e7 + k;
    std::memcpy(m, &pr_m, sizeof pr_m);
    m[20] = 0;               // GPS
    m[21] = 5;               // svId
    m[22] = k == 0 ? 0 : 9;  // L1 C/A; sigId 9 is not a GPS signal of the F9 description
    m[26] = 40;
    m[30] = 0x01;  // pseudorange valid
  }
  UbxLog log;
  UbxNavDecoder d("test.ubx", week);
  d.add(f, log);
  ASSERT_EQ(log.rawx.size(), 1u);
  EXPECT_EQ(log.counters.rawx_unknown_signals, 1);
  ASSERT_EQ(log.errors.size(), 1u);
  EXPECT_EQ(log.errors[0].line, 1234);
  EXPECT_NE(log.errors[0].message.find("G5 sigId 9"), std::string::npos) << log.errors[0].message;
  const ObsFile obs = obs_file_from_ubx(log);
  ASSERT_EQ(obs.epochs.size(), 1u);
  ASSERT_EQ(obs.epochs[0].satellites.size(), 1u);
  EXPECT_NE(obs.epochs[0].satellites[0].find("C1C"), nullptr);
  EXPECT_EQ(obs.epochs[0].satellites[0].values.size(), 3u);  // C1C, D1C, S1C of the defined signal only
}

TEST(UbxNav, TheLongmontLogHasNoUndefinedSignals) {
  const UbxLog log = read_ubx_log(test::real_data(kLongmontUbx));
  EXPECT_EQ(log.counters.rawx_unknown_signals, 0);
}

}  // namespace wns::gnss
