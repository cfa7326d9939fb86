// The recorder's file side when a write fails (a full disk, here a file size
// limit): the recording goes on in memory terms only, counting what it cannot
// write, and resumes in the next part file once there is room.
#include "file_size_limit.hpp"
#include "recorder.hpp"
#include "sample_files.hpp"
#include "wns/mcap/recover.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace wns::record {
namespace {

using wns::test::FileSizeLimit;

RecordOptions options(const std::string& output) {
  RecordOptions o;
  o.output = output;
  o.writer.compression = mcap::Compression::kNone;
  o.writer.chunk_size_bytes = 2000;
  return o;
}

std::vector<const raw::TopicInfo*> two_topics() { return {&raw::known_topics().at(0), &raw::known_topics().at(1)}; }

const std::vector<std::uint8_t> kSample(300, 7);

/// Writes n samples alternating between the two topics from log time t0 (1 ms apart).
void write_samples(RecordingFiles& f, int n, std::uint64_t t0) {
  for (int i = 0; i < n; ++i) f.write(static_cast<std::size_t>(i % 2), t0 + i * 1'000'000ULL, t0, kSample);
}

/// The messages of a closed file, or of the complete chunks of a file left without its summary.
std::uint64_t messages_in(const std::string& path) {
  const std::string suffix = ".part";
  if (path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return mcap::recover(path, path + ".recovered.mcap", mcap::WriterOptions{}).messages;
  }
  mcap::Reader r = mcap::Reader::open_file(path);
  return mcap::test::read_all(r).size();
}

TEST(RecordingFilesOnAFullDisk, CountsWhatItCannotWriteAndResumesInTheNextPartFile) {
  const std::string dir = mcap::test::temp_dir();
  const std::string first = dir + "/r.mcap";
  std::uint64_t header_bytes = 0;
  std::string kept;
  std::uint64_t messages = 0;
  {
    FileSizeLimit limit(40'000);  // the header (two IDL schemas) and a few chunks
    RecordingFiles f(options(first), two_topics());
    header_bytes = f.bytes();
    int offered = 0;
    while (!f.suspended() && offered < 10'000) {
      write_samples(f, 10, 1'000'000'000ULL + offered * 1'000'000ULL);
      offered += 10;
    }
    ASSERT_TRUE(f.suspended()) << "40 kB never filled";
    EXPECT_NE(f.error().find(first + ".part"), std::string::npos) << f.error();
    EXPECT_GT(f.dropped(), 0U) << "the chunk that failed holds samples";
    const std::uint64_t dropped_at_failure = f.dropped();
    write_samples(f, 20, 2'000'000'000ULL);
    EXPECT_EQ(f.dropped(), dropped_at_failure + 20);
    EXPECT_EQ(f.dropped(0) + f.dropped(1), f.dropped());
    EXPECT_EQ(f.messages() + f.dropped(), static_cast<std::uint64_t>(offered) + 20);
    ASSERT_EQ(f.files().size(), 1U);
    EXPECT_TRUE(f.files()[0] == first || f.files()[0] == first + ".part") << f.files()[0];
    EXPECT_NE(f.error_file_note().find(f.files()[0]), std::string::npos) << f.error_file_note();
    kept = f.files()[0];
    messages = f.messages();

    FileSizeLimit still_full(header_bytes / 2);
    EXPECT_FALSE(f.try_resume());
    EXPECT_TRUE(f.suspended());
    EXPECT_FALSE(std::filesystem::exists(dir + "/r_001.mcap.part")) << "a file that could not start is left behind";
  }
  EXPECT_EQ(messages_in(kept), messages) << "the first file holds every sample not counted as dropped";
}

TEST(RecordingFilesOnAFullDisk, WritesEverySampleAfterTheResumeIntoAValidFile) {
  const std::string dir = mcap::test::temp_dir();
  std::unique_ptr<RecordingFiles> f;
  std::uint64_t before = 0;
  {
    FileSizeLimit limit(30'000);
    f = std::make_unique<RecordingFiles>(options(dir + "/r.mcap"), two_topics());
    for (int i = 0; i < 1000 && !f->suspended(); ++i) write_samples(*f, 1, 1'000'000'000ULL + i * 1'000'000ULL);
    ASSERT_TRUE(f->suspended());
    before = f->messages();
  }
  const std::uint64_t dropped = f->dropped();
  ASSERT_TRUE(f->try_resume()) << f->error();
  EXPECT_EQ(f->current_file(), dir + "/r_001.mcap");
  write_samples(*f, 100, 3'000'000'000ULL);
  f->close();
  EXPECT_FALSE(f->suspended());
  EXPECT_EQ(f->dropped(), dropped) << "nothing dropped after the resume";
  ASSERT_EQ(f->files().size(), 2U);
  EXPECT_EQ(f->files()[1], dir + "/r_001.mcap");
  EXPECT_EQ(messages_in(f->files()[0]), before);
  EXPECT_EQ(messages_in(f->files()[1]), 100U);
  EXPECT_EQ(f->messages(), before + 100);
}

}  // namespace
}  // namespace wns::record
