#include "wns/dds/raw_topics.hpp"

#include "wnsPubSubTypes.h"
#include "wnsTypeObject.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <fnmatch.h>

#include <cstring>

namespace wns::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::types::ReturnCode_t;

RawType::RawType(std::unique_ptr<fdds::TopicDataType> real) : real_(std::move(real)) {
  setName(real_->getName());
  m_typeSize = real_->m_typeSize;
  m_isGetKeyDefined = real_->m_isGetKeyDefined;
  // As the real types (see wns::dds::Participant): type information, no type object.
  auto_fill_type_object(false);
  auto_fill_type_information(true);
}

bool RawType::serialize(void* data, SerializedPayload_t* payload) {
  const RawSample& s = *static_cast<const RawSample*>(data);
  if (s.bytes.size() < 4 || s.bytes.size() > payload->max_size) return false;
  std::memcpy(payload->data, s.bytes.data(), s.bytes.size());
  payload->length = static_cast<std::uint32_t>(s.bytes.size());
  // The encapsulation identifier is big-endian in the first two bytes (0x0001: CDR little-endian).
  payload->encapsulation = static_cast<std::uint16_t>(s.bytes[0] << 8 | s.bytes[1]) == 0 ? CDR_BE : CDR_LE;
  return true;
}

bool RawType::deserialize(SerializedPayload_t* payload, void* data) {
  RawSample& s = *static_cast<RawSample*>(data);
  s.bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawType::getSerializedSizeProvider(void* data) {
  const auto n = static_cast<std::uint32_t>(static_cast<const RawSample*>(data)->bytes.size());
  return [n] { return n; };
}

void* RawType::createData() { return new RawSample(); }
void RawType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawType::getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) {
  if (!m_isGetKeyDefined) return false;
  const RawSample& s = *static_cast<const RawSample*>(data);
  SerializedPayload_t payload(static_cast<std::uint32_t>(s.bytes.size()));
  if (!s.bytes.empty()) std::memcpy(payload.data, s.bytes.data(), s.bytes.size());
  payload.length = static_cast<std::uint32_t>(s.bytes.size());
  std::lock_guard<std::mutex> lock(real_mutex_);
  void* sample = real_->createData();
  bool ok = false;
  try {
    ok = real_->deserialize(&payload, sample) && real_->getKey(sample, handle, force_md5);
  } catch (...) {  // a malformed payload: no key
    ok = false;
  }
  real_->deleteData(sample);
  return ok;
}

namespace {

template <class T>
std::unique_ptr<fdds::TopicDataType> make() {
  return std::make_unique<T>();
}

}  // namespace

const std::vector<TopicInfo>& known_topics() {
  namespace t = wns::dds::topic;
  static const std::vector<TopicInfo> topics = [] {
    std::vector<TopicInfo> v;
    v.push_back({t::kImu, wns::dds::imu_type(), "imu_reader", "imu_writer", &make<wns::msg::ImuBatchPubSubType>});
    v.push_back(
        {t::kSteps, wns::dds::step_type(), "event_reader", "event_writer", &make<wns::msg::StepEventPubSubType>});
    v.push_back(
        {t::kGnss, wns::dds::gnss_type(), "event_reader", "event_writer", &make<wns::msg::GnssEpochPubSubType>});
    v.push_back({t::kPose, wns::dds::pose_type(), "pose_reader", "pose_writer", &make<wns::msg::NavPosePubSubType>});
    v.push_back(
        {t::kStatus, wns::dds::status_type(), "pose_reader", "pose_writer", &make<wns::msg::FusionStatusPubSubType>});
    return v;
  }();
  return topics;
}

const TopicInfo* find_topic(const std::string& topic) {
  for (const TopicInfo& t : known_topics()) {
    if (t.topic == topic) return &t;
  }
  return nullptr;
}

bool matches_any(const std::string& name, const std::string& patterns) {
  std::size_t begin = 0;
  while (begin <= patterns.size()) {
    const std::size_t end = std::min(patterns.find(',', begin), patterns.size());
    const std::string p = patterns.substr(begin, end - begin);
    if (!p.empty() && fnmatch(p.c_str(), name.c_str(), 0) == 0) return true;
    begin = end + 1;
  }
  return false;
}

std::vector<const TopicInfo*> select_topics(const std::string& allow, const std::string& deny) {
  std::vector<const TopicInfo*> out;
  for (const TopicInfo& t : known_topics()) {
    if ((allow.empty() || matches_any(t.topic, allow)) && !matches_any(t.topic, deny)) out.push_back(&t);
  }
  return out;
}

RawParticipant::RawParticipant(const wns::dds::DdsOptions& options) {
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  if (options.profile_files.empty()) factory->load_profiles();
  for (const std::string& file : options.profile_files) {
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
      throw wns::dds::DdsError("cannot load the DDS profiles file " + file);
    }
  }
  participant_ = factory->create_participant_with_profile(options.domain_id, options.participant_profile);
  if (participant_ == nullptr) {
    throw wns::dds::DdsError("cannot create a DDS participant from the profile '" + options.participant_profile + "'");
  }
  registerwnsTypes();  // the type information the raw types announce, looked up by type name
  for (const TopicInfo& t : known_topics()) {
    fdds::TypeSupport type(new RawType(t.make_real()));
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      participant_->delete_contained_entities();
      factory->delete_participant(participant_);
      throw wns::dds::DdsError("cannot register the raw DDS type " + t.type_name);
    }
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(every_partition_subscriber_qos());
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw wns::dds::DdsError("cannot create the DDS publisher or subscriber");
  }
}

RawParticipant::~RawParticipant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* RawParticipant::topic(const TopicInfo& t) {
  if (fdds::TopicDescription* existing = participant_->lookup_topicdescription(t.topic)) {
    return static_cast<fdds::Topic*>(existing);
  }
  fdds::Topic* topic = participant_->create_topic(t.topic, t.type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw wns::dds::DdsError("cannot create the DDS topic " + t.topic);
  return topic;
}

fdds::DataReader* RawParticipant::reader(const TopicInfo& t, fdds::DataReaderListener* listener) {
  fdds::DataReader* r = subscriber_->create_datareader_with_profile(topic(t), t.reader_profile, listener);
  if (r == nullptr)
    throw wns::dds::DdsError("cannot create a reader on " + t.topic + " with the QoS profile " + t.reader_profile);
  return r;
}

fdds::DataReaderQos RawParticipant::reader_qos(const TopicInfo& t) const {
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(t.reader_profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw wns::dds::DdsError("no DDS QoS profile " + t.reader_profile + " for the readers of " + t.topic);
  }
  return qos;
}

fdds::DataReader* RawParticipant::reader(const TopicInfo& t, const fdds::DataReaderQos& qos,
                                         fdds::DataReaderListener* listener) {
  fdds::DataReader* r = subscriber_->create_datareader(topic(t), qos, listener,
                                                       listener ? fdds::StatusMask::data_available()
                                                                      << fdds::StatusMask::subscription_matched()
                                                                      << fdds::StatusMask::sample_lost()
                                                                : fdds::StatusMask::none());
  if (r == nullptr) throw wns::dds::DdsError("cannot create a reader on " + t.topic + " with the QoS asked for");
  return r;
}

fdds::DataWriter* RawParticipant::writer(const TopicInfo& t, const std::string& qos_profile) {
  const std::string profile = qos_profile.empty() ? t.writer_profile : qos_profile;
  fdds::DataWriter* w = publisher_->create_datawriter_with_profile(topic(t), profile);
  if (w == nullptr)
    throw wns::dds::DdsError("cannot create a writer on " + t.topic + " with the QoS profile " + profile);
  return w;
}

}  // namespace wns::dds
