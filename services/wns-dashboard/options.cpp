#include "options.hpp"

#include "channels.hpp"

namespace wns::dashboard {

void add_keys(service::Config& c) {
  c.add_string("dashboard.address", "127.0.0.1", "address the HTTP and WebSocket server binds");
  c.add_int("dashboard.port", 8765, 0, 65535, "",
            "TCP port of the page and the Foxglove WebSocket (0: ephemeral, printed)");
  c.add_int("dashboard.client_queue_frames", 512, 1, 1000000, "frames",
            "data frames queued per client; a full queue drops its oldest frame (counted)");
  c.add_int("dashboard.leap_seconds", 18, 0, 100, "s", "GPS - UTC offset used for the LocationFix timestamps");
  c.add_double("dashboard.up_variance_m2", 0.0, 0.0, 1e12, "m^2",
               "LocationFix up variance (the filter holds the height at the start point's)");
  c.add_int("dashboard.history_points", 2000, 0, 10000000, "points",
            "each wearer's track kept for a page or client that joins late (wns_track_history): every pose up to "
            "this many, then every 2nd, 4th, ... (0: none)");
  c.add_string("dashboard.smoothed_recording", "",
               "an MCAP recording of smoothed poses (wns-replay --offline --smooth --out X.mcap) whose tracks the "
               "page draws beside the live ones (wns_smoothed_track; empty: none)");
  c.add_bool("dashboard.steps", true, "also bridge wns_step_event");
  c.add_bool("dashboard.gnss_epochs", true, "also bridge wns_gnss_epoch (satellite ids, C/N0, elevation)");
  c.add_double("dashboard.exit_after_s", 0.0, 0.0, 1e7, "s", "leave after this long (0: on SIGINT or SIGTERM)");
}

ServerOptions server_options(const service::Config& c) {
  ServerOptions o;
  o.address = c.get_string("dashboard.address");
  o.port = static_cast<unsigned short>(c.get_int("dashboard.port"));
  o.client_queue_frames = static_cast<std::size_t>(c.get_int("dashboard.client_queue_frames"));
  o.history_channels = {kHistoryChannel, kSmoothedChannel};
  o.history_points = static_cast<std::size_t>(c.get_int("dashboard.history_points"));
  return o;
}

BridgeOptions bridge_options(const service::Config& c) {
  BridgeOptions o;
  o.leap_seconds = static_cast<int>(c.get_int("dashboard.leap_seconds"));
  o.up_variance_m2 = c.get_double("dashboard.up_variance_m2");
  o.steps = c.get_bool("dashboard.steps");
  o.gnss_epochs = c.get_bool("dashboard.gnss_epochs");
  o.exit_after_s = c.get_double("dashboard.exit_after_s");
  return o;
}

}  // namespace wns::dashboard
