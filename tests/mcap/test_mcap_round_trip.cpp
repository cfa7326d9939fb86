// Writer to reader: every message comes back unchanged and in order, with
// its channel, schema and times, for each compression; the summary agrees.
#include "sample_files.hpp"

#include "wns/mcap/crc32.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace wns::mcap {
namespace {

using test::read_all;
using test::sample_messages;
using test::write_sample_file;

TEST(McapCrc32, MatchesTheStandardCheckValue) {
  const char* text = "123456789";
  EXPECT_EQ(crc32_update(0, text, 9), 0xCBF43926U);
  EXPECT_EQ(crc32_update(crc32_update(0, text, 4), text + 4, 5), 0xCBF43926U);
}

class McapRoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(McapRoundTrip, ReadsBackEveryMessageInOrderWithItsChannelAndTimes) {
  const std::string dir = test::temp_dir();
  const auto messages = sample_messages(300);
  const std::string path = write_sample_file(dir + "/a.mcap", GetParam(), messages);
  Reader r = Reader::open_file(path);
  ScanResult result;
  const auto got = read_all(r, &result);
  ASSERT_EQ(got.size(), messages.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(test::same(got[i], messages[i])) << "message " << i;
  EXPECT_TRUE(result.has_footer);
  ASSERT_TRUE(result.has_statistics);
  EXPECT_EQ(result.statistics.message_count, 300U);
  EXPECT_EQ(result.statistics.channel_message_counts.at(0), 150U);
  EXPECT_EQ(result.statistics.message_start_time_ns, messages.front().log_time_ns);
  EXPECT_EQ(result.statistics.message_end_time_ns, messages.back().log_time_ns);
  EXPECT_GT(result.chunks, 10U);
  EXPECT_EQ(result.chunk_indexes.size(), result.chunks);
  EXPECT_EQ(*result.compressions.begin(), compression_name(GetParam()));
  ASSERT_EQ(r.channels().size(), 2U);
  EXPECT_EQ(r.channels().at(0).topic, "a");
  EXPECT_EQ(r.channels().at(0).metadata.at("qos_profile"), "imu_reader");
  EXPECT_EQ(r.schemas().at(r.channels().at(0).schema_id).name, "test::A");
  EXPECT_EQ(r.channels().at(1).schema_id, 0);
}

INSTANTIATE_TEST_SUITE_P(EachCompression, McapRoundTrip,
                         ::testing::Values(Compression::kNone, Compression::kZstd, Compression::kLz4));

TEST(McapWriter, WritesUnderATemporaryNameUntilClose) {
  const std::string dir = test::temp_dir();
  WriterOptions o;
  Writer w(dir + "/b.mcap", o);
  test::write_sample(w, sample_messages(5));
  EXPECT_EQ(w.temp_path(), dir + "/b.mcap.part");
  EXPECT_FALSE(std::ifstream(dir + "/b.mcap").good());
  w.close();
  EXPECT_TRUE(std::ifstream(dir + "/b.mcap").good());
  EXPECT_FALSE(std::ifstream(dir + "/b.mcap.part").good());
}

TEST(McapWriter, AnEmptyRecordingIsAValidFile) {
  const std::string dir = test::temp_dir();
  const std::string path = write_sample_file(dir + "/e.mcap", Compression::kZstd, {});
  Reader r = Reader::open_file(path);
  ScanResult result;
  EXPECT_TRUE(read_all(r, &result).empty());
  EXPECT_EQ(result.statistics.message_count, 0U);
  EXPECT_EQ(r.channels().size(), 2U);
}

TEST(McapWriter, AMessageOnAnUnknownChannelIsRefused) {
  const std::string dir = test::temp_dir();
  Writer w(dir + "/u.mcap", WriterOptions{});
  const std::uint8_t byte = 1;
  EXPECT_THROW(w.write(3, 0, 0, 0, &byte, 1), McapError);
}

TEST(McapWriter, TheFileStartsAndEndsWithTheMagic) {
  const std::string dir = test::temp_dir();
  const auto bytes = test::read_bytes(write_sample_file(dir + "/m.mcap", Compression::kNone, sample_messages(3)));
  ASSERT_GT(bytes.size(), 16U);
  EXPECT_EQ(std::memcmp(bytes.data(), kMagic, 8), 0);
  EXPECT_EQ(std::memcmp(bytes.data() + bytes.size() - 8, kMagic, 8), 0);
}

}  // namespace
}  // namespace wns::mcap
