// The Foxglove WebSocket protocol ops, the Message Data frame and one
// client's subscription handling, without sockets.
#include "foxglove.hpp"
#include "frame_queue.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace wd = wns::dashboard;
using nlohmann::json;

namespace {

/// The only reply of an outcome, as JSON; it must be an error status.
json only_error(const wd::ClientSubscriptions::Outcome& out) {
  EXPECT_EQ(out.errors, 1u);
  EXPECT_EQ(out.replies.size(), 1u);
  if (out.replies.empty()) return json();
  const json j = json::parse(out.replies.front());
  EXPECT_EQ(j.at("op"), "status");
  EXPECT_EQ(j.at("level"), 2);
  return j;
}

}  // namespace

TEST(FoxgloveProtocol, MessageDataFrameIsOpcodeThenLittleEndianIdAndTimeThenPayload) {
  const std::string f = wd::message_data_frame(0x01020304u, 0x1122334455667788ull, "{}");
  const std::string expected("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11{}", 15);
  EXPECT_EQ(f, expected);
  EXPECT_EQ(f.size(), wd::kMessageDataHeaderBytes + 2);
}

TEST(FoxgloveProtocol, ServerInfoAndAdvertiseCarryTheSpecFields) {
  const json info = json::parse(wd::server_info_json("wns-dashboard", "123"));
  EXPECT_EQ(info.at("op"), "serverInfo");
  EXPECT_EQ(info.at("name"), "wns-dashboard");
  EXPECT_TRUE(info.at("capabilities").is_array());
  EXPECT_EQ(info.at("sessionId"), "123");
  const json adv =
      json::parse(wd::advertise_json({{7, "wns_location_fix", "json", "foxglove.LocationFix", "{}", "jsonschema"}}));
  EXPECT_EQ(adv.at("op"), "advertise");
  ASSERT_EQ(adv.at("channels").size(), 1u);
  const json& c = adv.at("channels")[0];
  EXPECT_EQ(c.at("id"), 7);
  EXPECT_EQ(c.at("topic"), "wns_location_fix");
  EXPECT_EQ(c.at("encoding"), "json");
  EXPECT_EQ(c.at("schemaName"), "foxglove.LocationFix");
  EXPECT_EQ(c.at("schema"), "{}");
  EXPECT_EQ(c.at("schemaEncoding"), "jsonschema");
}

TEST(FoxgloveProtocol, SubscribeThenUnsubscribeMapsSubscriptionIdsToChannels) {
  wd::ClientSubscriptions subs({1, 2, 3});
  auto out =
      subs.handle_text(R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":1},{"id":11,"channelId":3}]})");
  EXPECT_EQ(out.errors, 0u);
  EXPECT_TRUE(out.replies.empty());
  ASSERT_EQ(out.subscribed.size(), 2u);
  EXPECT_EQ(subs.subscription_of(1), 10u);
  EXPECT_EQ(subs.subscription_of(3), 11u);
  EXPECT_FALSE(subs.subscription_of(2).has_value());
  out = subs.handle_text(R"({"op":"unsubscribe","subscriptionIds":[10]})");
  EXPECT_EQ(out.errors, 0u);
  EXPECT_EQ(out.unsubscribed, std::vector<std::uint32_t>{10});
  EXPECT_FALSE(subs.subscription_of(1).has_value());
  EXPECT_EQ(subs.size(), 1u);
}

TEST(FoxgloveProtocol, UnknownChannelGetsAnErrorStatusNamingIt) {
  wd::ClientSubscriptions subs({1, 2});
  const auto out =
      subs.handle_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":99},{"id":2,"channelId":2}]})");
  const json j = only_error(out);
  EXPECT_NE(j.at("message").get<std::string>().find("unknown channel id 99"), std::string::npos);
  ASSERT_EQ(out.subscribed.size(), 1u);  // the good subscription still applies
  EXPECT_EQ(subs.subscription_of(2), 2u);
}

TEST(FoxgloveProtocol, MalformedOrUnsupportedMessagesGetErrorStatuses) {
  wd::ClientSubscriptions subs({1});
  only_error(subs.handle_text("not json"));
  only_error(subs.handle_text("[1,2]"));
  only_error(subs.handle_text(R"({"subscriptions":[]})"));
  only_error(subs.handle_text(R"({"op":"getParameters","parameterNames":[]})"));
  only_error(subs.handle_text(R"({"op":"subscribe"})"));
  only_error(subs.handle_text(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})"));
  only_error(subs.handle_text(R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})"));
  only_error(subs.handle_text(R"({"op":"unsubscribe","subscriptionIds":[5]})"));
  only_error(subs.handle_binary(12));
  EXPECT_EQ(subs.size(), 0u);
}

TEST(FoxgloveProtocol, ReusedSubscriptionIdOrChannelIsRefused) {
  wd::ClientSubscriptions subs({1, 2});
  EXPECT_EQ(subs.handle_text(R"({"op":"subscribe","subscriptions":[{"id":4,"channelId":1}]})").errors, 0u);
  only_error(subs.handle_text(R"({"op":"subscribe","subscriptions":[{"id":4,"channelId":2}]})"));
  only_error(subs.handle_text(R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":1}]})"));
  EXPECT_EQ(subs.subscription_of(1), 4u);
  EXPECT_FALSE(subs.subscription_of(2).has_value());
}

TEST(FrameQueue, ControlTextsGoFirstAndAreNeverDropped) {
  wd::FrameQueue q(2);
  q.push_data(1, "a");
  q.push_control("c1");
  q.push_control("c2");
  q.push_control("c3");
  auto f = q.pop();
  ASSERT_TRUE(f);
  EXPECT_FALSE(f->binary);
  EXPECT_EQ(f->bytes, "c1");
  EXPECT_EQ(q.pop()->bytes, "c2");
  EXPECT_EQ(q.pop()->bytes, "c3");
  f = q.pop();
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->binary);
  EXPECT_EQ(f->bytes, "a");
  EXPECT_FALSE(q.pop());
  EXPECT_EQ(q.dropped(), 0u);
}

TEST(FrameQueue, FullQueueDropsTheOldestDataFrameAndCountsIt) {
  wd::FrameQueue q(3);
  EXPECT_FALSE(q.push_data(1, "1"));
  EXPECT_FALSE(q.push_data(1, "2"));
  EXPECT_FALSE(q.push_data(1, "3"));
  EXPECT_TRUE(q.push_data(1, "4"));
  EXPECT_TRUE(q.push_data(1, "5"));
  EXPECT_EQ(q.dropped(), 2u);
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.pop()->bytes, "3");
  EXPECT_EQ(q.pop()->bytes, "4");
  EXPECT_EQ(q.pop()->bytes, "5");
}

TEST(FrameQueue, UnsubscribeRemovesOnlyThatSubscriptionsQueuedFrames) {
  wd::FrameQueue q(10);
  q.push_data(1, "a");
  q.push_data(2, "b");
  q.push_data(1, "c");
  EXPECT_EQ(q.remove_subscription(1), 2u);
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(q.pop()->bytes, "b");
}
