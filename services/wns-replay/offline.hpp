// Offline reprocessing: the step and GNSS messages of a recording through
// the fusion engine as fast as they decode, poses written as wns-echo's
// JSON lines (so the same tools compare them).
#pragma once

#include "recording.hpp"

#include "wns/fusion/engine.hpp"

#include <cstdio>

namespace wns::replay {

struct OfflineReport {
  std::uint64_t steps = 0;
  std::uint64_t epochs = 0;
  std::uint64_t rejected = 0;  ///< did not decode or did not convert
  std::uint64_t poses = 0;
};

OfflineReport run_offline(const Recording& recording, fusion::EngineOptions options, std::FILE* out);

}  // namespace wns::replay
