// The dashboard's network side on one port (Boost.Beast): HTTP GET / serves
// the built-in page, GET /stats the counters as JSON, and a WebSocket upgrade
// offering foxglove.websocket.v1 becomes a Foxglove client. publish() is
// called from the DDS side and never waits for a client: each client has a
// bounded queue that drops its oldest data frame when full.
#pragma once

#include "foxglove.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace wns::dashboard {

struct ServerOptions {
  std::string address = "127.0.0.1";
  unsigned short port = 8765;             ///< 0: an ephemeral port (see Server::port())
  std::size_t client_queue_frames = 512;  ///< data frames queued per client before dropping the oldest
  std::string name = "wns-dashboard";
  /// The channels whose new subscribers get each key's whole history (add_history), one frame per key.
  std::vector<std::uint32_t> history_channels;
  std::size_t history_points = 2000;  ///< kept per key; beyond, every other point goes and the stride doubles
};

struct ServerStats {
  std::uint64_t clients = 0;         ///< WebSocket clients connected now
  std::uint64_t clients_total = 0;   ///< since start
  std::uint64_t published = 0;       ///< messages handed to publish()
  std::uint64_t frames_sent = 0;     ///< WebSocket messages written (data and control)
  std::uint64_t frames_dropped = 0;  ///< data frames dropped from full client queues
  std::uint64_t bad_requests = 0;    ///< malformed or unsupported client messages and HTTP requests
  std::uint64_t http_requests = 0;
};

class Server {
 public:
  Server(ServerOptions options, std::vector<Channel> channels, std::string page_html);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds and listens, then serves on its own thread. Throws std::runtime_error naming the address.
  void start();
  void stop();
  unsigned short port() const;

  /// Thread-safe. key is the DDS instance (the device id): the latest message
  /// per key and channel is kept and sent to each new subscriber first, as
  /// the topics' transient-local durability does for a late DDS reader.
  void publish(std::uint32_t channel_id, const std::string& key, const std::string& payload,
               std::uint64_t receive_time_ns);
  /// Thread-safe. Adds a point (a JSON value's text) to key's history on a history channel:
  /// every point while fewer than history_points came, then every stride-th (1, 2, 4, ... as
  /// it fills), the first always kept. A new subscriber of the channel gets, per key, one
  /// frame {"device_id": key, "points_seen": N, "stride": S, "points": [...]}
  /// (history_frame_json()). A channel not in history_channels is ignored.
  void add_history(std::uint32_t channel_id, const std::string& key, const std::string& point_json,
                   std::uint64_t receive_time_ns);
  ServerStats stats() const;

  struct Hub;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wns::dashboard
