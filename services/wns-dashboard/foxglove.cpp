#include "foxglove.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace wns::dashboard {

using nlohmann::json;

namespace {

void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xffu));
}

void reject(ClientSubscriptions::Outcome& out, const std::string& message) {
  out.replies.push_back(status_json(StatusLevel::kError, message));
  ++out.errors;
}

/// A JSON number that is a whole value in [0, 2^32), into out.
bool as_uint32(const json& v, std::uint32_t& out) {
  if (v.is_number_unsigned() && v.get<std::uint64_t>() <= 0xffffffffu) {
    out = static_cast<std::uint32_t>(v.get<std::uint64_t>());
    return true;
  }
  if (v.is_number_integer() && v.get<std::int64_t>() >= 0 && v.get<std::int64_t>() <= 0xffffffffLL) {
    out = static_cast<std::uint32_t>(v.get<std::int64_t>());
    return true;
  }
  return false;
}

/// A field of an object that is a whole value in [0, 2^32), into out.
bool field_uint32(const json& object, const char* key, std::uint32_t& out) {
  if (!object.is_object()) return false;
  const auto it = object.find(key);
  return it != object.end() && as_uint32(*it, out);
}

}  // namespace

std::string server_info_json(const std::string& name, const std::string& session_id) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", json::array()},
              {"supportedEncodings", json::array()},
              {"metadata", json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string advertise_json(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string status_json(StatusLevel level, const std::string& message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::string message_data_frame(std::uint32_t subscription_id, std::uint64_t receive_time_ns, std::string_view payload) {
  std::string out;
  out.reserve(kMessageDataHeaderBytes + payload.size());
  out.push_back(static_cast<char>(kMessageDataOpcode));
  put_le(out, subscription_id, 4);
  put_le(out, receive_time_ns, 8);
  out.append(payload.data(), payload.size());
  return out;
}

ClientSubscriptions::ClientSubscriptions(std::vector<std::uint32_t> channel_ids)
    : channel_ids_(std::move(channel_ids)) {}

ClientSubscriptions::Outcome ClientSubscriptions::handle_text(std::string_view text) {
  Outcome out;
  const json op = json::parse(text.begin(), text.end(), nullptr, false);
  if (op.is_discarded() || !op.is_object()) {
    reject(out, "malformed message: not a JSON object");
    return out;
  }
  const auto name = op.find("op");
  if (name == op.end() || !name->is_string()) {
    reject(out, "malformed message: no string field \"op\"");
    return out;
  }
  const std::string& kind = name->get_ref<const std::string&>();
  if (kind == "subscribe") {
    subscribe(op, out);
  } else if (kind == "unsubscribe") {
    unsubscribe(op, out);
  } else {
    reject(out, "unsupported op \"" + kind + "\" (this server has no capabilities beyond subscribe/unsubscribe)");
  }
  return out;
}

ClientSubscriptions::Outcome ClientSubscriptions::handle_binary(std::size_t size) {
  Outcome out;
  reject(out, "binary client messages are not supported (no clientPublish or services); " + std::to_string(size) +
                  " bytes ignored");
  return out;
}

void ClientSubscriptions::subscribe(const json& op, Outcome& out) {
  const auto list = op.find("subscriptions");
  if (list == op.end() || !list->is_array()) {
    reject(out, "subscribe: no array field \"subscriptions\"");
    return;
  }
  for (const json& s : *list) {
    std::uint32_t id = 0, channel = 0;
    if (!field_uint32(s, "id", id) || !field_uint32(s, "channelId", channel)) {
      reject(out, "subscribe: each subscription needs integer \"id\" and \"channelId\" in [0, 2^32)");
      continue;
    }
    if (std::find(channel_ids_.begin(), channel_ids_.end(), channel) == channel_ids_.end()) {
      reject(out, "subscribe: unknown channel id " + std::to_string(channel));
      continue;
    }
    if (by_subscription_.count(id) != 0) {
      reject(out, "subscribe: subscription id " + std::to_string(id) + " is already in use");
      continue;
    }
    if (by_channel_.count(channel) != 0) {
      reject(out, "subscribe: channel " + std::to_string(channel) + " is already subscribed as id " +
                      std::to_string(by_channel_[channel]));
      continue;
    }
    by_subscription_[id] = channel;
    by_channel_[channel] = id;
    out.subscribed.emplace_back(id, channel);
  }
}

void ClientSubscriptions::unsubscribe(const json& op, Outcome& out) {
  const auto list = op.find("subscriptionIds");
  if (list == op.end() || !list->is_array()) {
    reject(out, "unsubscribe: no array field \"subscriptionIds\"");
    return;
  }
  for (const json& v : *list) {
    std::uint32_t id = 0;
    if (!as_uint32(v, id)) {
      reject(out, "unsubscribe: subscription ids are integers in [0, 2^32)");
      continue;
    }
    const auto it = by_subscription_.find(id);
    if (it == by_subscription_.end()) {
      reject(out, "unsubscribe: unknown subscription id " + std::to_string(id));
      continue;
    }
    by_channel_.erase(it->second);
    by_subscription_.erase(it);
    out.unsubscribed.push_back(id);
  }
}

std::optional<std::uint32_t> ClientSubscriptions::subscription_of(std::uint32_t channel_id) const {
  const auto it = by_channel_.find(channel_id);
  if (it == by_channel_.end()) return std::nullopt;
  return it->second;
}

}  // namespace wns::dashboard
