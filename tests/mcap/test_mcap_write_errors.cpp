// A writer whose file cannot grow (a full disk, here a file size limit):
// the record that does not fit is cut off, and what was written before stays
// readable.
#include "file_size_limit.hpp"
#include "sample_files.hpp"

#include "wns/mcap/recover.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace wns::mcap {
namespace {

using wns::test::FileSizeLimit;

constexpr int kPerChunk = 10;

/// Messages of 200 bytes each, so that a chunk is much larger than the summary.
std::vector<test::SampleMessage> large_messages(int n) {
  auto out = test::sample_messages(n);
  for (auto& m : out) m.data.assign(200, static_cast<std::uint8_t>(m.sequence));
  return out;
}

WriterOptions uncompressed() {
  WriterOptions o;
  o.compression = Compression::kNone;
  o.chunk_size_bytes = 1U << 20;  // chunks only on flush_chunk
  return o;
}

/// Writes kPerChunk messages per chunk; returns the file offset after each chunk, or where a flush threw.
std::vector<std::uint64_t> write_chunks(Writer& w, const std::vector<test::SampleMessage>& messages,
                                        std::string* error = nullptr) {
  std::vector<std::uint64_t> ends;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const auto& m = messages[i];
    w.write(m.channel, m.sequence, m.log_time_ns, m.publish_time_ns, m.data.data(), m.data.size());
    if ((i + 1) % kPerChunk == 0) {
      try {
        w.flush_chunk();
      } catch (const McapError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::kIo);
        if (error != nullptr) *error = e.what();
        return ends;
      }
      ends.push_back(w.bytes_written());
    }
  }
  return ends;
}

/// The end offset of every chunk when nothing fails.
std::vector<std::uint64_t> chunk_ends(const std::string& dir, const std::vector<test::SampleMessage>& messages) {
  Writer w(dir + "/reference.mcap", uncompressed());
  test::write_sample(w, {});
  return write_chunks(w, messages);
}

TEST(McapWriteErrors, AChunkThatDoesNotFitIsCutOffAndTheFileClosesWithTheChunksBefore) {
  const std::string dir = test::temp_dir();
  const auto messages = large_messages(4 * kPerChunk);
  const auto ends = chunk_ends(dir, messages);
  ASSERT_EQ(ends.size(), 4U);
  std::string error;
  {
    // Room for two chunks and half of the third: enough for the summary once the third is dropped.
    FileSizeLimit limit(ends[1] + (ends[2] - ends[1]) / 2);
    Writer w(dir + "/full.mcap", uncompressed());
    test::write_sample(w, {});
    const auto written = write_chunks(w, messages, &error);
    EXPECT_EQ(written.size(), 2U);
    EXPECT_NE(error.find(dir + "/full.mcap.part"), std::string::npos) << error;
    EXPECT_EQ(std::filesystem::file_size(w.temp_path()), ends[1]) << "the partial chunk is not cut off";
    const auto discarded = w.discard_chunk();
    EXPECT_EQ(discarded.at(0) + discarded.at(1), static_cast<std::uint64_t>(kPerChunk));
    EXPECT_EQ(w.message_count(), 2U * kPerChunk);
    w.close();
  }
  Reader r = Reader::open_file(dir + "/full.mcap");
  ScanResult result;
  const auto got = test::read_all(r, &result);  // strict: a valid file
  ASSERT_EQ(got.size(), 2U * kPerChunk);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(test::same(got[i], messages[i])) << i;
  EXPECT_EQ(result.statistics.message_count, 2U * kPerChunk);
  EXPECT_EQ(result.statistics.message_end_time_ns, messages[2 * kPerChunk - 1].log_time_ns);
}

TEST(McapWriteErrors, WithoutRoomForTheSummaryTheFileStaysRecoverableUpToItsLastChunk) {
  const std::string dir = test::temp_dir();
  const auto messages = large_messages(4 * kPerChunk);
  const auto ends = chunk_ends(dir, messages);
  ASSERT_EQ(ends.size(), 4U);
  {
    FileSizeLimit limit(ends[1] + 10);
    Writer w(dir + "/full.mcap", uncompressed());
    test::write_sample(w, {});
    EXPECT_EQ(write_chunks(w, messages).size(), 2U);
    w.discard_chunk();
    EXPECT_THROW(w.close(), McapError);
    EXPECT_FALSE(w.is_open());
    EXPECT_EQ(std::filesystem::file_size(w.temp_path()), ends[1]) << "the partial summary is not cut off";
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/full.mcap"));
  const RecoverReport report = recover(dir + "/full.mcap.part", dir + "/recovered.mcap", WriterOptions{});
  EXPECT_EQ(report.messages, 2U * kPerChunk);
  EXPECT_EQ(report.chunks, 2U);
  Reader r = Reader::open_file(dir + "/recovered.mcap");
  const auto got = test::read_all(r);
  ASSERT_EQ(got.size(), 2U * kPerChunk);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(test::same(got[i], messages[i])) << i;
}

TEST(McapWriteErrors, AChunkThatFailedIsWrittenWhenRetriedWithRoom) {
  const std::string dir = test::temp_dir();
  const auto messages = large_messages(3 * kPerChunk);
  const auto ends = chunk_ends(dir, messages);
  Writer w(dir + "/retry.mcap", uncompressed());
  test::write_sample(w, {});
  {
    FileSizeLimit limit(ends[1] + 10);
    EXPECT_EQ(write_chunks(w, messages).size(), 2U);
  }
  w.flush_chunk();  // the third chunk, still held, now fits
  w.close();
  Reader r = Reader::open_file(dir + "/retry.mcap");
  EXPECT_EQ(test::read_all(r).size(), 3U * kPerChunk);
}

TEST(McapWriteErrors, AFileWhoseHeaderCannotBeWrittenIsNotLeftBehind) {
  const std::string dir = test::temp_dir();
  {
    FileSizeLimit limit(4);
    EXPECT_THROW(Writer(dir + "/none.mcap", uncompressed()), McapError);
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/none.mcap.part"));
}

}  // namespace
}  // namespace wns::mcap
