#include "fuse_options.hpp"

#include <wns/gnss/signals.hpp>
#include <wns/service/cli.hpp>
#include <wns/service/shutdown.hpp>

#include <cmath>

namespace wns::fuse {

namespace {

using wns::service::Config;

constexpr const char* kSystems = "GEC";

/// fuse.systems: letters of G, E, C with optional commas; "" when it parses.
std::string check_systems(const std::string& list) {
  std::string error;
  return wns::gnss::system_letters(list, kSystems, error) ? "" : error;
}

void declare_keys(Config& c) {
  wns::service::add_common_keys(c);
  c.add_string("input.ubx", "", "u-blox log of the walk (RXM-RAWX, RXM-SFRBX) (required)");
  c.add_string("input.imu", "", "IMU file of the walk (required)");
  c.add_string(
      "input.imu_format", "longmont-imu", "longmont-imu or generic (a format with a gyro)", [](const std::string& v) {
        return v == "longmont-imu" || v == "generic" ? "" : "has no gyro or is unknown (longmont-imu, generic)";
      });
  c.add_double("input.imu_time_offset_s", 0.0, -1e9, 1e9, "s",
               "added to the IMU times once on GPS time (unset: the format's, -18 s for longmont-imu, whose clock "
               "is GPS time written as Unix time; 0 for generic)");
  c.add_string("output.pos", "", "the fused track in RTKLIB .pos form (required)");
  c.add_string("output.poses", "", "a pose per step, as wns-echo --format json prints wns-fusion's (empty: none)");
  c.add_string("truth.reference", "", "RTKLIB .pos: horizontal statistics against its Q = 1 epochs (empty: none)");
  c.add_string("fuse.systems", "G,E,C", "constellations (every system the log path uses); G for GPS alone",
               check_systems);
  c.add_double("fuse.elevation_mask_deg", 10.0, 0.0, 89.999, "deg", "elevation mask");
  c.add_bool("filter.doppler", false, "Doppler measurements too");
  c.add_bool("filter.phase_differences", true,
             "the carrier phase differenced between epochs (the change of range since the last epoch)");
  c.add_bool("fuse.smooth", false,
             "write the fixed-interval smoothed (RTS) track and poses, and score it beside the forward filter's");
  c.add_string("fuse.smoother_directory", "",
               "where the smoother's per-step records are spilled, in an unnamed file (empty: $TMPDIR or /tmp)");
  c.add_double("outage.start_s", 0.0, 0.0, 1e9, "s",
               "the outage experiment (--outage START_S DURATION_S N_SATS_KEPT): its start after the first epoch");
  c.add_double("outage.duration_s", 0.0, 0.0, 1e9, "s", "its length; > 0 enables it");
  c.add_int("outage.satellites_kept", 0, 0, 64, "", "satellites kept through it (the highest ones at its start)");
}

wns::service::CliSpec spec() {
  wns::service::CliSpec s;
  s.name = "wns-fuse";
  s.summary = "The whole tightly coupled WNS/GPS filter offline on a u-blox log and its IMU file:\n"
              "  wns-fuse --ubx FILE --imu FILE --imu-format longmont-imu --out TRACK.pos\n"
              "           [--outage START_S DURATION_S N_SATS_KEPT] [--systems G,E,C] [--reference REF.pos]\n"
              "           [--imu-time-offset S] [--elevation-mask DEG] [--doppler] [--poses POSES.json] [--smooth]\n"
              "--outage keeps only N satellites from START_S after the first epoch, for DURATION_S.";
  s.flag_keys = {{"--ubx", "input.ubx"},
                 {"--imu", "input.imu"},
                 {"--imu-format", "input.imu_format"},
                 {"--imu-time-offset", "input.imu_time_offset_s"},
                 {"--out", "output.pos"},
                 {"--poses", "output.poses"},
                 {"--reference", "truth.reference"},
                 {"--systems", "fuse.systems"},
                 {"--elevation-mask", "fuse.elevation_mask_deg"}};
  s.multi_value_flags = {{"--outage", {{"outage.start_s", "outage.duration_s", "outage.satellites_kept"}, "", ""}}};
  s.switch_flags = {{"--doppler", "filter.doppler"}, {"--smooth", "fuse.smooth"}};
  return s;
}

/// The required flags and the outage's length; "" when they hold together.
std::string check_together(const Config& c) {
  if (c.get_string("input.ubx").empty() || c.get_string("input.imu").empty() || c.get_string("output.pos").empty())
    return "--ubx, --imu and --out are required";
  if (c.is_set("outage.start_s") && !(c.get_double("outage.duration_s") > 0.0))
    return "--outage: DURATION_S must be > 0";
  return "";
}

FuseOptions options_from(const Config& c) {
  FuseOptions o;
  o.filter = handheld_filter_options();
  o.ubx_path = c.get_string("input.ubx");
  o.imu_path = c.get_string("input.imu");
  o.imu_format = c.get_string("input.imu_format");
  if (c.is_set("input.imu_time_offset_s")) o.imu_time_offset_s = c.get_double("input.imu_time_offset_s");
  o.out_path = c.get_string("output.pos");
  o.poses_path = c.get_string("output.poses");
  o.reference_path = c.get_string("truth.reference");
  std::string unused;
  o.systems =
      wns::gnss::system_letters(c.get_string("fuse.systems"), kSystems, unused).value_or("");  // checked at load
  o.elevation_mask_deg = c.get_double("fuse.elevation_mask_deg");
  o.filter.use_doppler = c.get_bool("filter.doppler");
  o.filter.use_phase_differences = c.get_bool("filter.phase_differences");
  o.smooth = c.get_bool("fuse.smooth");
  o.smoother_directory = c.get_string("fuse.smoother_directory");
  o.outage.start_s = c.get_double("outage.start_s");
  o.outage.duration_s = c.get_double("outage.duration_s");
  o.outage.satellites_kept = static_cast<int>(c.get_int("outage.satellites_kept"));
  o.outage.enabled = o.outage.duration_s > 0.0;
  return o;
}

}  // namespace

std::optional<FuseOptions> parse_fuse_options(int argc, char** argv, int& exit_status) {
  Config config;
  declare_keys(config);
  exit_status = wns::service::parse_command_line(argc, argv, spec(), config, check_together);
  if (exit_status >= 0) return std::nullopt;
  return options_from(config);
}

}  // namespace wns::fuse
