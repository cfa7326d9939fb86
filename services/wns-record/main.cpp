// wns-record: subscribes to the project's topics (all five by default,
// chosen by allow and deny lists of names or patterns) with the QoS of their
// real readers and writes what arrives, byte for byte, to MCAP files.
#include "reader_drain.hpp"
#include "recorder.hpp"
#include "session.hpp"
#include "take_queue.hpp"

#include "wns/dds/raw_topics.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/notify.hpp"
#include "wns/service/shutdown.hpp"

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
using wns::service::log_error;
using wns::service::log_info;
using wns::service::log_warn;

namespace {

void add_keys(wns::service::Config& c) {
  c.add_string("record.output", "recording.mcap",
               "the MCAP file to write (NAME_000.mcap, ... when rotating); {time} becomes the UTC start time "
               "(20240131T120000Z), so that a restarted recorder does not overwrite the last recording");
  c.add_string("record.topics", "", "comma-separated topic names or patterns to record (empty: all five)");
  c.add_string("record.exclude", "", "comma-separated topic names or patterns not to record");
  c.add_string("record.compression", "zstd", "chunk compression: zstd, lz4 or none", [](const std::string& v) {
    wns::mcap::Compression c;
    return wns::mcap::parse_compression(v, c) ? "" : "must be zstd, lz4 or none";
  });
  c.add_int("record.chunk_size_kib", 1024, 1, 1 << 20, "KiB", "a chunk is written once its records reach this size");
  c.add_double("record.flush_period_s", 1.0, 0.01, 3600.0, "s",
               "the open chunk is written at least this often (what a killed recorder can lose)");
  c.add_double("record.split_size_mb", 0.0, 0.0, 1e6, "MB", "start a new file after this many MB (0: never)");
  c.add_double("record.split_duration_s", 0.0, 0.0, 1e7, "s", "start a new file after this long (0: never)");
  c.add_double("record.retry_period_s", 1.0, 0.01, 3600.0, "s",
               "after a failed write (a full disk) a new part file is tried this often; samples are counted "
               "as dropped meanwhile");
  c.add_double("record.duration_s", 0.0, 0.0, 1e7, "s", "stop after this long (0: run until a signal)");
  c.add_double("record.exit_after_idle_s", 0.0, 0.0, 86400.0, "s",
               "stop after this long without a sample once one came (0: never)");
  c.add_int("record.queue_samples", 200000, 100, 100000000, "",
            "samples taken from DDS and not yet written, at the most; past it a best-effort sample is "
            "dropped and counted, a reliable one left in its reader (which holds its writer back)");
  c.add_double("record.pass_period_s", 0.02, 0.001, 1.0, "s", "the queue is written out this often");
  c.add_double("record.drain_period_s", 0.005, 0.0005, 1.0, "s",
               "the readers are emptied into the queue this often (their histories hold what comes meanwhile)");
  c.add_int("record.best_effort_depth", 512, 1, 1000000, "",
            "history per wearer of a best-effort topic's reader (KEEP_LAST)");
  c.add_int("record.reliable_samples", 4096, 1, 1000000, "",
            "history per wearer of a reliable topic's reader (KEEP_ALL): what it holds untaken before the "
            "writer must wait");
}

// The output path with each "{time}" replaced by the UTC time given.
std::string with_start_time(std::string path, std::chrono::system_clock::time_point start) {
  const std::time_t t = std::chrono::system_clock::to_time_t(start);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  for (std::size_t at = path.find("{time}"); at != std::string::npos; at = path.find("{time}", at)) {
    path.replace(at, 6, stamp);
  }
  return path;
}

/// The command line into config; -1 to go on, else the exit status (help, version, a bad flag).
int parse_arguments(int argc, char** argv, wns::service::Config& config) {
  wns::service::CliSpec spec{
      "wns-record",
      "Records the wns-gps DDS topics to MCAP: one channel per topic, schema encoding omgidl (the IDL text, "
      "named by the type), message encoding cdr (the payload as it arrived, encapsulation included), log time "
      "(reception) and publish time (source timestamp) in ns. The file is written as NAME.part and renamed on "
      "close; SIGINT or SIGTERM close it cleanly.",
      {{"--output", "record.output"},
       {"--topics", "record.topics"},
       {"--exclude", "record.exclude"},
       {"--compression", "record.compression"},
       {"--split-size", "record.split_size_mb"},
       {"--split-duration", "record.split_duration_s"},
       {"--duration", "record.duration_s"},
       {"--exit-after-idle", "record.exit_after_idle_s"}}};
  spec.positional_key = "record.output";  // wns-record FILE
  spec.positional_most = 1;
  return wns::service::parse_command_line(argc, argv, spec, config);
}

wns::record::RecordOptions record_options(const wns::service::Config& config) {
  wns::record::RecordOptions options;
  options.output = with_start_time(config.get_string("record.output"), std::chrono::system_clock::now());
  wns::mcap::parse_compression(config.get_string("record.compression"), options.writer.compression);
  options.writer.chunk_size_bytes = static_cast<std::size_t>(config.get_int("record.chunk_size_kib")) * 1024U;
  options.writer.profile = "wns-gps";
  options.split_size_bytes = static_cast<std::uint64_t>(config.get_double("record.split_size_mb") * 1e6);
  options.split_duration_s = config.get_double("record.split_duration_s");
  return options;
}

wns::record::SessionOptions session_options(const wns::service::Config& config) {
  wns::record::SessionOptions so;
  so.duration_s = config.get_double("record.duration_s");
  so.exit_after_idle_s = config.get_double("record.exit_after_idle_s");
  so.flush_period_s = config.get_double("record.flush_period_s");
  so.retry_period_s = config.get_double("record.retry_period_s");
  return so;
}

/// The participant and a reader per topic, each emptied into the queue by its drain; false, logged, when
/// DDS refuses them.
bool open_readers(const wns::service::Config& config, const std::vector<const wns::dds::TopicInfo*>& topics,
                  wns::record::TakeQueue& queue, std::unique_ptr<wns::dds::RawParticipant>& participant,
                  std::vector<std::unique_ptr<wns::record::ReaderDrain>>& drains,
                  std::vector<fdds::DataReader*>& readers) {
  const int depth = static_cast<int>(config.get_int("record.best_effort_depth"));
  const int reliable_samples = static_cast<int>(config.get_int("record.reliable_samples"));
  try {
    participant = std::make_unique<wns::dds::RawParticipant>(wns::dds::dds_options(config));
    for (std::size_t i = 0; i < topics.size(); ++i) {
      const fdds::DataReaderQos qos =
          wns::record::recorder_reader_qos(participant->reader_qos(*topics[i]), depth, reliable_samples);
      drains.push_back(std::make_unique<wns::record::ReaderDrain>(
          i, topics[i]->topic, qos.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS, queue));
      readers.push_back(participant->reader(*topics[i], qos, drains.back().get()));
    }
  } catch (const wns::dds::DdsError& e) {
    log_error(e.what());
    return false;
  }
  return true;
}

/// The queue for the status line: its depth and, once it has overflowed, what it dropped per topic.
std::string queue_text(const wns::record::TakeQueue::Counters& q,
                       const std::vector<const wns::dds::TopicInfo*>& topics) {
  std::string text = "queue " + std::to_string(q.depth) + " of " + std::to_string(q.capacity) + " (peak " +
                     std::to_string(q.peak_depth) + ")";
  if (q.dropped_total == 0) return text;
  text += ", " + std::to_string(q.dropped_total) + " dropped on a full queue (";
  bool first = true;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (q.dropped[i] == 0) continue;
    text += (first ? "" : ", ") + topics[i]->topic + " " + std::to_string(q.dropped[i]);
    first = false;
  }
  return text + ")";
}

/// What DDS reported lost before the readers, per topic; empty while nothing was.
std::string lost_text(const std::vector<std::unique_ptr<wns::record::ReaderDrain>>& drains,
                      const std::vector<const wns::dds::TopicInfo*>& topics, std::uint64_t& total) {
  total = 0;
  std::string per_topic;
  for (std::size_t i = 0; i < drains.size(); ++i) {
    const std::uint64_t n = drains[i]->lost();
    if (n == 0) continue;
    total += n;
    per_topic += (per_topic.empty() ? "" : ", ") + topics[i]->topic + " " + std::to_string(n);
  }
  return total == 0 ? std::string() : "; " + std::to_string(total) + " lost before the readers (" + per_topic + ")";
}

/// What the recording holds and lost, per topic and in all.
void log_summary(const wns::record::RecordingFiles& files, const std::vector<const wns::dds::TopicInfo*>& topics,
                 std::uint64_t rejected, const wns::record::TakeQueue::Counters& queue, const std::string& lost) {
  std::string counts;
  std::string dropped;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    counts += (i ? ", " : "") + topics[i]->topic + " " + std::to_string(files.messages(i));
    dropped += (i ? ", " : "") + topics[i]->topic + " " + std::to_string(files.dropped(i));
  }
  log_info("recorded " + std::to_string(files.messages()) + " samples (" + counts + "), " +
           std::to_string(files.bytes()) + " bytes in " + std::to_string(files.files().size()) + " file(s), " +
           std::to_string(rejected) + " rejected, " + std::to_string(files.dropped()) + " dropped on write errors (" +
           dropped + "); " + queue_text(queue, topics) + lost);
}

/// The writing thread's loop: every pass period the queue (and what a full queue left in the reliable readers)
/// is sorted, written and compressed, until a signal, the duration or the idle time. Returns the exit status.
int record_until_stopped(const wns::service::Config& config, const std::vector<const wns::dds::TopicInfo*>& topics,
                         wns::record::RecordingFiles& files, wns::record::TakeQueue& queue,
                         const std::vector<std::unique_ptr<wns::record::ReaderDrain>>& drains,
                         const std::vector<fdds::DataReader*>& readers, fdds::GuardCondition& stop) {
  fdds::WaitSet waitset;
  waitset.attach_condition(stop);
  std::string names;
  for (const auto* t : topics) names += (names.empty() ? "" : ", ") + t->topic;
  log_info("recording " + names + " to " + files.current_file());
  // Ready: the readers exist and the output file is open. The watchdog is
  // pinged from the loop below, which comes round every pass period.
  const wns::service::Notifier& notifier = wns::service::systemd_notifier();
  wns::service::WatchdogPing watchdog(notifier);
  notifier.ready("recording " + names + " to " + files.current_file());
  const double wait_s =
      std::min(config.get_double("record.pass_period_s"), std::chrono::duration<double>(watchdog.period()).count());
  wns::record::RecordingSession session(files, session_options(config), std::chrono::steady_clock::now());
  std::uint64_t dropped_said = 0;
  std::uint64_t lost_said = 0;
  const auto report = [&]() {
    for (const wns::record::SessionLog& l : session.take_log())
      (l.level == wns::record::SessionLog::Level::kError ? log_error : log_info)(l.text);
    if (session.new_status().empty()) return;
    const wns::record::TakeQueue::Counters q = queue.counters();
    std::uint64_t lost = 0;
    const std::string lost_now = lost_text(drains, topics, lost);
    notifier.status(session.new_status() + "; " + queue_text(q, topics) + lost_now);
    if (q.dropped_total > dropped_said) log_warn("the recorder falls behind: " + queue_text(q, topics));
    if (lost > lost_said) log_warn("samples lost before the recorder's readers" + lost_now);
    dropped_said = q.dropped_total;
    lost_said = lost;
  };
  std::vector<wns::record::Taken> batch;
  std::vector<wns::record::ReaderDrain*> drain_ptrs;
  for (const auto& d : drains) drain_ptrs.push_back(d.get());
  wns::record::DrainThread drainer(drain_ptrs, readers, config.get_double("record.drain_period_s"));
  try {
    for (bool last = false; !last;) {
      fdds::ConditionSeq active;
      waitset.wait(active, eprosima::fastrtps::Duration_t(wait_s));
      watchdog.kick();
      last = stop.get_trigger_value();
      if (last) {
        drainer.stop();
        drainer.drain_all();  // what came since the thread's last pass
      }
      batch.clear();
      queue.take_all(batch);
      const auto now = std::chrono::steady_clock::now();
      session.pass(batch, now);
      report();
      const std::string reason = session.stop_reason(now);
      if (reason.empty()) continue;
      if (reason != "duration") log_info(reason + ": closing the recording");
      break;
    }
    drainer.stop();
    notifier.stopping();
    session.close();
    report();
  } catch (const wns::mcap::McapError& e) {
    log_error(std::string("recording failed: ") + e.what());
    return wns::service::kExitRuntimeError;
  }
  return wns::service::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  wns::service::Config config;
  wns::service::add_common_keys(config);
  add_keys(config);
  if (const int parsed = parse_arguments(argc, argv, config); parsed >= 0) return parsed;

  const auto topics = wns::dds::select_topics(config.get_string("record.topics"), config.get_string("record.exclude"));
  if (topics.empty()) {
    std::cerr << "wns-record: record.topics and record.exclude leave no topic to record\n";
    return wns::service::kExitConfig;
  }
  const wns::record::RecordOptions options = record_options(config);

  fdds::GuardCondition stop;
  wns::service::ShutdownSignals signals([&stop](int sig) {
    log_info("signal " + std::to_string(sig) + ": closing the recording");
    stop.set_trigger_value(true);
  });
  // Declared before the participant, so that they outlive its readers.
  wns::record::TakeQueue queue(static_cast<std::size_t>(config.get_int("record.queue_samples")), topics.size());
  std::vector<std::unique_ptr<wns::record::ReaderDrain>> drains;
  std::unique_ptr<wns::record::RecordingFiles> files;
  try {
    files = std::make_unique<wns::record::RecordingFiles>(options, topics);
  } catch (const wns::mcap::McapError& e) {
    log_error(e.what());
    return wns::service::kExitInput;
  }
  std::unique_ptr<wns::dds::RawParticipant> participant;
  std::vector<fdds::DataReader*> readers;
  if (!open_readers(config, topics, queue, participant, drains, readers)) return wns::service::kExitDds;

  int status = record_until_stopped(config, topics, *files, queue, drains, readers, stop);
  participant.reset();  // no reader thread touches the queue any more
  std::uint64_t rejected = 0;
  for (const auto& d : drains) rejected += d->rejected();
  std::uint64_t lost = 0;
  log_summary(*files, topics, rejected, queue.counters(), lost_text(drains, topics, lost));
  // Samples lost to write errors make the run a failed one, for scripts and for systemd.
  if (files->dropped() > 0 && status == wns::service::kExitOk) status = wns::service::kExitRuntimeError;
  for (const std::string& f : files->files()) std::cout << f << "\n";
  return status;
}
