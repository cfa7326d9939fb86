#include "offline.hpp"

#include "wns/dds/convert.hpp"
#include "wns/fusion/smoothing.hpp"
#include "wns/nav/smoother_file.hpp"
#include "wns/service/log.hpp"

#include "wnsPubSubTypes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>

namespace wns::replay {

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class PubSub, class Msg>
bool decode(const std::vector<std::uint8_t>& bytes, Msg& out) {
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  PubSub type;
  try {
    return type.deserialize(&payload, &out);
  } catch (...) {  // fastcdr throws on a payload shorter than its fields
    return false;
  }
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

/// Each wearer's smoothed poses, all of them in time order (a wearer whose records failed is named and left out).
void print_smoothed(const fusion::Engine& engine, const std::map<std::string, std::vector<fusion::Pose>>& poses,
                    std::map<std::string, std::unique_ptr<nav::FileSmootherStore>>& stores,
                    const std::map<std::string, std::uint16_t>& week, double risk, std::FILE* out,
                    OfflineReport& report) {
  std::vector<std::pair<fusion::Pose, std::uint16_t>> all;
  for (const auto& [id, forward] : poses) {
    const fusion::Wearer* w = engine.find(id);
    nav::FileSmootherStore* store = stores.count(id) > 0 ? stores.at(id).get() : nullptr;
    if (!w || !w->filter() || !store) continue;
    const fusion::SmoothedWalk walk = fusion::smooth_walk(*w->filter(), *store);
    if (!walk.ok) {
      ++report.smoothing_failures;
      service::log_error(id + ": smoothing failed: " + walk.error + "; its poses are left out");
      continue;
    }
    int left_out = 0;
    for (fusion::Pose& p : fusion::smoothed_poses(forward, walk, w->filter()->frame(), risk, left_out))
      all.emplace_back(std::move(p), week.at(id));
    if (left_out > 0) service::log_info(id + ": " + std::to_string(left_out) + " poses before its filter started");
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first.solution.t_s < b.first.solution.t_s; });
  for (const auto& [p, w] : all) print_pose_json(out, wns::dds::to_msg(w, p));
  report.smoothed_poses = all.size();
}

}  // namespace

OfflineReport run_offline(const Recording& recording, fusion::EngineOptions options, std::FILE* out,
                          const OfflineOptions& offline) {
  const double risk = options.filter.protection_level_risk;
  fusion::Engine engine(std::move(options));
  std::map<std::string, std::uint16_t> week;
  std::map<std::string, std::unique_ptr<nav::FileSmootherStore>> stores;
  std::map<std::string, std::vector<fusion::Pose>> forward;
  OfflineReport report;
  if (offline.smooth) {
    engine.record_for_smoothing([&](const std::string& id) -> nav::SmootherStore* {
      auto store = std::make_unique<nav::FileSmootherStore>(offline.smoother_directory);
      if (!store->ok()) {
        ++report.smoothing_failures;
        service::log_error(id + ": " + store->open_error() + "; its walk is not smoothed");
        return nullptr;
      }
      return (stores[id] = std::move(store)).get();
    });
  }
  const auto emit = [&](const std::vector<fusion::Pose>& poses) {
    for (const fusion::Pose& p : poses) {
      ++report.poses;
      if (offline.smooth) {
        forward[p.device_id].push_back(p);
      } else {
        print_pose_json(out, wns::dds::to_msg(week[p.device_id], p));
      }
    }
  };
  std::uint64_t index = 0;
  for (const Entry& e : recording.entries) {
    ++index;
    const std::string where = e.topic->topic + " message " + std::to_string(index) + " (log time " +
                              std::to_string(e.log_time_ns) + " ns)";
    if (e.topic->topic == wns::dds::topic::kSteps) {
      msg::StepEvent m;
      nav::StepEvent s;
      if (!decode<msg::StepEventPubSubType>(e.bytes, m)) {
        ++report.rejected;
        service::log_warn(where + ": does not decode as " + e.topic->type_name);
        continue;
      }
      const std::string id = m.device_id().to_string();
      if (const std::string problem = wns::dds::from_msg(m, s); !problem.empty()) {
        ++report.rejected;
        service::log_warn(where + " from " + id + " rejected: " + problem);
        engine.reject(id, fusion::Stream::kSteps, "malformed step: " + problem);
        continue;
      }
      ++report.steps;
      week[id] = m.gps_week();
      emit(engine.add_step(id, s));
    } else if (e.topic->topic == wns::dds::topic::kGnss) {
      msg::GnssEpoch m;
      nav::GnssEpoch g;
      if (!decode<msg::GnssEpochPubSubType>(e.bytes, m)) {
        ++report.rejected;
        service::log_warn(where + ": does not decode as " + e.topic->type_name);
        continue;
      }
      const std::string id = m.device_id().to_string();
      if (const std::string problem = wns::dds::from_msg(m, g); !problem.empty()) {
        ++report.rejected;
        service::log_warn(where + " from " + id + " rejected: " + problem);
        engine.reject(id, fusion::Stream::kEpochs, "malformed epoch: " + problem);
        continue;
      }
      ++report.epochs;
      week[id] = m.gps_week();
      emit(engine.add_epoch(id, g));
    }
  }
  emit(engine.flush());
  if (offline.smooth) print_smoothed(engine, forward, stores, week, risk, out, report);
  return report;
}

}  // namespace wns::replay
