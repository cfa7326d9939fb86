// Pipeline benchmarks, printing JSON.
//   bench_pipeline relay
//       a plain DDS relay: every step sample on bench_ping goes back as a pose on bench_pong;
//   bench_pipeline measure --target relay|fusion --wearers N --seconds S [--fusion-pid P]
//       publishes N simulated wearers (steps at 2 Hz, 1 Hz epochs of 8 satellites, spread over
//       the step period) and measures, for each step, the time from writing it to receiving
//       its pose, through the relay (the plain DDS round trip of the same samples) or through
//       wns-fusion; with the fusion's pid, its CPU time and memory too (with --rss-every S,
//       its resident memory every S seconds and the growth after the first fifth of the run).
#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/dds/shards.hpp"
#include "wns/sim/wearers.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <unordered_map>

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

namespace {

const char* kScenario = R"({
  "format": "wns-scenario/1", "name": "bench-8-satellites",
  "monte_carlo": {"runs": 1, "seed": 7},
  "start": {"lat_deg": 37.6195, "lon_deg": 127.0586, "height_m": 50.0, "gps_week": 1170, "gps_tow_s": 345600.0},
  "gait": [{"steps": 20, "frequency_hz": 2.0, "length_m": 0.7}],
  "legs": [{"steps": 40, "heading_deg": 0, "visible": [1, 2, 3, 4, 5, 6, 7, 8]},
           {"steps": 40, "heading_deg": 90, "visible": [1, 2, 3, 4, 5, 6, 7, 8]},
           {"steps": 300, "heading_deg": 180, "visible": [1, 2, 3, 4, 5, 6, 7, 8]},
           {"steps": 300, "heading_deg": 270, "visible": [1, 2, 3, 4, 5, 6, 7, 8]}],
  "satellites": [{"prn": 1, "azimuth_deg": 0, "elevation_deg": 70}, {"prn": 2, "azimuth_deg": 45, "elevation_deg": 30},
                 {"prn": 3, "azimuth_deg": 90, "elevation_deg": 50}, {"prn": 4, "azimuth_deg": 135, "elevation_deg": 20},
                 {"prn": 5, "azimuth_deg": 180, "elevation_deg": 60}, {"prn": 6, "azimuth_deg": 225, "elevation_deg": 35},
                 {"prn": 7, "azimuth_deg": 270, "elevation_deg": 45}, {"prn": 8, "azimuth_deg": 315, "elevation_deg": 25}],
  "errors": {"initial_heading_error_deg": 5.0, "gyro_bias_sigma_dps": 0.1, "gyro_white_noise_dps_rthz": 0.05,
             "gyro_rate_hz": 100.0, "step_length_bias_sigma_m": 0.02, "step_length_white_sigma_m": 0.03,
             "step_time_jitter_sigma_s": 0.01, "pseudorange_white_sigma_m": 1.0, "multipath_sigma_m": 1.0,
             "multipath_correlation_s": 60.0, "troposphere_residual_zenith_m": 0.3,
             "clock_initial_bias_sigma_m": 30000.0, "clock_initial_drift_sigma_mps": 5.0,
             "clock_bias_psd_m2_per_s": 0.009, "clock_drift_psd_m2_per_s3": 0.0355},
  "gnss": {"epoch_interval_s": 1.0}
})";

wns::dds::DdsOptions dds_options(std::uint32_t shards = 0) {
  wns::dds::DdsOptions o;
  o.profile_files = {WNS_QOS_FILE, WNS_LOOPBACK_FILE};
  o.shards = shards;
  return o;
}

int relay() {
  wns::dds::Participant p(dds_options());
  fdds::DataReader* in = p.reader("bench_ping", wns::dds::step_type(), "event_reader");
  fdds::DataWriter* out = p.writer("bench_pong", wns::dds::pose_type(), "pose_writer");
  in->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  fdds::WaitSet ws;
  ws.attach_condition(in->get_statuscondition());
  auto last = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - last).count() < 15.0) {
    fdds::ConditionSeq active;
    ws.wait(active, eprosima::fastrtps::Duration_t(0.5));
    wns::msg::StepEvent s;
    fdds::SampleInfo info;
    while (in->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      wns::msg::NavPose pose;
      pose.device_id(s.device_id());
      pose.step_index(s.index());
      pose.t_s(s.t_s());
      out->write(&pose);
      last = Clock::now();
    }
  }
  return 0;
}

struct ProcSample {
  double cpu_s = 0.0;
  double rss_mb = 0.0;
};
ProcSample proc_sample(int pid) {
  ProcSample s;
  if (pid <= 0) return s;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string f;
  double utime = 0.0, stime = 0.0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stod(f);
    if (i == 15) stime = std::stod(f);
  }
  s.cpu_s = (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) s.rss_mb = std::stod(line.substr(6)) / 1024.0;
  }
  return s;
}

int measure(const std::string& target, int wearers, double seconds, int fusion_pid, double rss_every_s,
            std::uint32_t shards) {
  const wns::sim::Scenario s = wns::sim::parse_scenario(kScenario);
  const auto walkers = wns::sim::simulated_wearers(s, wearers, 0, s.seed, "bench");
  const bool fusion = target == "fusion";
  wns::dds::Participant p(dds_options(fusion ? shards : 0));
  // As the gateways publish: each wearer into its shard's partition (dds.shards), the writers made before the run.
  std::vector<std::string> ids;
  for (const auto& w : walkers) ids.push_back(w.device_id);
  wns::dds::WearerWriters steps(p, fusion ? wns::dds::topic::kSteps : "bench_ping", wns::dds::step_type(),
                                "event_writer", fusion ? shards : 0, ids);
  std::optional<wns::dds::WearerWriters> gnss;
  if (fusion) gnss.emplace(p, wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_writer", shards, ids);
  fdds::DataReader* poses =
      p.reader(fusion ? wns::dds::topic::kPose : "bench_pong", wns::dds::pose_type(), "pose_reader");
  std::this_thread::sleep_for(std::chrono::seconds(3));  // discovery

  std::mutex mutex;
  std::unordered_map<std::string, Clock::time_point> sent;
  std::vector<double> latency_ms;
  std::atomic<bool> done{false};
  std::thread receiver([&] {
    poses->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    fdds::WaitSet ws;
    ws.attach_condition(poses->get_statuscondition());
    wns::msg::NavPose pose;
    fdds::SampleInfo info;
    while (!done) {
      fdds::ConditionSeq active;
      ws.wait(active, eprosima::fastrtps::Duration_t(0.1));
      while (poses->take_next_sample(&pose, &info) == ReturnCode_t::RETCODE_OK) {
        const auto now = Clock::now();
        if (!info.valid_data) continue;
        const std::string key = pose.device_id().to_string() + "#" + std::to_string(pose.step_index());
        const std::lock_guard<std::mutex> lock(mutex);
        auto it = sent.find(key);
        if (it == sent.end()) continue;
        latency_ms.push_back(std::chrono::duration<double, std::milli>(now - it->second).count());
        sent.erase(it);
      }
    }
  });

  // Wearer k's data runs behind the others by k/N of a step period, so the load is even.
  struct Item {
    double wall_s;
    int wearer;
    bool step;
    std::size_t index;
  };
  std::vector<Item> items;
  for (int k = 0; k < wearers; ++k) {
    const double offset = 0.5 * k / wearers;
    const auto& d = walkers[static_cast<std::size_t>(k)].data;
    for (std::size_t i = 0; i < d.steps.size(); ++i)
      items.push_back({d.steps[i].t_s - s.gps_tow_s + offset, k, true, i});
    if (fusion) {
      for (std::size_t i = 0; i < d.epochs.size(); ++i)
        items.push_back({d.epochs[i].t_s - s.gps_tow_s + offset, k, false, i});
    }
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.wall_s < b.wall_s; });
  const auto t0 = Clock::now();
  const ProcSample before = proc_sample(fusion_pid);
  // The fusion's resident memory every rss_every_s, to see whether it grows after warm-up.
  std::vector<std::pair<double, double>> rss_series;
  std::thread sampler([&] {
    if (fusion_pid <= 0 || rss_every_s <= 0.0) return;
    for (double t = 0.0; !done; t += rss_every_s) {
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t)));
      if (done) break;
      rss_series.emplace_back(t, proc_sample(fusion_pid).rss_mb);
    }
  });
  std::size_t steps_sent = 0;
  for (const Item& it : items) {
    if (it.wall_s > seconds) break;
    std::this_thread::sleep_until(
        t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(it.wall_s)));
    const auto& w = walkers[static_cast<std::size_t>(it.wearer)];
    if (it.step) {
      wns::msg::StepEvent m = wns::dds::to_msg(w.device_id, s.gps_week, w.data.steps[it.index]);
      {
        const std::lock_guard<std::mutex> lock(mutex);
        sent[w.device_id + "#" + std::to_string(m.index())] = Clock::now();
      }
      steps.for_device(w.device_id)->write(&m);
      ++steps_sent;
    } else {
      wns::msg::GnssEpoch m = wns::dds::to_msg(w.device_id, s.gps_week, it.index, w.data.epochs[it.index]);
      gnss->for_device(w.device_id)->write(&m);
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  const ProcSample after = proc_sample(fusion_pid);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  done = true;
  receiver.join();
  sampler.join();
  // Least-squares slope of RSS against time after the first fifth of the run (warm-up).
  double n = 0, st = 0, sr = 0, stt = 0, str = 0;
  std::string series;
  for (const auto& [t, r] : rss_series) {
    series += (series.empty() ? "" : ",") + std::to_string(static_cast<int>(t)) + ":" + std::to_string(r).substr(0, 6);
    if (t < 0.2 * seconds) continue;
    n += 1;
    st += t;
    sr += r;
    stt += t * t;
    str += t * r;
  }
  const double slope_mb_per_min = n >= 2 && (n * stt - st * st) > 0 ? 60.0 * (n * str - st * sr) / (n * stt - st * st)
                                                                    : 0.0;
  std::sort(latency_ms.begin(), latency_ms.end());
  const auto q = [&](double f) {
    return latency_ms.empty()
               ? -1.0
               : latency_ms[std::min(latency_ms.size() - 1, static_cast<std::size_t>(f * latency_ms.size()))];
  };
  std::printf("{\"target\": \"%s\", \"wearers\": %d, \"seconds\": %.1f, \"steps_sent\": %zu, \"poses_received\": %zu, "
              "\"lost\": %zu, \"latency_ms_p50\": %.3f, \"latency_ms_p90\": %.3f, \"latency_ms_p99\": %.3f, "
              "\"fusion_cpu_fraction\": %.3f, \"fusion_rss_mb\": %.1f, \"rss_growth_mb_per_min_after_warmup\": %.3f, "
              "\"rss_mb_series\": \"%s\"}\n",
              target.c_str(), wearers, elapsed, steps_sent, latency_ms.size(), sent.size(), q(0.5), q(0.9), q(0.99),
              fusion_pid > 0 ? (after.cpu_s - before.cpu_s) / elapsed : 0.0, after.rss_mb, slope_mb_per_min,
              series.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "relay") return relay();
  if (argc >= 2 && std::string(argv[1]) == "measure") {
    std::map<std::string, std::string> a;
    for (int i = 2; i + 1 < argc; i += 2) a[argv[i]] = argv[i + 1];
    return measure(a.count("--target") ? a["--target"] : "fusion",
                   a.count("--wearers") ? std::atoi(a["--wearers"].c_str()) : 1,
                   a.count("--seconds") ? std::atof(a["--seconds"].c_str()) : 10.0,
                   a.count("--fusion-pid") ? std::atoi(a["--fusion-pid"].c_str()) : 0,
                   a.count("--rss-every") ? std::atof(a["--rss-every"].c_str()) : 0.0,
                   static_cast<std::uint32_t>(a.count("--shards") ? std::atoi(a["--shards"].c_str()) : 32));
  }
  std::fprintf(stderr,
               "usage: bench_pipeline relay | measure --target relay|fusion --wearers N --seconds S [--fusion-pid P] "
               "[--rss-every S] [--shards N (dds.shards of the fusion, default 32)]\n");
  return 2;
}
