// The dashboard's HTTP and WebSocket server in-process on an ephemeral
// loopback port: page and counters over HTTP, the subprotocol requirement,
// the Foxglove session (replay of the latest message per key, live frames,
// unsubscribe), and a stalled client that overflows without holding up publish().
#include "foxglove_client.hpp"
#include "server.hpp"
#include "smoothed_track.hpp"

#include "wns/mcap/writer.hpp"

#include "wnsPubSubTypes.h"

#include <boost/beast/http.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <map>
#include <thread>

namespace wd = wns::dashboard;
namespace http = boost::beast::http;
using nlohmann::json;
using wd::test::FoxgloveClient;

namespace {

std::vector<wd::Channel> test_channels() {
  return {{1, "poses", "json", "test.Pose", "{}", "jsonschema"},
          {2, "fixes", "json", "foxglove.LocationFix", "{}", "jsonschema"}};
}

wd::ServerOptions test_options(std::size_t queue = 64) {
  wd::ServerOptions o;
  o.port = 0;
  o.client_queue_frames = queue;
  return o;
}

http::response<http::string_body> get(unsigned short port, const std::string& target) {
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::socket socket(ioc);
  boost::asio::ip::tcp::resolver resolver(ioc);
  boost::asio::connect(socket, resolver.resolve("127.0.0.1", std::to_string(port)));
  http::request<http::empty_body> req(http::verb::get, target, 11);
  req.set(http::field::host, "127.0.0.1");
  http::write(socket, req);
  boost::beast::flat_buffer buffer;
  http::response<http::string_body> res;
  http::read(socket, buffer, res);
  return res;
}

/// The next text message, parsed.
json next_text(FoxgloveClient& c, double timeout_s = 5.0) {
  auto m = c.read(timeout_s);
  if (!m) throw std::runtime_error("no message in time");
  if (m->binary) throw std::runtime_error("expected a text message");
  return json::parse(m->data);
}

wd::test::DataFrame next_data(FoxgloveClient& c, double timeout_s = 5.0) {
  auto m = c.read(timeout_s);
  if (!m) throw std::runtime_error("no message in time");
  if (!m->binary) throw std::runtime_error("expected a binary message, got " + m->data);
  auto f = wd::test::parse_data_frame(m->data);
  if (!f) throw std::runtime_error("not a Message Data frame");
  return *f;
}

}  // namespace

TEST(DashboardServer, ServesThePageTheCountersAndNotFound) {
  wd::Server server(test_options(), test_channels(), "<html>page</html>");
  server.start();
  auto res = get(server.port(), "/");
  EXPECT_EQ(res.result(), http::status::ok);
  EXPECT_EQ(res.body(), "<html>page</html>");
  EXPECT_NE(std::string(res[http::field::content_type]).find("text/html"), std::string::npos);
  EXPECT_EQ(get(server.port(), "/missing").result(), http::status::not_found);
  res = get(server.port(), "/stats");
  ASSERT_EQ(res.result(), http::status::ok);
  EXPECT_EQ(json::parse(res.body()).at("http_requests"), 3);
}

TEST(DashboardServer, WebSocketWithoutTheFoxgloveSubprotocolIsRefusedAndCounted) {
  wd::Server server(test_options(), test_channels(), "");
  server.start();
  EXPECT_THROW(FoxgloveClient("127.0.0.1", server.port(), false), boost::system::system_error);
  EXPECT_EQ(server.stats().bad_requests, 1u);
}

TEST(DashboardServer, ClientGetsInfoAdvertiseLatestPerKeyThenLiveFramesUntilUnsubscribe) {
  wd::Server server(test_options(), test_channels(), "");
  server.start();
  server.publish(1, "w1", R"({"n":1})", 100);
  server.publish(1, "w1", R"({"n":2})", 200);  // replaces n=1 as w1's latest
  server.publish(1, "w2", R"({"n":3})", 300);
  FoxgloveClient c("127.0.0.1", server.port());
  EXPECT_EQ(c.subprotocol(), "foxglove.websocket.v1");
  const json info = next_text(c);
  EXPECT_EQ(info.at("op"), "serverInfo");
  const json adv = next_text(c);
  ASSERT_EQ(adv.at("op"), "advertise");
  EXPECT_EQ(adv.at("channels").size(), 2u);

  c.send_text(R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":1}]})");
  auto f = next_data(c);
  EXPECT_EQ(f.subscription_id, 5u);
  EXPECT_EQ(f.payload, R"({"n":2})");
  EXPECT_EQ(f.receive_time_ns, 200u);
  f = next_data(c);
  EXPECT_EQ(f.payload, R"({"n":3})");

  server.publish(2, "w1", R"({"fix":1})", 400);  // not subscribed: not sent
  server.publish(1, "w1", R"({"n":4})", 500);
  f = next_data(c);
  EXPECT_EQ(f.payload, R"({"n":4})");
  EXPECT_EQ(f.receive_time_ns, 500u);

  c.send_text("{not json");
  const json bad = next_text(c);
  EXPECT_EQ(bad.at("op"), "status");
  EXPECT_EQ(bad.at("level"), 2);

  // Unsubscribe, then a request that fails as a marker: nothing of the
  // subscription may come after the marker's error status.
  c.send_text(R"({"op":"unsubscribe","subscriptionIds":[5]})");
  c.send_text(R"({"op":"subscribe","subscriptions":[{"id":6,"channelId":77}]})");
  for (int i = 0; i < 20; ++i) server.publish(1, "w1", R"({"n":5})", 600);
  for (;;) {
    auto m = c.read(5.0);
    ASSERT_TRUE(m) << "no marker status";
    if (!m->binary) {
      EXPECT_NE(json::parse(m->data).at("message").get<std::string>().find("unknown channel id 77"), std::string::npos);
      break;
    }
  }
  for (int i = 0; i < 20; ++i) server.publish(1, "w1", R"({"n":6})", 700);
  EXPECT_FALSE(c.read(0.5)) << "a frame came after unsubscribe";
  EXPECT_EQ(server.stats().bad_requests, 2u);
  EXPECT_EQ(server.stats().clients, 1u);
}

TEST(DashboardServer, StalledClientDropsItsOldestFramesWhileOthersAndPublishCarryOn) {
  wd::Server server(test_options(8), test_channels(), "");
  server.start();
  FoxgloveClient stalled("127.0.0.1", server.port());
  FoxgloveClient reader("127.0.0.1", server.port());
  for (FoxgloveClient* c : {&stalled, &reader}) {
    next_text(*c);
    next_text(*c);
    c->send_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  }
  // Let both subscriptions land (the reader's is confirmed by a first frame).
  server.publish(1, "k", "\"first\"", 1);
  EXPECT_EQ(next_data(reader).payload, "\"first\"");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));

  const std::string big(64 * 1024, 'x');
  const std::string payload = "\"" + big + "\"";
  constexpr int kMessages = 600;  // 38 MB: more than loopback socket buffers hold
  std::atomic<int> received{0};
  std::atomic<bool> got_last{false};
  std::thread drain([&] {
    try {
      for (;;) {
        auto m = reader.read(3.0);
        if (!m) break;
        ++received;
        auto f = wd::test::parse_data_frame(m->data);
        if (f && f->payload == "\"last\"") {
          got_last = true;
          break;
        }
      }
    } catch (const std::exception&) {
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kMessages; ++i) server.publish(1, "k", payload, 2);
  server.publish(1, "k", "\"last\"", 3);
  const double publish_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  drain.join();
  EXPECT_TRUE(got_last) << "the reading client never got the newest message";
  EXPECT_GT(server.stats().frames_dropped, 0u) << "the stalled client's queue never overflowed";
  EXPECT_LT(publish_s, 5.0) << "publish() waited for a client";
}

// A client that joins late gets each wearer's track so far on the history channel: one frame per wearer, from the
// first point on, thinned to every stride-th point once more than history_points came.
TEST(DashboardServer, ALateSubscriberGetsEachKeysHistoryFromItsFirstPointThinnedByAStride) {
  wd::ServerOptions o = test_options(64);
  o.history_channels = {3};
  o.history_points = 100;
  std::vector<wd::Channel> channels = test_channels();
  channels.push_back({3, "history", "json", "test.History", "{}", "jsonschema"});
  wd::Server server(o, channels, "");
  server.start();
  for (int step = 1; step <= 1000; ++step) server.add_history(3, "w1", json{{"step", step}}.dump(), 10u * step);
  for (int step = 1; step <= 10; ++step) server.add_history(3, "w2", json{{"step", step}}.dump(), 10u * step);
  FoxgloveClient c("127.0.0.1", server.port());
  next_text(c);  // serverInfo
  next_text(c);  // advertise
  c.send_text(R"({"op":"subscribe","subscriptions":[{"id":9,"channelId":3}]})");
  std::map<std::string, json> got;
  for (int i = 0; i < 2; ++i) {
    const wd::test::DataFrame f = next_data(c);
    EXPECT_EQ(f.subscription_id, 9u);
    const json h = json::parse(f.payload);
    got[h.at("device_id").get<std::string>()] = h;
  }
  ASSERT_EQ(got.count("w1"), 1u);
  ASSERT_EQ(got.count("w2"), 1u);
  const json& w1 = got["w1"];
  const int stride = w1.at("stride").get<int>();
  EXPECT_EQ(w1.at("points_seen"), 1000);
  EXPECT_EQ(stride, 16);  // 1000 points into at most 100: 1, 2, 4, 8, 16
  const json& points = w1.at("points");
  ASSERT_EQ(points.size(), static_cast<std::size_t>((1000 + stride - 1) / stride));
  EXPECT_LE(points.size(), 100u);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(points[i].at("step"), 1 + static_cast<int>(i) * stride);
  EXPECT_EQ(got["w2"].at("stride"), 1);
  EXPECT_EQ(got["w2"].at("points").size(), 10u);
  EXPECT_EQ(got["w2"].at("points").front().at("step"), 1);
  // The history is sent on subscribe only; live points go on the pose channel.
  server.add_history(3, "w1", json{{"step", 1001}}.dump(), 10010);
  EXPECT_FALSE(c.read(0.3)) << "a history frame came without a subscribe";
}

// A smoothed recording (wns-replay --offline --smooth --out X.mcap) for the page: its poses become each wearer's
// track on the smoothed channel; a message that does not decode is counted and named, the rest kept.
TEST(DashboardServer, ASmoothedRecordingsPosesBecomeEachWearersSmoothedTrack) {
  const std::string path = ::testing::TempDir() + "/smoothed_poses.mcap";
  {
    wns::mcap::Writer w(path, wns::mcap::WriterOptions{});
    const std::uint16_t schema = w.add_schema("wns::msg::NavPose", "omgidl", "module wns {};");
    const std::uint16_t ch = w.add_channel(schema, "wns_nav_pose", "cdr");
    std::uint32_t seq = 0;
    for (int step = 1; step <= 30; ++step) {
      for (const char* id : {"wearer-a", "wearer-b"}) {
        wns::msg::NavPose p;
        p.device_id(id);
        p.step_index(static_cast<unsigned long long>(step));
        p.moved_north_m(0.7 * step);
        wns::msg::NavPosePubSubType type;
        eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
        type.serialize(&p, &payload);
        w.write(ch, seq++, 1000u * step, 1000u * step, payload.data, payload.length);
      }
    }
    const std::uint8_t garbage[3] = {1, 2, 3};
    w.write(ch, seq++, 99999, 99999, garbage, sizeof garbage);
    w.close();
  }
  wd::ServerOptions o = test_options(64);
  o.history_channels = {7};
  std::vector<wd::Channel> channels = test_channels();
  channels.push_back({7, "wns_smoothed_track", "json", "wns.dashboard.TrackHistory", "{}", "jsonschema"});
  wd::Server server(o, channels, "");
  server.start();
  const wd::SmoothedLoad load = wd::load_smoothed_recording(path, server, 7);
  EXPECT_TRUE(load.ok);
  EXPECT_EQ(load.poses, 60u);
  EXPECT_EQ(load.rejected, 1u);
  ASSERT_EQ(load.problems.size(), 1u);
  EXPECT_NE(load.problems.front().find("message 61"), std::string::npos) << load.problems.front();
  FoxgloveClient c("127.0.0.1", server.port());
  next_text(c);
  next_text(c);
  c.send_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":7}]})");
  for (int i = 0; i < 2; ++i) {
    const json h = json::parse(next_data(c).payload);
    const json& points = h.at("points");
    ASSERT_EQ(points.size(), 30u) << h.at("device_id");
    EXPECT_EQ(points.front().at("step"), 1);
    EXPECT_NEAR(points.back().at("north_m").get<double>(), 21.0, 1e-9);
  }
  const wd::SmoothedLoad missing = wd::load_smoothed_recording(path + ".missing", server, 7);
  EXPECT_FALSE(missing.ok);
  ASSERT_FALSE(missing.problems.empty());
  EXPECT_NE(missing.problems.front().find(".missing"), std::string::npos);
}
