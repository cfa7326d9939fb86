// Known answers of the delimited ImuBatch encoding, and decoding under any
// chunking of the byte stream.
#include "io_test_util.hpp"
#include "wearable_imu.pb.h"
#include "wns/io/frame_decoder.hpp"
#include "wns/io/frame_encoder.hpp"

#include <gtest/gtest.h>

namespace wns::io {
namespace {

using test::Collector;
using test::make_frame;

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out.push_back(static_cast<char>(v));
  return out;
}

TEST(Varint, WritesSevenBitGroupsLeastSignificantFirst) {
  std::string out;
  append_varint(out, 1);
  append_varint(out, 127);
  append_varint(out, 300);
  append_varint(out, 65536);
  EXPECT_EQ(out, bytes({0x01, 0x7F, 0xAC, 0x02, 0x80, 0x80, 0x04}));
}

// device "a", sequence 1, GPS time of week, one sample t 1.0 s, accel x 1.0.
const std::string kOneSampleFrame = bytes({0x17,                                      // length 23
                                           0x0A, 0x01, 'a',  0x10, 0x01, 0x18, 0x01,  // id, sequence, time base
                                           0x2A, 0x0E,                                // sample, 14 bytes
                                           0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,  // t_s 1.0 (double)
                                           0x15, 0x00, 0x00, 0x80, 0x3F});                        // accel x 1.0 (float)

TEST(FrameEncoder, WritesTheHandCheckedBytesOfAOneSampleFrame) {
  ImuFrame f;
  f.device_id = "a";
  f.sequence = 1;
  wns::pdr::ImuSample s;
  s.t_s = 1.0;
  s.accel_mps2 = Eigen::Vector3d(1.0, 0.0, 0.0);
  f.samples.push_back(s);
  EXPECT_EQ(encode_frame(f), kOneSampleFrame);
}

TEST(FrameDecoder, DecodesTheHandWrittenBytesOfAOneSampleFrame) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("test", kDefaultMaxFrameBytes, outlet);
  decoder.feed(kOneSampleFrame);
  ASSERT_EQ(c.frames.size(), 1u);
  const ImuFrame& f = c.frames[0];
  EXPECT_EQ(f.device_id, "a");
  EXPECT_EQ(f.sequence, 1u);
  EXPECT_EQ(f.time_base, TimeBase::kGpsTimeOfWeek);
  ASSERT_EQ(f.samples.size(), 1u);
  EXPECT_EQ(f.samples[0].t_s, 1.0);
  EXPECT_EQ(f.samples[0].accel_mps2, Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_FALSE(f.samples[0].has_gyro);
  EXPECT_EQ(decoder.buffered_bytes(), 0u);
  EXPECT_EQ(outlet.counters().frames, 1u);
  EXPECT_EQ(outlet.counters().samples, 1u);
}

TEST(FrameDecoder, RoundTripsSamplesWithGyroExactlyWhenValuesAreFloats) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("test", kDefaultMaxFrameBytes, outlet);
  const ImuFrame sent = make_frame("wearer-7", 42, 10);  // values exact in float
  decoder.feed(encode_frame(sent));
  ASSERT_EQ(c.frames.size(), 1u);
  const ImuFrame& got = c.frames[0];
  EXPECT_EQ(got.device_id, "wearer-7");
  EXPECT_EQ(got.sequence, 42u);
  ASSERT_EQ(got.samples.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(got.samples[i].t_s, sent.samples[i].t_s);
    EXPECT_EQ(got.samples[i].accel_mps2, sent.samples[i].accel_mps2);
    EXPECT_TRUE(got.samples[i].has_gyro);
    EXPECT_EQ(got.samples[i].gyro_radps, sent.samples[i].gyro_radps);
  }
}

TEST(FrameDecoder, DeliversTheSameFramesWhenFedOneByteAtATime) {
  std::string stream;
  for (std::uint64_t k = 0; k < 20; ++k) stream += encode_frame(make_frame("w", k, 1 + static_cast<int>(k % 7), k));
  Collector whole;
  Outlet whole_outlet(whole.handlers());
  FrameDecoder whole_decoder("whole", kDefaultMaxFrameBytes, whole_outlet);
  whole_decoder.feed(stream);

  Collector bytewise;
  Outlet outlet(bytewise.handlers());
  FrameDecoder decoder("bytewise", kDefaultMaxFrameBytes, outlet);
  for (char ch : stream) decoder.feed(std::string(1, ch));
  decoder.finish();

  ASSERT_EQ(whole.frames.size(), 20u);
  ASSERT_EQ(bytewise.frames.size(), 20u);
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_EQ(bytewise.frames[k].sequence, k);
    EXPECT_EQ(bytewise.frames[k].samples.size(), whole.frames[k].samples.size());
  }
  EXPECT_TRUE(bytewise.errors.empty());
  EXPECT_EQ(outlet.counters().bytes_discarded, 0u);
}

TEST(FrameDecoder, DeliversEachFrameAsSoonAsItsLastByteArrives) {
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("test", kDefaultMaxFrameBytes, outlet);
  const std::string frame = encode_frame(make_frame("w", 0, 3));
  decoder.feed(frame.substr(0, frame.size() - 1));
  EXPECT_TRUE(c.frames.empty());
  decoder.feed(frame.substr(frame.size() - 1));
  EXPECT_EQ(c.frames.size(), 1u);
}

TEST(FrameDecoder, AddsTheOffsetToDeviceMonotonicTimes) {
  wearable::ImuBatch batch;
  batch.set_device_id("w");
  batch.set_time_base(wearable::TIME_BASE_DEVICE_MONOTONIC);
  batch.set_time_offset_s(1000.0);
  batch.add_samples()->set_t_s(2.5);
  batch.add_samples()->set_t_s(2.75);
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("test", kDefaultMaxFrameBytes, outlet);
  decoder.feed(delimit(batch.SerializeAsString()));
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].time_base, TimeBase::kDeviceMonotonic);
  EXPECT_EQ(c.frames[0].samples[0].t_s, 1002.5);
  EXPECT_EQ(c.frames[0].samples[1].t_s, 1002.75);
}

TEST(FrameDecoder, AcceptsAFrameOfExactlyTheMaximumLength) {
  const std::string payload = serialize_batch(make_frame("w", 0, 5));
  Collector c;
  Outlet outlet(c.handlers());
  FrameDecoder decoder("test", payload.size(), outlet);
  decoder.feed(delimit(payload));
  EXPECT_EQ(c.frames.size(), 1u);
  EXPECT_TRUE(c.errors.empty());
}

}  // namespace
}  // namespace wns::io
