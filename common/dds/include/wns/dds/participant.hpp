// A DDS participant made only from a named XML profile (never the built-in
// defaults, whose discovery multicasts out of every interface), with the
// project's types registered, their type objects included, before any endpoint.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace wns::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DdsOptions {
  int domain_id = 0;
  /// XML files to load (QoS profiles and the participant profile); when
  /// empty, Fast DDS's own lookup (FASTRTPS_DEFAULT_PROFILES_FILE) applies.
  std::vector<std::string> profile_files;
  std::string participant_profile = "loopback";
  /// Wearer shards (dds.shards): the writers of the wearers' inputs (IMU,
  /// steps, epochs) publish each wearer into its shard's partition
  /// (shards.hpp); 0 keeps them in the default partition.
  std::uint32_t shards = 0;
};

/// Topic names; every topic is keyed by the wearer's device id.
namespace topic {
constexpr const char* kImu = "wns_imu_batch";
constexpr const char* kSteps = "wns_step_event";
constexpr const char* kGnss = "wns_gnss_epoch";
constexpr const char* kPose = "wns_nav_pose";
constexpr const char* kStatus = "wns_fusion_status";
constexpr const char* kMembers = "wns_fusion_member";
constexpr const char* kCheckpoints = "wns_fusion_checkpoint";
}  // namespace topic

class Participant {
 public:
  /// Throws DdsError naming what failed (profile file, profile name, entity).
  /// The listener (kept by the caller, outliving the participant) hears
  /// discovery and, with a secured profile, authentication from the start.
  explicit Participant(const DdsOptions& options,
                       eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }

  /// The topic of a registered type, created on first use.
  eprosima::fastdds::dds::Topic* topic(const std::string& name, const std::string& type_name);
  eprosima::fastdds::dds::DataWriter* writer(const std::string& topic_name, const std::string& type_name,
                                             const std::string& qos_profile);
  /// A reader on the participant's subscriber, in the partitions "*" and "":
  /// it hears writers in every partition, the default one included.
  eprosima::fastdds::dds::DataReader* reader(const std::string& topic_name, const std::string& type_name,
                                             const std::string& qos_profile,
                                             eprosima::fastdds::dds::DataReaderListener* listener = nullptr);
  /// A writer or reader in one partition only ("" is the default partition):
  /// its publisher or subscriber, one per partition, is made on first use.
  eprosima::fastdds::dds::DataWriter* writer_in(const std::string& partition, const std::string& topic_name,
                                                const std::string& type_name, const std::string& qos_profile);
  eprosima::fastdds::dds::DataReader* reader_in(const std::string& partition, const std::string& topic_name,
                                                const std::string& type_name, const std::string& qos_profile);
  /// Deletes a reader made here (its samples not taken are gone with it).
  void delete_reader(eprosima::fastdds::dds::DataReader* reader);

 private:
  void register_type(eprosima::fastdds::dds::TypeSupport type);
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Publisher*> partition_publishers_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> partition_subscribers_;
};

/// The QoS of a subscriber that hears writers in every partition ("*" and
/// "", the default one): the wearers' inputs come from shard partitions.
eprosima::fastdds::dds::SubscriberQos every_partition_subscriber_qos();

/// Type names as registered.
std::string imu_type();
std::string step_type();
std::string gnss_type();
std::string pose_type();
std::string status_type();
std::string member_type();
std::string checkpoint_type();

}  // namespace wns::dds

namespace wns::service {
class Config;
}

namespace wns::dds {
/// DdsOptions from the dds.* keys of a service configuration.
DdsOptions dds_options(const service::Config& config);
}  // namespace wns::dds
