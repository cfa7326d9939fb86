// Where wns-replay --offline writes its poses: wns-echo's JSON lines (so the
// same tools compare them), or an MCAP recording of wns_nav_pose written as
// wns-record writes it (omgidl schema, CDR with its encapsulation header), so
// that wns-info, wns-export and Foxglove open a reprocessed or smoothed run.
#pragma once

#include "wns/mcap/writer.hpp"

#include "wnsPubSubTypes.h"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace wns::replay {

class PoseSink {
 public:
  /// path "-": JSON lines on standard output; a name ending in ".mcap": an MCAP
  /// recording; anything else: JSON lines into that file. Throws std::runtime_error
  /// (or mcap::McapError) naming the path when it cannot be created.
  explicit PoseSink(const std::string& path);
  ~PoseSink();
  PoseSink(const PoseSink&) = delete;
  PoseSink& operator=(const PoseSink&) = delete;

  /// log_time_ns: when the input that made the pose was recorded (the MCAP log time).
  void put(const msg::NavPose& pose, std::uint64_t log_time_ns);
  /// Finishes the file; an empty string, or what went wrong.
  std::string close();

 private:
  std::string path_;
  std::FILE* json_ = nullptr;
  std::unique_ptr<mcap::Writer> mcap_;
  std::uint16_t channel_ = 0;
  std::uint32_t sequence_ = 0;
};

}  // namespace wns::replay
