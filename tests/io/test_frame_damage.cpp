// Damaged streams: every bad frame is rejected and counted by reason, no
// good frame before or after the damage is lost, and the decoder finds the
// next frame whatever the chunking.
#include "io_test_util.hpp"
#include "wearable_imu.pb.h"
#include "wns/io/frame_decoder.hpp"
#include "wns/io/frame_encoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace wns::io {
namespace {

using test::Collector;
using test::make_frame;

std::string good(std::uint64_t sequence) { return encode_frame(make_frame("w", sequence, 4, 10.0 * sequence)); }

std::string nan_sample_frame() {
  ImuFrame f = make_frame("w", 900, 4);
  f.samples[2].accel_mps2.y() = std::numeric_limits<double>::quiet_NaN();
  return encode_frame(f);
}

std::string backwards_frame() {
  ImuFrame f = make_frame("w", 901, 4);
  f.samples[3].t_s = f.samples[1].t_s;  // 3 not after 2
  return encode_frame(f);
}

// good 0, bad varint, good 1, oversize, good 2, garbage, good 3, NaN, good 4,
// backwards, good 5.
std::string damaged_stream() {
  std::string s = good(0);
  s += std::string(5, static_cast<char>(0xFF));  // varint longer than 32 bits
  s += good(1);
  append_varint(s, 900000);  // exceeds 65536
  s += good(2);
  s += delimit(std::string(8, static_cast<char>(0xFF)));  // not a protobuf
  s += good(3);
  s += nan_sample_frame();
  s += good(4);
  s += backwards_frame();
  s += good(5);
  return s;
}

void expect_damage_counted(const Collector& c, const SourceCounters& n) {
  EXPECT_EQ(c.sequences(), (std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(n.frames, 6u);
  EXPECT_EQ(n.count(ErrorKind::kMalformedLength), 1u);
  EXPECT_EQ(n.count(ErrorKind::kOversize), 1u);
  EXPECT_EQ(n.count(ErrorKind::kParseFailure), 1u);
  EXPECT_EQ(n.count(ErrorKind::kNonFinite), 1u);
  EXPECT_EQ(n.count(ErrorKind::kTimeOrder), 1u);
  EXPECT_EQ(n.rejected(), 5u);
  EXPECT_EQ(c.errors.size(), 5u);
}

TEST(FrameDamage, BadFramesAreRejectedAndCountedWhileLaterGoodFramesArrive) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("tcp 127.0.0.1:5000", kDefaultMaxFrameBytes, outlet);
  decoder.feed(damaged_stream());
  decoder.finish();
  expect_damage_counted(c, outlet.counters());
}

TEST(FrameDamage, BadFramesAreRejectedAndCountedWhenFedOneByteAtATime) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("serial", kDefaultMaxFrameBytes, outlet);
  for (char ch : damaged_stream()) decoder.feed(std::string(1, ch));
  // Every good frame arrived before the end of the stream was known.
  EXPECT_EQ(c.frames.size(), 6u);
  decoder.finish();
  expect_damage_counted(c, outlet.counters());
}

TEST(FrameDamage, ErrorsNameThePlaceTheFrameAndTheReason) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("tcp 127.0.0.1:5000", 65536, outlet);
  std::string s = good(0);
  append_varint(s, 900000);
  decoder.feed(s);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_EQ(c.errors[0].kind, ErrorKind::kOversize);
  EXPECT_EQ(c.errors[0].text(), "tcp 127.0.0.1:5000 frame 2: length 900000 exceeds 65536");
  EXPECT_STREQ(to_string(c.errors[0].kind), "oversize");
}

TEST(FrameDamage, ATruncatedLastFrameIsCountedAtTheEndOfTheStream) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("serial", kDefaultMaxFrameBytes, outlet);
  const std::string last = good(1);
  decoder.feed(good(0) + last.substr(0, last.size() / 2));
  EXPECT_EQ(c.frames.size(), 1u);
  EXPECT_TRUE(c.errors.empty());
  decoder.finish();
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_EQ(c.errors[0].kind, ErrorKind::kTruncated);
  EXPECT_EQ(outlet.counters().bytes_discarded, last.size() / 2);
  EXPECT_EQ(decoder.buffered_bytes(), 0u);
}

TEST(FrameDamage, ALengthThatClaimsTooMuchDoesNotHoldBackTheFramesBehindIt) {
  // A corrupt prefix of 1000 (under the maximum), three stray bytes, then
  // good frames: they arrive at once, long before 1000 bytes have.
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("serial", kDefaultMaxFrameBytes, outlet);
  std::string s;
  append_varint(s, 1000);
  s += std::string(3, static_cast<char>(0xFF));
  const std::string good_1 = good(1);
  s += good_1 + good(2);
  decoder.feed(s);
  EXPECT_EQ(c.sequences(), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(outlet.counters().count(ErrorKind::kMalformedLength), 1u);
  EXPECT_EQ(outlet.counters().rejected(), 1u);
  EXPECT_EQ(outlet.counters().bytes_discarded, 5u);
}

TEST(FrameDamage, AFrameArrivingSlowlyIsNotMistakenForDamage) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("tcp", kDefaultMaxFrameBytes, outlet);
  const std::string big = encode_frame(make_frame("w", 3, 500));
  for (std::size_t i = 0; i < big.size(); i += 13) decoder.feed(big.substr(i, 13));
  EXPECT_EQ(c.sequences(), (std::vector<std::uint64_t>{3}));
  EXPECT_TRUE(c.errors.empty());
}

TEST(FrameDamage, MissingFieldsAndPartialGyroAreRejectedByName) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("udp", kDefaultMaxFrameBytes, outlet);
  wearable::ImuBatch batch;
  batch.set_time_base(wearable::TIME_BASE_GPS_TIME_OF_WEEK);
  batch.add_samples()->set_t_s(1.0);
  decoder.feed(delimit(batch.SerializeAsString()));  // no device id
  batch.set_device_id("w");
  batch.set_time_base(wearable::TIME_BASE_UNSPECIFIED);
  decoder.feed(delimit(batch.SerializeAsString()));  // no time base
  batch.set_time_base(wearable::TIME_BASE_GPS_TIME_OF_WEEK);
  batch.mutable_samples(0)->set_gyro_x_radps(0.1f);
  decoder.feed(delimit(batch.SerializeAsString()));  // gyro x only
  batch.clear_samples();
  decoder.feed(delimit(batch.SerializeAsString()));  // no samples
  batch.add_samples()->set_t_s(1.0);
  batch.set_device_id("w\xff");
  decoder.feed(delimit(batch.SerializeAsString()));  // not a device id
  decoder.feed(good(7));
  ASSERT_EQ(c.errors.size(), 5u);
  EXPECT_NE(c.errors[4].message.find("device_id"), std::string::npos);
  EXPECT_NE(c.errors[0].message.find("device_id"), std::string::npos);
  EXPECT_NE(c.errors[1].message.find("time_base"), std::string::npos);
  EXPECT_NE(c.errors[2].message.find("gyro"), std::string::npos);
  EXPECT_NE(c.errors[3].message.find("no samples"), std::string::npos);
  EXPECT_EQ(outlet.counters().count(ErrorKind::kMissingField), 5u);
  EXPECT_EQ(c.sequences(), (std::vector<std::uint64_t>{7}));
}

TEST(FrameDamage, AnInfiniteTimeOffsetIsRejectedNotAdded) {
  wearable::ImuBatch batch;
  batch.set_device_id("w");
  batch.set_time_base(wearable::TIME_BASE_DEVICE_MONOTONIC);
  batch.set_time_offset_s(std::numeric_limits<double>::infinity());
  batch.add_samples()->set_t_s(1.0);
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("udp", kDefaultMaxFrameBytes, outlet);
  decoder.feed(delimit(batch.SerializeAsString()));
  EXPECT_TRUE(c.frames.empty());
  EXPECT_EQ(outlet.counters().count(ErrorKind::kNonFinite), 1u);
}

TEST(FrameDamage, EqualSampleTimesAreOutOfOrder) {
  ImuFrame f = make_frame("w", 0, 3);
  f.samples[2].t_s = f.samples[1].t_s;
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("udp", kDefaultMaxFrameBytes, outlet);
  decoder.feed(encode_frame(f));
  EXPECT_EQ(outlet.counters().count(ErrorKind::kTimeOrder), 1u);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_NE(c.errors[0].message.find("sample 2"), std::string::npos);
}

TEST(FrameDamage, RandomGarbageBetweenFramesLosesNoGoodFrame) {
  std::uint32_t state = 12345;  // fixed-seed LCG
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<char>(state >> 24);
  };
  std::string s;
  for (std::uint64_t k = 0; k < 30; ++k) {
    s += good(k);
    if (k % 3 == 1)
      for (int i = 0; i < 40; ++i) s += next();
  }
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("serial", kDefaultMaxFrameBytes, outlet);
  for (std::size_t i = 0; i < s.size(); i += 7) decoder.feed(s.substr(i, 7));
  decoder.finish();
  std::vector<std::uint64_t> want;
  for (std::uint64_t k = 0; k < 30; ++k) want.push_back(k);
  EXPECT_EQ(c.sequences(), want);
  EXPECT_GE(outlet.counters().rejected(), 1u);
  EXPECT_LE(outlet.counters().rejected(), 10u);  // at most one per damaged region
}

}  // namespace
}  // namespace wns::io
