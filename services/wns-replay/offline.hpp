// Offline reprocessing: the step and GNSS messages of a recording through
// the fusion engine as fast as they decode, the poses to a PoseSink (JSON
// lines or a new MCAP recording).
#pragma once

#include "pose_sink.hpp"
#include "recording.hpp"

#include "wns/fusion/engine.hpp"

#include <cstdio>
#include <string>

namespace wns::replay {

struct OfflineReport {
  std::uint64_t steps = 0;
  std::uint64_t epochs = 0;
  std::uint64_t rejected = 0;  ///< did not decode or did not convert
  std::uint64_t poses = 0;
  std::uint64_t smoothed_poses = 0;
  std::uint64_t smoothing_failures = 0;  ///< wearers whose records could not be kept or read (named in the log)
};

struct OfflineOptions {
  /// Write each wearer's fixed-interval smoothed poses (wns/fusion/smoothing.hpp) instead of the forward ones.
  bool smooth = false;
  std::string smoother_directory;  ///< where the smoother's records are spilled (empty: $TMPDIR or /tmp)
};

OfflineReport run_offline(const Recording& recording, fusion::EngineOptions options, PoseSink& out,
                          const OfflineOptions& offline = {});

}  // namespace wns::replay
