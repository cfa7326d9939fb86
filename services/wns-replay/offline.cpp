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

/// Each wearer's smoothed poses, all of them in time order (a wearer whose records failed is named and left out).
void write_smoothed(const fusion::Engine& engine, const std::map<std::string, std::vector<fusion::Pose>>& poses,
                    std::map<std::string, std::unique_ptr<nav::FileSmootherStore>>& stores,
                    const std::map<std::string, std::uint16_t>& week,
                    const std::map<std::pair<std::string, std::uint64_t>, std::uint64_t>& log_time, double risk,
                    PoseSink& out, OfflineReport& report) {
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
  for (const auto& [p, w] : all) {
    const auto t = log_time.find({p.device_id, p.step_index});
    out.put(wns::dds::to_msg(w, p), t == log_time.end() ? 0 : t->second);
  }
  report.smoothed_poses = all.size();
}

}  // namespace

OfflineReport run_offline(const Recording& recording, fusion::EngineOptions options, PoseSink& out,
                          const OfflineOptions& offline) {
  std::map<std::pair<std::string, std::uint64_t>, std::uint64_t> log_time;  // (device, step) -> its input's log time
  std::uint64_t now_ns = 0;                                                 // the log time of the input being processed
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
        log_time[{p.device_id, p.step_index}] = now_ns;
      } else {
        out.put(wns::dds::to_msg(week[p.device_id], p), now_ns);
      }
    }
  };
  std::uint64_t index = 0;
  for (const Entry& e : recording.entries) {
    ++index;
    now_ns = e.log_time_ns;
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
  if (offline.smooth) write_smoothed(engine, forward, stores, week, log_time, risk, out, report);
  return report;
}

}  // namespace wns::replay
