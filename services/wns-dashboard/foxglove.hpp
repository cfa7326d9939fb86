// The server side of the Foxglove WebSocket protocol (subprotocol
// foxglove.websocket.v1, ws-protocol docs/spec.md), without sockets: the
// server's JSON ops, the binary Message Data frame, and one client's
// subscriptions with the handling of its text and binary messages.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wns::dashboard {

constexpr const char* kSubprotocol = "foxglove.websocket.v1";

/// Status levels of the "status" op.
enum class StatusLevel : int { kInfo = 0, kWarning = 1, kError = 2 };

struct Channel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;     ///< "json"
  std::string schema_name;  ///< e.g. "foxglove.LocationFix"
  std::string schema;       ///< the JSON Schema text
  std::string schema_encoding = "jsonschema";
};

std::string server_info_json(const std::string& name, const std::string& session_id);
std::string advertise_json(const std::vector<Channel>& channels);
std::string status_json(StatusLevel level, const std::string& message);

/// Message Data: opcode 0x01, uint32 LE subscription id, uint64 LE receive
/// time (ns), payload.
constexpr std::uint8_t kMessageDataOpcode = 0x01;
constexpr std::size_t kMessageDataHeaderBytes = 13;
std::string message_data_frame(std::uint32_t subscription_id, std::uint64_t receive_time_ns, std::string_view payload);

/// One client's subscriptions (subscription id chosen by the client -> channel id).
class ClientSubscriptions {
 public:
  explicit ClientSubscriptions(std::vector<std::uint32_t> channel_ids);

  struct Outcome {
    std::vector<std::string> replies;                                 ///< status ops for the client
    std::vector<std::pair<std::uint32_t, std::uint32_t>> subscribed;  ///< (subscription id, channel id)
    std::vector<std::uint32_t> unsubscribed;                          ///< subscription ids
    unsigned errors = 0;                                              ///< bad requests in the message
  };

  /// A text message: subscribe, unsubscribe; anything else (malformed JSON,
  /// unknown op, bad fields, unknown channel, reused id) gets an error status.
  Outcome handle_text(std::string_view text);
  /// Binary messages from clients are not supported (no clientPublish, no services).
  Outcome handle_binary(std::size_t size);

  /// The client's subscription id on a channel, if it subscribed.
  std::optional<std::uint32_t> subscription_of(std::uint32_t channel_id) const;
  std::size_t size() const { return by_subscription_.size(); }

 private:
  void subscribe(const nlohmann::json& op, Outcome& out);
  void unsubscribe(const nlohmann::json& op, Outcome& out);
  std::vector<std::uint32_t> channel_ids_;
  std::map<std::uint32_t, std::uint32_t> by_subscription_;  // subscription id -> channel id
  std::map<std::uint32_t, std::uint32_t> by_channel_;       // channel id -> subscription id
};

}  // namespace wns::dashboard
