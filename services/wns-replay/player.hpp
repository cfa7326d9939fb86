// Publishes a loaded recording onto DDS at its recorded pace (scaled by a
// rate), with the QoS profiles of the topics' real writers.
#pragma once

#include "recording.hpp"

#include "wns/dds/participant.hpp"
#include "wns/service/pacer.hpp"

#include <atomic>

namespace wns::replay {

struct PlayOptions {
  double rate = 1.0;  ///< 1: the recorded pace; 10: ten times faster; 0: as fast as possible
  bool loop = false;
  double wait_for_readers_s = 5.0;  ///< before the first sample, wait this long for every writer to match a reader
  double settle_s = 0.5;            ///< and then this long, for the readers to match back
};

struct PlayReport {
  std::uint64_t published = 0;
  std::uint64_t failed = 0;  ///< writes DDS refused
  int loops = 0;
};

class Player {
 public:
  /// Throws wns::dds::DdsError.
  Player(const wns::dds::DdsOptions& dds, const Recording& recording);
  ~Player();
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;
  PlayReport play(const PlayOptions& options);
  /// From another thread (a signal): ends play() promptly.
  void stop();

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace wns::replay
