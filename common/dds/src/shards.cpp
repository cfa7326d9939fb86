#include "wns/dds/shards.hpp"

#include "wns/fusion/membership.hpp"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

namespace wns::dds {

namespace fdds = eprosima::fastdds::dds;

std::string shard_partition(std::uint32_t shard) { return "wns.shard." + std::to_string(shard); }

WearerWriters::WearerWriters(Participant& participant, std::string topic_name, std::string type_name,
                             std::string qos_profile, std::uint32_t shards, const std::vector<std::string>& device_ids)
    : participant_(participant),
      topic_name_(std::move(topic_name)),
      type_name_(std::move(type_name)),
      qos_profile_(std::move(qos_profile)),
      shards_(shards),
      by_shard_(shards == 0 ? 1 : shards, nullptr) {
  if (shards_ == 0) {
    by_shard_[0] = participant_.writer(topic_name_, type_name_, qos_profile_);
    return;
  }
  for (const std::string& id : device_ids) for_device(id);
}

fdds::DataWriter* WearerWriters::for_device(const std::string& device_id) {
  if (shards_ == 0) return by_shard_[0];
  const std::uint32_t k = fusion::shard_of(device_id, shards_);
  fdds::DataWriter*& w = by_shard_[k];
  if (w == nullptr) w = participant_.writer_in(shard_partition(k), topic_name_, type_name_, qos_profile_);
  return w;
}

std::vector<fdds::DataWriter*> WearerWriters::all() const {
  std::vector<fdds::DataWriter*> out;
  for (fdds::DataWriter* w : by_shard_) {
    if (w != nullptr) out.push_back(w);
  }
  return out;
}

int WearerWriters::matched_readers() const {
  int n = 0;
  for (fdds::DataWriter* w : all()) {
    fdds::PublicationMatchedStatus st;
    w->get_publication_matched_status(st);
    n += st.current_count;
  }
  return n;
}

}  // namespace wns::dds
