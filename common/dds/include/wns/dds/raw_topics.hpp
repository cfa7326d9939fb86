// DDS without decoding: a TopicDataType under a real type's name whose
// samples are the serialized payload as it travels (encapsulation header
// included), the project's topics with their QoS profiles, and a participant
// that registers these raw types in place of the real ones. wns-record reads
// with them and wns-replay writes with them, so bytes go through unchanged.
#pragma once

#include "wns/dds/participant.hpp"

#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace wns::dds {

/// One serialized sample: the 4-byte encapsulation header and the CDR body.
struct RawSample {
  std::vector<std::uint8_t> bytes;
};

class RawType : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// Takes the name, maximum size and key of the real generated type, which
  /// computes the instance keys.
  explicit RawType(std::unique_ptr<eprosima::fastdds::dds::TopicDataType> real);
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;

 private:
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> real_;
  std::mutex real_mutex_;  // the generated getKey uses a member buffer
};

/// A topic of the project: its name, type, the QoS profiles its real readers
/// and writers use, and a factory of its generated type.
struct TopicInfo {
  std::string topic;
  std::string type_name;  ///< e.g. wns::msg::NavPose
  std::string reader_profile;
  std::string writer_profile;
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> (*make_real)();
};

/// The five topics of wns.idl.
const std::vector<TopicInfo>& known_topics();
/// nullptr when the topic is not one of ours.
const TopicInfo* find_topic(const std::string& topic);

/// Topics chosen by comma-separated allow and deny lists of names or shell
/// patterns (fnmatch: wns_*_event); an empty allow list means all.
std::vector<const TopicInfo*> select_topics(const std::string& allow, const std::string& deny);
/// True when name matches one entry of a comma-separated pattern list.
bool matches_any(const std::string& name, const std::string& patterns);

class RawParticipant {
 public:
  /// Throws wns::dds::DdsError naming what failed.
  explicit RawParticipant(const wns::dds::DdsOptions& options);
  ~RawParticipant();
  RawParticipant(const RawParticipant&) = delete;
  RawParticipant& operator=(const RawParticipant&) = delete;

  eprosima::fastdds::dds::DataReader* reader(const TopicInfo& t,
                                             eprosima::fastdds::dds::DataReaderListener* listener = nullptr);
  /// The QoS of the topic's reader profile, for a reader that changes some of it.
  eprosima::fastdds::dds::DataReaderQos reader_qos(const TopicInfo& t) const;
  /// A reader with that QoS (and the listener on data_available and subscription_matched, when given).
  eprosima::fastdds::dds::DataReader* reader(const TopicInfo& t, const eprosima::fastdds::dds::DataReaderQos& qos,
                                             eprosima::fastdds::dds::DataReaderListener* listener);
  /// qos_profile empty: the topic's writer profile.
  eprosima::fastdds::dds::DataWriter* writer(const TopicInfo& t, const std::string& qos_profile = "");

 private:
  eprosima::fastdds::dds::Topic* topic(const TopicInfo& t);
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

}  // namespace wns::dds
