// wns-replay: publishes a recording back onto DDS with its recorded timing
// (--rate, --loop, --start and --end offsets, topic allow and deny lists,
// the QoS of the topics' real writers), or with --offline runs the fusion
// over it as fast as possible and writes the poses as JSON lines.
#include "offline.hpp"
#include "options.hpp"
#include "player.hpp"
#include "recording.hpp"

#include "wns/mcap/records.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/shutdown.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

using wns::service::log_info;
using wns::service::log_warn;

namespace {

void add_keys(wns::service::Config& c) {
  c.add_string("replay.input", "", "the recording: an MCAP file, or a comma-separated rotated set");
  c.add_double("replay.rate", 1.0, 0.0, 1e6, "", "pace: 1 as recorded, 10 ten times faster, 0 as fast as possible");
  c.add_bool("replay.loop", false, "start again at the end, until a signal");
  c.add_double("replay.start_s", 0.0, 0.0, 1e9, "s", "skip the first this many seconds of the recording");
  c.add_double("replay.end_s", 0.0, 0.0, 1e9, "s", "stop at this offset from the recording's start (0: the end)");
  c.add_string("replay.topics", "", "comma-separated topic names or patterns to replay (empty: all recorded)");
  c.add_string("replay.exclude", "", "comma-separated topic names or patterns not to replay");
  c.add_double("replay.wait_for_readers_s", 5.0, 0.0, 3600.0, "s",
               "wait this long for a reader of every replayed topic before the first sample");
  c.add_bool("replay.offline", false, "run the fusion over the recording instead of publishing it");
  c.add_string("replay.out", "-",
               "offline: where the poses go: JSON lines (-: standard output), or a new MCAP recording of "
               "wns_nav_pose when the name ends in .mcap");
  c.add_bool("replay.smooth", false,
             "offline: write each wearer's fixed-interval smoothed (RTS) poses instead of the forward filter's");
  c.add_string("replay.smoother_directory", "",
               "offline: where the smoother's per-step records are spilled (empty: $TMPDIR or /tmp)");
}

// --offline: the fusion over the recording, the poses as JSON lines to out_path (-: standard output).
int run_offline_to(const std::string& out_path, const wns::replay::Recording& recording,
                   const wns::fusion::EngineOptions& engine_options, const wns::replay::OfflineOptions& offline) {
  std::unique_ptr<wns::replay::PoseSink> out;
  try {
    out = std::make_unique<wns::replay::PoseSink>(out_path);
  } catch (const std::exception& e) {
    wns::service::log_error(e.what());
    return wns::service::kExitInput;
  }
  const wns::replay::OfflineReport r = wns::replay::run_offline(recording, engine_options, *out, offline);
  if (const std::string error = out->close(); !error.empty()) {
    wns::service::log_error(error);
    return wns::service::kExitInput;
  }
  log_info("offline: steps " + std::to_string(r.steps) + ", epochs " + std::to_string(r.epochs) + ", rejected " +
           std::to_string(r.rejected) + ", poses " + std::to_string(r.poses) +
           (offline.smooth ? ", smoothed poses " + std::to_string(r.smoothed_poses) : std::string()));
  if (r.smoothing_failures > 0) return wns::service::kExitInput;
  return wns::service::kExitOk;
}

/// The recording the replay.* keys select; false (the error logged) when it does not load.
bool load(const wns::service::Config& config, wns::replay::Recording& recording) {
  wns::replay::LoadOptions load;
  load.allow = config.get_string("replay.topics");
  load.deny = config.get_string("replay.exclude");
  load.start_s = config.get_double("replay.start_s");
  load.end_s = config.get_double("replay.end_s");
  try {
    recording = wns::replay::load_recording(config.get_string("replay.input"), load);
  } catch (const wns::mcap::McapError& e) {
    wns::service::log_error(e.what());
    return false;
  }
  for (const std::string& w : recording.warnings) log_warn(w);
  log_info(std::to_string(recording.entries.size()) + " messages to replay, " + std::to_string(recording.skipped) +
           " skipped");
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  wns::service::Config config;
  wns::service::add_common_keys(config);
  wns::fusion_service::add_keys(config);
  add_keys(config);
  wns::service::CliSpec spec{
      "wns-replay",
      "Publishes an MCAP recording made by wns-record back onto the wns-gps DDS topics at its recorded pace, "
      "byte for byte. With --offline it runs the fusion (wns-fusion's options: --scenario, --variant, filter.*) "
      "over the recording's steps and GNSS epochs as fast as possible and writes the poses as wns-echo "
      "--format json lines to --out.",
      {{"--input", "replay.input"},
       {"--rate", "replay.rate"},
       {"--start", "replay.start_s"},
       {"--end", "replay.end_s"},
       {"--topics", "replay.topics"},
       {"--exclude", "replay.exclude"},
       {"--wait-for-readers", "replay.wait_for_readers_s"},
       {"--out", "replay.out"},
       {"--scenario", "scenario"},
       {"--variant", "filter.variant"}}};
  spec.switch_flags = {{"--loop", "replay.loop"}, {"--offline", "replay.offline"}, {"--smooth", "replay.smooth"}};
  spec.positional_key = "replay.input";  // wns-replay FILE
  spec.positional_most = 1;
  const int parsed = wns::service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;
  if (config.get_string("replay.input").empty()) {
    std::cerr << "wns-replay: give the recording (wns-replay FILE or --input FILE); see --help\n";
    return wns::service::kExitUsage;
  }
  const bool offline = config.get_bool("replay.offline");
  if (config.get_bool("replay.smooth") && !offline) {
    std::cerr << "wns-replay: --smooth (replay.smooth) smooths an offline run: give --offline too; see --help\n";
    return wns::service::kExitUsage;
  }
  wns::fusion::EngineOptions engine_options;
  if (offline) {
    try {
      engine_options = wns::fusion_service::engine_options(config);
    } catch (const wns::service::ConfigError& e) {
      std::cerr << "wns-replay: " << e.what() << "\n";
      return wns::service::kExitConfig;
    }
  }

  std::unique_ptr<wns::replay::Player> player;
  wns::service::ShutdownSignals signals([&player](int sig) {
    log_info("signal " + std::to_string(sig) + ": stopping");
    if (player) player->stop();
  });
  wns::replay::Recording recording;
  if (!load(config, recording)) return wns::service::kExitInput;

  if (offline) {
    const wns::replay::OfflineOptions o{config.get_bool("replay.smooth"),
                                        config.get_string("replay.smoother_directory")};
    return run_offline_to(config.get_string("replay.out"), recording, engine_options, o);
  }
  try {
    player = std::make_unique<wns::replay::Player>(wns::dds::dds_options(config), recording);
  } catch (const wns::dds::DdsError& e) {
    wns::service::log_error(e.what());
    return wns::service::kExitDds;
  }
  wns::replay::PlayOptions play;
  play.rate = config.get_double("replay.rate");
  play.loop = config.get_bool("replay.loop");
  play.wait_for_readers_s = config.get_double("replay.wait_for_readers_s");
  const wns::replay::PlayReport r = player->play(play);
  log_info("published " + std::to_string(r.published) + " samples in " + std::to_string(r.loops) + " pass(es), " +
           std::to_string(r.failed) + " refused by DDS");
  player.reset();
  return r.failed == 0 ? wns::service::kExitOk : wns::service::kExitRuntimeError;
}
