// The tracks of a smoothed recording (wns-replay --offline --smooth --out
// X.mcap) for the page to draw beside the live ones: every wns_nav_pose of
// the file onto the server's wns_smoothed_track history, per wearer.
#pragma once

#include "server.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wns::dashboard {

struct SmoothedLoad {
  std::uint64_t poses = 0;            ///< added to the history
  std::uint64_t rejected = 0;         ///< wns_nav_pose messages that did not decode
  std::vector<std::string> problems;  ///< what went wrong, naming the file and the message (the first few)
  bool ok = false;                    ///< the file was read to its end
};

/// Reads path (a damaged or missing file: ok false, the reason in problems; the server serves on without it).
SmoothedLoad load_smoothed_recording(const std::string& path, Server& server, std::uint32_t channel_id);

}  // namespace wns::dashboard
