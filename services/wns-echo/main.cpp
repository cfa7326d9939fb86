// wns-echo: prints every wearer's poses as they come (one line each, or JSON
// lines), and with --status the fusion status too.
#include "wns/dds/participant.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/shutdown.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

namespace {

const char* mode_text(wns::msg::NavMode m) {
  switch (m) {
    case wns::msg::NAV_INITIALIZING: return "initializing";
    case wns::msg::NAV_TIGHTLY_COUPLED: return "tightly_coupled";
    default: return "dead_reckoning";
  }
}

// The writer's participant (its GUID prefix, hex) and the wall time the pose
// was taken here: which fusion instance published it, and when it came.
std::string receipt(const fdds::SampleInfo& info) {
  char guid[25];
  for (int i = 0; i < 12; ++i) {
    std::snprintf(guid + 2 * i, 3, "%02x", static_cast<unsigned>(info.publication_handle.value[i]));
  }
  const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  char out[96];
  std::snprintf(out, sizeof out, ", \"writer\": \"%s\", \"received_unix_s\": %.3f", guid, now_s);
  return out;
}

void print_pose(const wns::msg::NavPose& p, bool json, const fdds::SampleInfo* info) {
  const double sigma_n = std::sqrt(std::max(p.position_covariance_m2()[0], 0.0));
  const double sigma_e = std::sqrt(std::max(p.position_covariance_m2()[3], 0.0));
  if (json) {
    std::printf("{\"device_id\": \"%s\", \"gps_week\": %u, \"t_s\": %.3f, \"step\": %llu, \"lat_deg\": %.9f, "
                "\"lon_deg\": %.9f, \"height_m\": %.3f, \"north_m\": %.4f, \"east_m\": %.4f, \"heading_deg\": %.4f, "
                "\"step_length_m\": %.4f, \"gyro_bias_dps\": %.6f, \"sigma_north_m\": %.4f, \"sigma_east_m\": %.4f, "
                "\"satellites_used\": %u, \"satellites_rejected\": %u, \"mode\": \"%s\"%s}\n",
                p.device_id().c_str(), p.gps_week(), p.t_s(), static_cast<unsigned long long>(p.step_index()),
                p.latitude_deg(), p.longitude_deg(), p.height_m(), p.moved_north_m(), p.moved_east_m(),
                p.heading_rad() * 180.0 / 3.14159265358979323846, p.step_length_m(),
                p.gyro_bias_radps() * 180.0 / 3.14159265358979323846, sigma_n, sigma_e, p.satellites_used(),
                p.satellites_rejected(), mode_text(p.mode()), info ? receipt(*info).c_str() : "");
  } else {
    std::printf("%s step %5llu t %.2f  lat %.7f lon %.7f  N %8.2f E %8.2f m  hdg %6.1f deg  +-%.2f m  sats %u/%u  %s\n",
                p.device_id().c_str(), static_cast<unsigned long long>(p.step_index()), p.t_s(), p.latitude_deg(),
                p.longitude_deg(), p.moved_north_m(), p.moved_east_m(),
                p.heading_rad() * 180.0 / 3.14159265358979323846, std::hypot(sigma_n, sigma_e), p.satellites_used(),
                p.satellites_rejected(), mode_text(p.mode()));
  }
}

// A JSON string literal of text: quotes, backslashes and control characters escaped.
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void print_status(const wns::msg::FusionStatus& s, bool json) {
  if (json) {
    std::printf(
        "{\"status\": true, \"device_id\": \"%s\", \"t_s\": %.3f, \"mode\": \"%s\", \"steps\": %llu, \"epochs\": %llu, "
        "\"measurements_rejected\": %llu, \"nis_mean_per_dof\": %.3f, \"gnss_gap_s\": %.2f, \"steps_rejected\": %llu, "
        "\"epochs_rejected\": %llu, \"last_warning\": %s}\n",
        s.device_id().c_str(), s.t_s(), mode_text(s.mode()), static_cast<unsigned long long>(s.steps()),
        static_cast<unsigned long long>(s.epochs()), static_cast<unsigned long long>(s.measurements_rejected()),
        s.nis_mean_per_dof(), s.gnss_gap_s(), static_cast<unsigned long long>(s.steps_rejected()),
        static_cast<unsigned long long>(s.epochs_rejected()), json_string(s.last_warning().to_string()).c_str());
  } else {
    std::printf("%s status t %.2f  %s  steps %llu epochs %llu  gap %.1f s  NIS/dof %.2f  %s\n", s.device_id().c_str(),
                s.t_s(), mode_text(s.mode()), static_cast<unsigned long long>(s.steps()),
                static_cast<unsigned long long>(s.epochs()), s.gnss_gap_s(), s.nis_mean_per_dof(),
                s.last_warning().c_str());
  }
}

// The echo.* keys, beside the common ones.
void declare_keys(wns::service::Config& config) {
  wns::service::add_common_keys(config);
  config.add_string("echo.format", "text", "text or json (one JSON object per line)",
                    [](const std::string& v) { return v == "text" || v == "json" ? "" : "must be text or json"; });
  config.add_bool("echo.status", false, "print the fusion status too");
  config.add_bool("echo.receipt", false,
                  "JSON poses also name their writer (the publishing participant) and the wall time they came");
  config.add_bool("echo.latest", false,
                  "keep only each wearer's latest pose (a dashboard's view) instead of every one");
  config.add_int("echo.samples", 0, 0, 1000000000, "", "leave after this many poses (0: no limit)");
  config.add_double("echo.timeout_s", 0.0, 0.0, 86400.0, "s",
                    "leave after this long without a pose once one came, or without any at all (0: never)");
}

}  // namespace

int main(int argc, char** argv) {
  wns::service::Config config;
  declare_keys(config);
  const wns::service::CliSpec spec{"wns-echo",
                                   "Prints the poses (and status) every wearer's fusion publishes.",
                                   {{"--format", "echo.format"},
                                    {"--status", "echo.status"},
                                    {"--latest", "echo.latest"},
                                    {"--samples", "echo.samples"},
                                    {"--timeout", "echo.timeout_s"}}};
  const int parsed = wns::service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;
  const bool json = config.get_string("echo.format") == "json";
  const bool with_status = config.get_bool("echo.status");
  const auto max_samples = static_cast<std::uint64_t>(config.get_int("echo.samples"));
  const double timeout_s = config.get_double("echo.timeout_s");

  fdds::GuardCondition stop;
  wns::service::ShutdownSignals signals([&stop](int) { stop.set_trigger_value(true); });
  std::unique_ptr<wns::dds::Participant> participant;
  fdds::DataReader* poses = nullptr;
  fdds::DataReader* status = nullptr;
  try {
    participant = std::make_unique<wns::dds::Participant>(wns::dds::dds_options(config));
    poses = participant->reader(wns::dds::topic::kPose, wns::dds::pose_type(),
                                config.get_bool("echo.latest") ? "pose_latest_reader" : "pose_reader");
    if (with_status) status = participant->reader(wns::dds::topic::kStatus, wns::dds::status_type(), "pose_reader");
  } catch (const wns::dds::DdsError& e) {
    wns::service::log_error(e.what());
    return wns::service::kExitDds;
  }
  fdds::WaitSet waitset;
  waitset.attach_condition(stop);
  for (fdds::DataReader* r : {poses, status}) {
    if (r == nullptr) continue;
    r->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    waitset.attach_condition(r->get_statuscondition());
  }
  std::uint64_t count = 0;
  const bool latest = config.get_bool("echo.latest");
  const bool with_receipt = config.get_bool("echo.receipt");
  auto last = std::chrono::steady_clock::now();
  while (!stop.get_trigger_value()) {
    fdds::ConditionSeq active;
    waitset.wait(active, eprosima::fastrtps::Duration_t(0.2));
    // The latest-pose view refreshes at 5 Hz: what arrived meanwhile (a late
    // joiner's burst of history included) has replaced older poses of the
    // same wearer in the keep-last-1 reader.
    if (latest) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    wns::msg::NavPose p;
    fdds::SampleInfo info;
    while (poses->take_next_sample(&p, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      print_pose(p, json, with_receipt ? &info : nullptr);
      last = std::chrono::steady_clock::now();
      if (max_samples > 0 && ++count >= max_samples) break;
    }
    if (status != nullptr) {
      wns::msg::FusionStatus s;
      while (status->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) print_status(s, json);
      }
    }
    std::fflush(stdout);
    if (max_samples > 0 && count >= max_samples) break;
    if (timeout_s > 0.0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() > timeout_s) {
      break;
    }
  }
  return wns::service::kExitOk;
}
