#include "wns/dds/participant.hpp"

#include "wnsPubSubTypes.h"
#include "wnsTypeObject.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <system_error>

namespace wns::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;
namespace fdds = eprosima::fastdds::dds;

std::string imu_type() { return wns::msg::ImuBatchPubSubType().getName(); }
std::string step_type() { return wns::msg::StepEventPubSubType().getName(); }
std::string gnss_type() { return wns::msg::GnssEpochPubSubType().getName(); }
std::string pose_type() { return wns::msg::NavPosePubSubType().getName(); }
std::string status_type() { return wns::msg::FusionStatusPubSubType().getName(); }
std::string member_type() { return wns::msg::FusionMemberPubSubType().getName(); }
std::string checkpoint_type() { return wns::msg::FusionCheckpointPubSubType().getName(); }

namespace {

// Fast DDS logs to standard output by default; our processes keep standard
// output for their machine-readable output (JSON poses, reports), so every
// Fast DDS message goes to standard error, whatever its kind.
void fast_dds_log_to_stderr() {
  static std::once_flag once;
  std::call_once(once, [] {
    auto consumer = std::make_unique<fdds::StdoutErrConsumer>();
    consumer->stderr_threshold(fdds::Log::Kind::Info);
    fdds::Log::ClearConsumers();
    fdds::Log::RegisterConsumer(std::move(consumer));
  });
}

// True when path names the file in FASTRTPS_DEFAULT_PROFILES_FILE, which
// load_profiles() has read already: loading it a second time would define
// its transports twice.
bool is_default_profiles_file(const std::string& path) {
  const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  if (env == nullptr || *env == '\0') return false;
  std::error_code error;
  return std::filesystem::equivalent(std::filesystem::path(env), std::filesystem::path(path), error);
}

}  // namespace

fdds::SubscriberQos every_partition_subscriber_qos() {
  fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  qos.partition().push_back("*");  // every named partition
  qos.partition().push_back("");   // and the default one, which "*" does not match in Fast DDS 2.9
  return qos;
}

Participant::Participant(const DdsOptions& options, fdds::DomainParticipantListener* listener) {
  fast_dds_log_to_stderr();
  DomainParticipantFactory* factory = DomainParticipantFactory::get_instance();
  // Reads FASTRTPS_DEFAULT_PROFILES_FILE when set (Fast DDS 2.9 does not read
  // FASTDDS_...); the factory would read it anyway when a participant is created.
  factory->load_profiles();
  for (const std::string& file : options.profile_files) {
    if (is_default_profiles_file(file)) continue;
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("cannot load the DDS profiles file " + file);
    }
  }
  // The listener hears discovery and authentication only (no status mask):
  // entity statuses stay with the entities' own conditions and listeners.
  participant_ = factory->create_participant_with_profile(options.domain_id, options.participant_profile, listener,
                                                          fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("cannot create a DDS participant from the profile '" + options.participant_profile +
                   "' (is it in the loaded profile files?)");
  }
  // Type objects first, so that tools discover the types.
  registerwnsTypes();
  register_type(fdds::TypeSupport(new wns::msg::ImuBatchPubSubType()));
  register_type(fdds::TypeSupport(new wns::msg::StepEventPubSubType()));
  register_type(fdds::TypeSupport(new wns::msg::GnssEpochPubSubType()));
  register_type(fdds::TypeSupport(new wns::msg::NavPosePubSubType()));
  register_type(fdds::TypeSupport(new wns::msg::FusionStatusPubSubType()));
  register_type(fdds::TypeSupport(new wns::msg::FusionMemberPubSubType()));
  register_type(fdds::TypeSupport(new wns::msg::FusionCheckpointPubSubType()));
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(every_partition_subscriber_qos());
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create the DDS publisher or subscriber");
  }
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void Participant::register_type(fdds::TypeSupport type) {
  // The type information (type identifiers) goes out with every endpoint, so
  // tools find the types through the type lookup service. The full type
  // object is not sent: Fast DDS 2.9 builds a dynamic type from a received
  // type object in its transport threads without locking its type factory,
  // and two threads doing so at once crashed our processes at discovery
  // (seen in the system tests, backtrace in TypeObjectFactory::add_type_identifier).
  type.get()->auto_fill_type_object(false);
  type.get()->auto_fill_type_information(true);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register the DDS type " + type.get_type_name());
  }
}

fdds::Topic* Participant::topic(const std::string& name, const std::string& type_name) {
  if (fdds::TopicDescription* existing = participant_->lookup_topicdescription(name)) {
    return static_cast<fdds::Topic*>(existing);
  }
  fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw DdsError("cannot create the DDS topic " + name);
  return t;
}

fdds::DataWriter* Participant::writer(const std::string& topic_name, const std::string& type_name,
                                      const std::string& qos_profile) {
  fdds::DataWriter* w = publisher_->create_datawriter_with_profile(topic(topic_name, type_name), qos_profile);
  if (w == nullptr) throw DdsError("cannot create a writer on " + topic_name + " with the QoS profile " + qos_profile);
  return w;
}

fdds::DataReader* Participant::reader(const std::string& topic_name, const std::string& type_name,
                                      const std::string& qos_profile, fdds::DataReaderListener* listener) {
  fdds::DataReader* r =
      subscriber_->create_datareader_with_profile(topic(topic_name, type_name), qos_profile, listener);
  if (r == nullptr) throw DdsError("cannot create a reader on " + topic_name + " with the QoS profile " + qos_profile);
  return r;
}

fdds::DataWriter* Participant::writer_in(const std::string& partition, const std::string& topic_name,
                                         const std::string& type_name, const std::string& qos_profile) {
  fdds::Publisher*& pub = partition_publishers_[partition];
  if (pub == nullptr) {
    fdds::PublisherQos qos = fdds::PUBLISHER_QOS_DEFAULT;
    if (!partition.empty()) qos.partition().push_back(partition.c_str());
    pub = participant_->create_publisher(qos);
    if (pub == nullptr) throw DdsError("cannot create a DDS publisher in the partition '" + partition + "'");
  }
  fdds::DataWriter* w = pub->create_datawriter_with_profile(topic(topic_name, type_name), qos_profile);
  if (w == nullptr) {
    throw DdsError("cannot create a writer on " + topic_name + " in the partition '" + partition +
                   "' with the QoS profile " + qos_profile);
  }
  return w;
}

fdds::DataReader* Participant::reader_in(const std::string& partition, const std::string& topic_name,
                                         const std::string& type_name, const std::string& qos_profile) {
  fdds::Subscriber*& sub = partition_subscribers_[partition];
  if (sub == nullptr) {
    fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    qos.partition().push_back(partition.c_str());  // "" names the default partition
    sub = participant_->create_subscriber(qos);
    if (sub == nullptr) throw DdsError("cannot create a DDS subscriber in the partition '" + partition + "'");
  }
  fdds::DataReader* r = sub->create_datareader_with_profile(topic(topic_name, type_name), qos_profile);
  if (r == nullptr) {
    throw DdsError("cannot create a reader on " + topic_name + " in the partition '" + partition +
                   "' with the QoS profile " + qos_profile);
  }
  return r;
}

void Participant::delete_reader(fdds::DataReader* reader) {
  if (reader == nullptr) return;
  fdds::Subscriber* sub = const_cast<fdds::Subscriber*>(reader->get_subscriber());
  if (sub->delete_datareader(reader) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot delete a reader on " + reader->get_topicdescription()->get_name());
  }
}

}  // namespace wns::dds

#include "wns/service/config.hpp"

namespace wns::dds {

DdsOptions dds_options(const service::Config& config) {
  DdsOptions o;
  o.domain_id = static_cast<int>(config.get_int("dds.domain_id"));
  o.participant_profile = config.get_string("dds.participant_profile");
  o.shards = static_cast<std::uint32_t>(config.get_int("dds.shards"));
  const std::string& list = config.get_string("dds.profiles");
  std::size_t begin = 0;
  while (begin <= list.size() && !list.empty()) {
    const std::size_t end = list.find(',', begin);
    const std::string file = list.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (!file.empty()) o.profile_files.push_back(file);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return o;
}

}  // namespace wns::dds
