// Internal to the server: what the WebSocket sessions share (channels,
// counters, the connected sessions, the latest message per channel and key).
#pragma once

#include "server.hpp"

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace wns::dashboard {

class WsSession;

struct LatestMessage {
  std::string payload;
  std::uint64_t receive_time_ns = 0;
};

/// One key's decimated history (Server::add_history).
struct TrackHistory {
  std::vector<std::string> points;
  std::uint64_t seen = 0;
  std::uint64_t stride = 1;
  std::uint64_t receive_time_ns = 0;  ///< of the newest point
  void add(const std::string& point_json, std::uint64_t receive_time_ns, std::size_t limit);
};

/// The history frame's payload of one key.
std::string history_frame_json(const std::string& key, const TrackHistory& h);

struct Server::Hub {
  ServerOptions options;
  std::vector<Channel> channels;
  std::string page_html;
  std::string session_id;

  std::atomic<std::uint64_t> clients{0};
  std::atomic<std::uint64_t> clients_total{0};
  std::atomic<std::uint64_t> published{0};
  std::atomic<std::uint64_t> frames_sent{0};
  std::atomic<std::uint64_t> frames_dropped{0};
  std::atomic<std::uint64_t> bad_requests{0};
  std::atomic<std::uint64_t> http_requests{0};

  /// Guards sessions and latest; taken before any session's own lock.
  std::mutex mutex;
  std::vector<std::weak_ptr<WsSession>> sessions;
  std::map<std::uint32_t, std::map<std::string, LatestMessage>> latest;  // channel -> key -> message
  std::map<std::uint32_t, std::map<std::string, TrackHistory>> history;  // channel -> key -> history

  std::vector<std::uint32_t> channel_ids() const;
  bool is_history_channel(std::uint32_t channel_id) const;
  ServerStats stats() const;
};

}  // namespace wns::dashboard
