// Where the poses come from: a recording (MCAP from wns-record, the
// wns_nav_pose channel decoded with the generated CDR type) or the live
// wns_nav_pose topic. Both fill a TrackSet and count what they could not use.
#pragma once

#include "wns/dds/participant.hpp"
#include "wns/export/track.hpp"

#include <atomic>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace wns::exporter {

struct InputReport {
  std::uint64_t poses = 0;            ///< added to the track set
  std::uint64_t filtered = 0;         ///< poses of devices not asked for
  std::uint64_t bad = 0;              ///< did not decode, or failed check_point
  std::uint64_t other = 0;            ///< messages of other topics (recordings)
  std::uint64_t lost_hint = 0;        ///< messages in the damaged chunk of a recording, when it told
  std::string problem;                ///< the recording's damage (file, byte offset, record), "" when whole
  std::vector<std::string> warnings;  ///< one per bad message or skipped channel (the first 20)
};

/// devices empty: every device.
void read_recording(const std::string& path, const std::set<std::string>& devices, exports::TrackSet& tracks,
                    InputReport& report);

struct LiveOptions {
  dds::DdsOptions dds;
  double timeout_s = 0.0;     ///< leave after this long without a pose (0: only on stop)
  std::uint64_t samples = 0;  ///< leave after this many poses (0: no limit)
};

/// Takes poses until timeout, samples or stop (set from a signal handler).
/// Throws dds::DdsError when the participant or reader cannot be made.
void read_live(const LiveOptions& options, const std::set<std::string>& devices, exports::TrackSet& tracks,
               InputReport& report, const std::atomic<bool>& stop);

}  // namespace wns::exporter
