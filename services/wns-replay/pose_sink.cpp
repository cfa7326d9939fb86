#include "pose_sink.hpp"

#include "wns/dds/raw_topics.hpp"
#include "wns/idl/text.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace wns::replay {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const char* mode_text(msg::NavMode m) {
  switch (m) {
    case msg::NAV_INITIALIZING: return "initializing";
    case msg::NAV_TIGHTLY_COUPLED: return "tightly_coupled";
    default: return "dead_reckoning";
  }
}

// The line wns-echo --format json prints for a pose.
void print_pose_json(std::FILE* out, const msg::NavPose& p) {
  constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
  const double sigma_n = std::sqrt(std::max(p.position_covariance_m2()[0], 0.0));
  const double sigma_e = std::sqrt(std::max(p.position_covariance_m2()[3], 0.0));
  std::fprintf(out,
               "{\"device_id\": \"%s\", \"gps_week\": %u, \"t_s\": %.3f, \"step\": %llu, \"lat_deg\": %.9f, "
               "\"lon_deg\": %.9f, \"height_m\": %.3f, \"north_m\": %.4f, \"east_m\": %.4f, \"heading_deg\": %.4f, "
               "\"step_length_m\": %.4f, \"gyro_bias_dps\": %.6f, \"sigma_north_m\": %.4f, \"sigma_east_m\": %.4f, "
               "\"satellites_used\": %u, \"satellites_rejected\": %u, \"mode\": \"%s\"}\n",
               p.device_id().c_str(), p.gps_week(), p.t_s(), static_cast<unsigned long long>(p.step_index()),
               p.latitude_deg(), p.longitude_deg(), p.height_m(), p.moved_north_m(), p.moved_east_m(),
               p.heading_rad() * kRadToDeg, p.step_length_m(), p.gyro_bias_radps() * kRadToDeg, sigma_n, sigma_e,
               p.satellites_used(), p.satellites_rejected(), mode_text(p.mode()));
}

}  // namespace

PoseSink::PoseSink(const std::string& path) : path_(path) {
  if (path == "-") {
    json_ = stdout;
    return;
  }
  if (!ends_with(path, ".mcap")) {
    json_ = std::fopen(path.c_str(), "w");
    if (!json_) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
    return;
  }
  const dds::TopicInfo* pose = dds::find_topic(dds::topic::kPose);
  mcap::WriterOptions o;
  o.profile = "wns-gps";
  mcap_ = std::make_unique<mcap::Writer>(path, o);
  const std::uint16_t schema = mcap_->add_schema(pose->type_name, "omgidl", wns::idl::kWnsIdl);
  channel_ = mcap_->add_channel(schema, pose->topic, "cdr",
                                {{"dds_type", pose->type_name},
                                 {"qos_reader_profile", pose->reader_profile},
                                 {"qos_writer_profile", pose->writer_profile},
                                 {"written_by", "wns-replay --offline"}});
}

PoseSink::~PoseSink() {
  if (json_ && json_ != stdout) std::fclose(json_);
  // An unclosed MCAP writer closes in its destructor, its errors swallowed: close() reports them.
}

void PoseSink::put(const msg::NavPose& pose, std::uint64_t log_time_ns) {
  if (json_) {
    print_pose_json(json_, pose);
    return;
  }
  msg::NavPosePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  type.serialize(const_cast<msg::NavPose*>(&pose), &payload);
  mcap_->write(channel_, sequence_++, log_time_ns, log_time_ns, payload.data, payload.length);
}

std::string PoseSink::close() {
  try {
    if (mcap_) mcap_->close();
  } catch (const mcap::McapError& e) {
    return e.what();
  }
  if (json_ && std::fflush(json_) != 0) return path_ + ": " + std::strerror(errno);
  return {};
}

}  // namespace wns::replay
