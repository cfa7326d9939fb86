// The system test's WebSocket client against a live wns-dashboard: checks
// serverInfo and advertise (with the foxglove.LocationFix channel), that a
// malformed op gets an error status, subscribes to the poses and the fixes,
// checks every frame (layout, device, step order, fix fields), then
// unsubscribes and checks that nothing more comes while the pipeline still
// runs (a resubscription then gets frames again). Prints one JSON line of
// figures; exit status 0 on pass, 1 with the reason on stderr.
//
// usage: dashboard_ws_client PORT DEVICES MIN_POSES_PER_DEVICE TIMEOUT_S
#include "foxglove_client.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <vector>

using nlohmann::json;
using wns::dashboard::test::FoxgloveClient;

namespace {

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void check(bool ok, const std::string& what) {
  if (!ok) throw Failure(what);
}

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

json next_text(FoxgloveClient& c) {
  for (;;) {
    auto m = c.read(10.0);
    check(m.has_value(), "no text message within 10 s");
    if (!m->binary) return json::parse(m->data);
  }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * v.size())))];
}

int run(unsigned short port, std::size_t devices, int min_poses, double timeout_s) {
  FoxgloveClient c("127.0.0.1", port);
  check(c.subprotocol() == "foxglove.websocket.v1", "server chose subprotocol \"" + c.subprotocol() + "\"");
  const json info = next_text(c);
  check(info.value("op", "") == "serverInfo", "first message is not serverInfo: " + info.dump());
  const json adv = next_text(c);
  check(adv.value("op", "") == "advertise", "second message is not advertise: " + adv.dump());
  std::int64_t pose_channel = -1, fix_channel = -1;
  for (const json& ch : adv.at("channels")) {
    if (ch.at("topic") == "wns_nav_pose" && ch.at("schemaName") == "wns.msg.NavPose") pose_channel = ch.at("id");
    if (ch.at("schemaName") == "foxglove.LocationFix") fix_channel = ch.at("id");
    check(ch.at("encoding") == "json" && ch.at("schemaEncoding") == "jsonschema",
          "channel " + ch.dump(-1).substr(0, 80));
    check(json::parse(ch.at("schema").get<std::string>()).is_object(),
          "schema of " + ch.at("topic").get<std::string>());
  }
  check(pose_channel >= 0, "no wns_nav_pose channel advertised");
  check(fix_channel >= 0, "no foxglove.LocationFix channel advertised");

  c.send_text("{\"op\": \"subscribe\", \"subscriptions\": [{\"id\": 1, \"channelId\": 999}]}");
  const json bad = next_text(c);
  check(bad.value("op", "") == "status" && bad.value("level", -1) == 2 &&
            bad.value("message", "").find("unknown channel id 999") != std::string::npos,
        "unknown channel: expected an error status, got " + bad.dump());

  const std::uint32_t kPoseSub = 10, kFixSub = 11;
  c.send_text(json{{"op", "subscribe"},
                   {"subscriptions",
                    {{{"id", kPoseSub}, {"channelId", pose_channel}}, {{"id", kFixSub}, {"channelId", fix_channel}}}}}
                  .dump());
  std::map<std::string, int> poses;
  std::map<std::string, std::uint64_t> last_step;
  std::map<std::string, int> fixes;
  std::vector<double> latency_ms;
  std::uint64_t frames = 0, bytes = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto done = [&] {
    if (poses.size() < devices) return false;
    for (const auto& [d, n] : poses) {
      if (n < min_poses || fixes[d] < 1) return false;
    }
    return true;
  };
  while (!done()) {
    const double left = timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    check(left > 0,
          "timed out with " + std::to_string(poses.size()) + " devices and " + std::to_string(frames) + " frames");
    auto m = c.read(left);
    if (!m) continue;
    if (!m->binary) continue;  // status texts are allowed
    const std::uint64_t arrived = now_ns();
    auto f = wns::dashboard::test::parse_data_frame(m->data);
    check(f.has_value(), "binary message is not Message Data");
    ++frames;
    bytes += m->data.size();
    const double lat_ms = (static_cast<double>(arrived) - static_cast<double>(f->receive_time_ns)) * 1e-6;
    check(std::fabs(lat_ms) < 60000.0, "receive time " + std::to_string(lat_ms) + " ms away from now");
    latency_ms.push_back(lat_ms);
    const json p = json::parse(f->payload);
    if (f->subscription_id == kPoseSub) {
      const std::string d = p.at("device_id");
      const std::uint64_t step = p.at("step_index");
      check(last_step.count(d) == 0 || step > last_step[d],
            d + ": step " + std::to_string(step) + " after " + std::to_string(last_step[d]));
      last_step[d] = step;
      ++poses[d];
      const std::string mode = p.at("mode");
      check(mode == "initializing" || mode == "tightly_coupled" || mode == "dead_reckoning", "mode " + mode);
    } else if (f->subscription_id == kFixSub) {
      const std::string d = p.at("frame_id");
      check(p.at("position_covariance").size() == 9, "LocationFix covariance size");
      const int type = p.at("position_covariance_type");
      check(type == 2 || type == 3, "LocationFix covariance type " + std::to_string(type));
      check(std::fabs(p.at("latitude").get<double>()) <= 90.0 && p.at("timestamp").at("sec").get<std::int64_t>() > 0,
            "LocationFix fields");
      ++fixes[d];
    } else {
      throw Failure("frame for subscription " + std::to_string(f->subscription_id));
    }
  }
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  check(poses.size() == devices,
        "expected " + std::to_string(devices) + " devices, got " + std::to_string(poses.size()));

  // Unsubscribe; the marker's error status is processed after it, so no
  // frame of either subscription may follow the marker.
  c.send_text(json{{"op", "unsubscribe"}, {"subscriptionIds", {kPoseSub, kFixSub}}}.dump());
  c.send_text("{\"op\": \"subscribe\", \"subscriptions\": [{\"id\": 12, \"channelId\": 4242}]}");
  for (;;) {
    auto m = c.read(10.0);
    check(m.has_value(), "no marker status after unsubscribe");
    if (!m->binary && json::parse(m->data).value("message", "").find("4242") != std::string::npos) break;
  }
  std::uint64_t after = 0;
  const auto quiet_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  while (std::chrono::steady_clock::now() < quiet_until) {
    auto m = c.read(0.1);
    if (m && m->binary) ++after;
  }
  check(after == 0, std::to_string(after) + " frames after unsubscribe");
  c.send_text(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 13}, {"channelId", pose_channel}}}}}.dump());
  bool again = false;
  for (int i = 0; i < 100 && !again; ++i) {
    auto m = c.read(0.1);
    again = m && m->binary && wns::dashboard::test::parse_data_frame(m->data)->subscription_id == 13;
  }
  check(again, "no frames after resubscribing (is the pipeline still running?)");

  json out{{"devices", poses.size()},
           {"frames", frames},
           {"seconds", took_s},
           {"frames_per_s", frames / took_s},
           {"bytes_per_s", bytes / took_s},
           {"latency_ms_p50", percentile(latency_ms, 0.5)},
           {"latency_ms_p99", percentile(latency_ms, 0.99)},
           {"frames_after_unsubscribe", after}};
  for (const auto& [d, n] : poses) out["poses"][d] = n;
  std::cout << out.dump() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: dashboard_ws_client PORT DEVICES MIN_POSES_PER_DEVICE TIMEOUT_S\n";
    return 2;
  }
  try {
    return run(static_cast<unsigned short>(std::stoi(argv[1])), static_cast<std::size_t>(std::stoul(argv[2])),
               std::stoi(argv[3]), std::stod(argv[4]));
  } catch (const std::exception& e) {
    std::cerr << "FAIL: " << e.what() << "\n";
    return 1;
  }
}
