#include "wns/dds/shards.hpp"

#include "wns/fusion/membership.hpp"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include <algorithm>
#include <chrono>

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

bool WearerWriters::wait_for_acknowledgments(double timeout_s, std::string* unacknowledged) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool all = true;
  for (std::size_t k = 0; k < by_shard_.size(); ++k) {
    if (by_shard_[k] == nullptr) continue;
    const double left_s =
        std::max(0.0, std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count());
    if (by_shard_[k]->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(left_s)) ==
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      continue;
    }
    all = false;
    if (unacknowledged != nullptr) {
      if (!unacknowledged->empty()) *unacknowledged += ", ";
      *unacknowledged += topic_name_ + (shards_ == 0 ? std::string() : " in " + shard_partition(k));
    }
  }
  return all;
}

}  // namespace wns::dds
