// The wearers' inputs by shard: each wearer's IMU batches, steps and epochs
// are published into the DDS partition of its shard (fusion::shard_of), so a
// fusion instance that shares the wearers with others subscribes to the
// shards it owns and DDS delivers it nothing else (README, "Several fusion
// instances").
#pragma once

#include "wns/dds/participant.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wns::dds {

/// The partition of a shard: "wns.shard.K".
std::string shard_partition(std::uint32_t shard);

/// The writers of one topic for the wearers' inputs: one per shard (each in
/// its shard's partition), or one in the default partition when shards is 0.
class WearerWriters {
 public:
  /// The writers of the shards of `device_ids` are made here, before any
  /// sample, so that readers match them in discovery; a writer for another
  /// wearer's shard is made when that wearer is first written.
  WearerWriters(Participant& participant, std::string topic_name, std::string type_name, std::string qos_profile,
                std::uint32_t shards, const std::vector<std::string>& device_ids = {});
  /// The writer of the wearer's shard.
  eprosima::fastdds::dds::DataWriter* for_device(const std::string& device_id);
  /// Every writer made so far.
  std::vector<eprosima::fastdds::dds::DataWriter*> all() const;
  /// The readers matched, summed over the writers.
  int matched_readers() const;
  /// Blocks until every matched reliable reader has acknowledged every sample
  /// written so far, at most timeout_s in all (best-effort writers return at
  /// once). True when all were acknowledged in time; on a timeout, the
  /// writers that were not, by partition, in `unacknowledged`.
  bool wait_for_acknowledgments(double timeout_s, std::string* unacknowledged = nullptr) const;

 private:
  Participant& participant_;
  std::string topic_name_;
  std::string type_name_;
  std::string qos_profile_;
  std::uint32_t shards_;
  std::vector<eprosima::fastdds::dds::DataWriter*> by_shard_;  ///< nullptr until made; one entry when shards is 0
};

}  // namespace wns::dds
