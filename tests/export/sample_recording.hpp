// Recordings made the way wns-record makes them (its file side,
// RecordingFiles: omgidl schema, cdr messages), from tracks of known poses
// serialized with the generated NavPose type, with fusion status messages
// in between as a second topic the exporter must pass over.
#pragma once

#include "recorder.hpp"

#include "wns/export/track.hpp"

#include "wnsPubSubTypes.h"

#include <string>
#include <vector>

namespace wns::exports::testing {

inline wns::msg::NavPose to_navpose(const std::string& id, const TrackPoint& p) {
  wns::msg::NavPose m;
  m.device_id(id);
  m.gps_week(static_cast<std::uint16_t>(p.gps_week));
  m.t_s(p.tow_s);
  m.step_index(p.step_index);
  m.latitude_deg(p.latitude_deg);
  m.longitude_deg(p.longitude_deg);
  m.height_m(p.height_m);
  m.moved_north_m(p.north_m);
  m.moved_east_m(p.east_m);
  m.velocity_north_mps(p.velocity_north_mps);
  m.velocity_east_mps(p.velocity_east_mps);
  m.heading_rad(p.heading_rad);
  m.step_length_m(p.step_length_m);
  m.position_covariance_m2({p.cov_nn_m2, p.cov_ne_m2, p.cov_ne_m2, p.cov_ee_m2});
  m.heading_sigma_rad(p.heading_sigma_rad);
  m.satellites_used(static_cast<std::uint16_t>(p.satellites_used));
  m.satellites_rejected(static_cast<std::uint16_t>(p.satellites_rejected));
  m.mode(p.mode == Mode::kTightlyCoupled  ? wns::msg::NAV_TIGHTLY_COUPLED
         : p.mode == Mode::kDeadReckoning ? wns::msg::NAV_DEAD_RECKONING
                                          : wns::msg::NAV_INITIALIZING);
  return m;
}

template <class PubSub, class Msg>
std::vector<std::uint8_t> serialize(Msg& m) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  type.serialize(&m, &payload);
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

struct RecordingSpec {
  mcap::Compression compression = mcap::Compression::kZstd;
  std::size_t chunk_size_bytes = 4000;
  /// Indexes (over all pose messages, in writing order) whose bytes are
  /// replaced by a payload too short to decode.
  std::vector<std::size_t> garbled;
};

/// Writes the poses of the tracks interleaved in time order (one status
/// message after every fourth pose); returns the number of pose messages.
inline std::size_t write_recording(const std::string& path, const std::vector<Track>& tracks,
                                   const RecordingSpec& spec = {}) {
  record::RecordOptions o;
  o.output = path;
  o.writer.compression = spec.compression;
  o.writer.chunk_size_bytes = spec.chunk_size_bytes;
  o.writer.profile = "wns-gps";
  wns::record::RecordingFiles files(o, {dds::find_topic("wns_nav_pose"), dds::find_topic("wns_fusion_status")});
  struct Item {
    double t;
    const Track* track;
    const TrackPoint* point;
  };
  std::vector<Item> items;
  for (const Track& t : tracks) {
    for (const TrackPoint& p : t.points) items.push_back({gps_seconds(p), &t, &p});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.t < b.t; });
  std::size_t n = 0;
  for (const Item& it : items) {
    const std::uint64_t t_ns = 1'646'524'800'000'000'000ULL + static_cast<std::uint64_t>(n) * 100'000'000ULL;
    wns::msg::NavPose m = to_navpose(it.track->device_id, *it.point);
    std::vector<std::uint8_t> bytes = serialize<wns::msg::NavPosePubSubType>(m);
    if (std::find(spec.garbled.begin(), spec.garbled.end(), n) != spec.garbled.end()) bytes.resize(6);
    files.write(0, t_ns, t_ns, bytes);
    ++n;
    if (n % 4 == 0) {
      wns::msg::FusionStatus s;
      s.device_id(it.track->device_id);
      s.t_s(it.point->tow_s);
      files.write(1, t_ns + 1, t_ns + 1, serialize<wns::msg::FusionStatusPubSubType>(s));
    }
  }
  files.close();
  return n;
}

}  // namespace wns::exports::testing
