// The recorder's file side when a write fails (a full disk, here a file size
// limit): the recording goes on in memory terms only, counting what it cannot
// write, and resumes in the next part file once there is room.
#include "file_size_limit.hpp"
#include "recorder.hpp"
#include "sample_files.hpp"
#include "session.hpp"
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

std::vector<const dds::TopicInfo*> two_topics() { return {&dds::known_topics().at(0), &dds::known_topics().at(1)}; }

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

TEST(RecordingFilesOnAFullDisk, ResumesOnlyOnceTheRoomForTheNextFileHasComeBack) {
  constexpr std::uint64_t kNeed = 12'000;  // a header and two chunks
  // A write that failed for another reason (a file size limit, an i/o error): room for the next file will do.
  EXPECT_TRUE(room_to_resume(1'000'000, std::nullopt, kNeed));
  EXPECT_FALSE(room_to_resume(kNeed - 1, std::nullopt, kNeed));
  // A full disk: cutting the failed file back to its last chunk left 20 kB, which the next file would fill.
  EXPECT_FALSE(room_to_resume(20'000, 20'000, kNeed));
  EXPECT_FALSE(room_to_resume(20'000 + kNeed - 1, 20'000, kNeed));
  EXPECT_TRUE(room_to_resume(20'000 + kNeed, 20'000, kNeed)) << "the room came back";
  EXPECT_FALSE(room_to_resume(kNeed - 1, 0, kNeed));
  EXPECT_TRUE(room_to_resume(std::nullopt, 20'000, kNeed)) << "free space not known: the next file is tried";
}

// The recorder's state over time (session.hpp), driven by the test's own clock.
using Clock = RecordingSession::Clock;

std::vector<Taken> batch_of(int n, std::uint64_t t0) {
  std::vector<Taken> b;
  for (int i = 0; i < n; ++i) b.push_back({static_cast<std::size_t>(i % 2), t0 + i * 1'000'000ULL, t0, kSample});
  return b;
}

Clock::time_point at(Clock::time_point t0, double s) {
  return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

TEST(RecordingSession, WritesInArrivalOrderAndSaysSoEveryFlushPeriod) {
  const std::string dir = mcap::test::temp_dir();
  RecordingFiles f(options(dir + "/r.mcap"), two_topics());
  SessionOptions so;
  so.flush_period_s = 1.0;
  const Clock::time_point t0 = Clock::now();
  RecordingSession session(f, so, t0);
  std::vector<Taken> b = batch_of(4, 1'000'000'000ULL);
  std::swap(b[0], b[3]);  // out of log-time order across topics
  session.pass(b, at(t0, 0.5));
  EXPECT_EQ(b.front().log_time_ns, 1'000'000'000ULL) << "the batch is written in log-time order";
  EXPECT_EQ(session.new_status(), "") << "no flush before its period";
  std::vector<Taken> none;
  session.pass(none, at(t0, 1.0));
  EXPECT_EQ(session.new_status(), "recording to " + f.current_file() + ": 4 samples");
  EXPECT_TRUE(session.take_log().empty());
  session.close();
  EXPECT_EQ(messages_in(dir + "/r.mcap"), 4U);
}

TEST(RecordingSession, AFullDiskIsSaidOnceRetriedEveryPeriodAndLeftWhenThereIsRoom) {
  const std::string dir = mcap::test::temp_dir();
  std::unique_ptr<RecordingFiles> f;
  SessionOptions so;
  so.flush_period_s = 0.1;
  so.retry_period_s = 1.0;
  const Clock::time_point t0 = Clock::now();
  std::unique_ptr<RecordingSession> session;
  double t = 0.0;
  {
    FileSizeLimit limit(30'000);
    f = std::make_unique<RecordingFiles>(options(dir + "/r.mcap"), two_topics());
    session = std::make_unique<RecordingSession>(*f, so, t0);
    for (int i = 0; i < 1000 && !f->suspended(); ++i) {
      t += 0.1;
      std::vector<Taken> b = batch_of(10, 1'000'000'000ULL + i * 10'000'000ULL);
      session->pass(b, at(t0, t));
    }
    ASSERT_TRUE(f->suspended());
    const std::vector<SessionLog> log = session->take_log();
    ASSERT_EQ(log.size(), 1U);
    EXPECT_EQ(log[0].level, SessionLog::Level::kError);
    EXPECT_NE(log[0].text.find("writing the recording failed: "), std::string::npos) << log[0].text;
    EXPECT_NE(log[0].text.find("tried every 1 s"), std::string::npos) << log[0].text;
    EXPECT_EQ(session->new_status().rfind("not recording: ", 0), 0U) << session->new_status();
    // Before the retry period: no new file is tried, the samples are counted.
    const std::uint64_t dropped = f->dropped();
    std::vector<Taken> b = batch_of(10, 5'000'000'000ULL);
    session->pass(b, at(t0, t + 0.5));
    EXPECT_TRUE(f->suspended());
    EXPECT_EQ(f->dropped(), dropped + 10);
    EXPECT_TRUE(session->take_log().empty());
  }
  // Room again: the next pass after the retry period writes a new part file and says how much was lost.
  std::vector<Taken> b = batch_of(10, 6'000'000'000ULL);
  session->pass(b, at(t0, t + 1.0));
  EXPECT_FALSE(f->suspended());
  const std::vector<SessionLog> log = session->take_log();
  ASSERT_EQ(log.size(), 1U);
  EXPECT_EQ(log[0].level, SessionLog::Level::kInfo);
  EXPECT_NE(log[0].text.find("writing again, to " + dir + "/r_001.mcap"), std::string::npos) << log[0].text;
  EXPECT_NE(log[0].text.find(std::to_string(f->dropped()) + " in all"), std::string::npos) << log[0].text;
  EXPECT_EQ(session->new_status(), "recording to " + f->current_file() + ": " + std::to_string(f->messages()) +
                                       " samples, " + std::to_string(f->dropped()) + " dropped");
}

TEST(RecordingSession, EndsAfterItsDurationAndAfterItsIdleTimeOnceASampleCame) {
  const std::string dir = mcap::test::temp_dir();
  RecordingFiles f(options(dir + "/r.mcap"), two_topics());
  SessionOptions so;
  so.duration_s = 10.0;
  so.exit_after_idle_s = 2.0;
  const Clock::time_point t0 = Clock::now();
  RecordingSession session(f, so, t0);
  std::vector<Taken> none;
  session.pass(none, at(t0, 3.0));
  EXPECT_EQ(session.stop_reason(at(t0, 3.0)), "") << "idle counts only once a sample came";
  std::vector<Taken> b = batch_of(2, 1'000'000'000ULL);
  session.pass(b, at(t0, 4.0));
  EXPECT_EQ(session.stop_reason(at(t0, 5.9)), "");
  EXPECT_NE(session.stop_reason(at(t0, 6.0)).find("no sample for 2"), std::string::npos);
  EXPECT_EQ(session.stop_reason(at(t0, 10.0)), "duration");
}

}  // namespace
}  // namespace wns::record
