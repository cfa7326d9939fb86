// A writer killed after some chunks: its temporary file is refused by a
// strict scan as truncated, and recovery rewrites every complete chunk's
// messages into a valid file.
#include "sample_files.hpp"

#include "wns/mcap/recover.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace wns::mcap {
namespace {

using test::sample_messages;

/// Writes messages into a writer that is never closed, and copies its temporary file as a kill would leave it.
std::string killed_writer_file(const std::string& dir, const std::vector<test::SampleMessage>& messages,
                               std::size_t flushed) {
  WriterOptions o;
  o.chunk_size_bytes = 1U << 20;  // chunks only on flush_chunk
  auto w = std::make_unique<Writer>(dir + "/k.mcap", o);
  test::write_sample(*w, std::vector<test::SampleMessage>(messages.begin(), messages.begin() + flushed));
  w->flush_chunk();
  for (std::size_t i = flushed; i < messages.size(); ++i) {
    const auto& m = messages[i];
    w->write(m.channel, m.sequence, m.log_time_ns, m.publish_time_ns, m.data.data(), m.data.size());
  }
  const std::string copy = dir + "/killed.mcap.part";
  std::filesystem::copy_file(w->temp_path(), copy);
  return copy;  // the writer's own file is closed at the end of the test; the copy is what a kill leaves
}

TEST(McapRecover, AKilledWritersFileIsRefusedAsTruncated) {
  const std::string dir = test::temp_dir();
  const std::string part = killed_writer_file(dir, sample_messages(50), 30);
  Reader r = Reader::open_file(part);
  try {
    r.scan({});
    FAIL() << "a strict scan accepted an unclosed file";
  } catch (const McapError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kTruncated) << e.what();
  }
}

TEST(McapRecover, RewritesEveryCompleteChunkIntoAValidFile) {
  const std::string dir = test::temp_dir();
  const auto messages = sample_messages(50);
  const std::string part = killed_writer_file(dir, messages, 30);
  const RecoverReport report = recover(part, dir + "/out.mcap", WriterOptions{});
  EXPECT_EQ(report.messages, 30U);
  EXPECT_FALSE(report.was_complete);
  Reader r = Reader::open_file(dir + "/out.mcap");
  const auto got = test::read_all(r);  // strict: the output is valid
  ASSERT_EQ(got.size(), 30U);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(test::same(got[i], messages[i])) << i;
  EXPECT_EQ(r.channels().at(0).topic, "a");
  EXPECT_EQ(r.schemas().at(1).name, "test::A");
}

TEST(McapRecover, KeepsTheChunksBeforeOneCutInTheMiddle) {
  const std::string dir = test::temp_dir();
  const auto messages = sample_messages(100);
  const std::string path = test::write_sample_file(dir + "/c.mcap", Compression::kZstd, messages, 300);
  Reader whole = Reader::open_file(path);
  const ScanResult full = whole.scan({});
  ASSERT_GE(full.chunk_indexes.size(), 4U);
  const ChunkIndex& third = full.chunk_indexes[2];
  auto bytes = test::read_bytes(path);
  bytes.resize(static_cast<std::size_t>(third.chunk_start_offset + third.chunk_length / 2));
  test::write_bytes(dir + "/cut.mcap", bytes);
  const RecoverReport report = recover(dir + "/cut.mcap", dir + "/out.mcap", WriterOptions{});
  EXPECT_NE(report.problem.find("truncated"), std::string::npos) << report.problem;
  EXPECT_NE(report.problem.find("runs past the end of the file"), std::string::npos) << report.problem;
  EXPECT_EQ(report.chunks, 2U);
  Reader r = Reader::open_file(dir + "/out.mcap");
  const auto got = test::read_all(r);
  ASSERT_FALSE(got.empty());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(test::same(got[i], messages[i])) << i;
}

TEST(McapRecover, AWholeFileIsCopiedComplete) {
  const std::string dir = test::temp_dir();
  const auto messages = sample_messages(20);
  const std::string path = test::write_sample_file(dir + "/w.mcap", Compression::kLz4, messages);
  const RecoverReport report = recover(path, dir + "/out.mcap", WriterOptions{});
  EXPECT_TRUE(report.was_complete) << report.problem;
  EXPECT_EQ(report.messages, 20U);
}

TEST(McapRecover, AFileWithoutTheMagicCannotBeRecovered) {
  const std::string dir = test::temp_dir();
  test::write_bytes(dir + "/junk.mcap", {1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  EXPECT_THROW(recover(dir + "/junk.mcap", dir + "/out.mcap", WriterOptions{}), McapError);
}

}  // namespace
}  // namespace wns::mcap
