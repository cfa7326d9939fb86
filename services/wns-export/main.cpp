// wns-export: a recording (MCAP from wns-record) or the live pose stream as
// GPX 1.1, KML 2.2, GeoJSON, CSV or NMEA 0183, one track per wearer.
//   wns-export (--input REC.mcap | REC.mcap | --live) --format gpx|kml|geojson|csv|nmea --out FILE
//              [--device ID ...] [--timeout S] [--samples N]
// A damaged recording: everything in the complete chunks before the damage
// is exported, the damage (file and byte offset) and the count of bad
// messages are printed, and the exit status is 5.
#include "export_run.hpp"

#include "wns/mcap/records.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/shutdown.hpp"

#include <atomic>
#include <iostream>

namespace {

// The format from the output's extension, when --format is not given.
std::string format_from_extension(const std::string& out) {
  for (const char* f : {"gpx", "kml", "geojson", "csv", "nmea"}) {
    const std::string ext = std::string(".") + f;
    if (out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0) return f;
  }
  return "";
}

// The export.* keys, beside the common ones.
void declare_keys(wns::service::Config& config) {
  wns::service::add_common_keys(config);
  config.add_string("export.input", "", "the MCAP recording to export (or give it as the first argument)");
  config.add_bool("export.live", false, "export the live wns_nav_pose topic instead of a recording");
  config.add_string("export.format", "", "gpx, kml, geojson, csv or nmea (default: from the extension of --out)",
                    [](const std::string& v) {
                      wns::exports::Format f;
                      return v.empty() || wns::exports::parse_format(v, f) ? ""
                                                                           : "must be gpx, kml, geojson, csv or nmea";
                    });
  config.add_string("export.out", "",
                    "the output file; NMEA with several wearers: one file per wearer, "
                    "NAME_<device>.nmea");
  config.add_string("export.devices", "",
                    "device ids to export, comma-separated (--device may be repeated; "
                    "empty: all)");
  config.add_double("export.timeout_s", 10.0, 0.0, 86400.0, "s",
                    "--live: leave after this long without a pose (0: only on SIGINT or SIGTERM)");
  config.add_int("export.samples", 0, 0, 1000000000, "", "--live: leave after this many poses (0: no limit)");
}

// The options of the keys (all but the format, which the output's extension may give).
wns::exporter::ExportOptions export_options(const wns::service::Config& config) {
  wns::exporter::ExportOptions o;
  o.input = config.get_string("export.input");
  o.live = config.get_bool("export.live");
  o.out = config.get_string("export.out");
  for (const std::string& d : wns::service::split_list(config.get_string("export.devices"), ',')) {
    o.devices.insert(d);
  }
  o.live_options.dds = wns::dds::dds_options(config);
  o.live_options.timeout_s = config.get_double("export.timeout_s");
  o.live_options.samples = static_cast<std::uint64_t>(config.get_int("export.samples"));
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  namespace svc = wns::service;
  svc::Config config;
  declare_keys(config);
  svc::CliSpec spec{
      "wns-export",
      "Exports fused poses, from a recording (wns-export REC.mcap or --input REC.mcap) or live (--live, until "
      "--timeout without a pose, --samples or a signal), as GPX 1.1, KML 2.2, GeoJSON (RFC 7946), CSV or NMEA "
      "0183 (GGA and RMC, UTC), one track per device. A damaged recording: what precedes the damage is "
      "exported, the damage and the bad messages are reported, exit status 5.",
      {{"--input", "export.input"},
       {"--format", "export.format"},
       {"--out", "export.out"},
       {"--timeout", "export.timeout_s"},
       {"--samples", "export.samples"}}};
  spec.switch_flags = {{"--live", "export.live"}};
  spec.repeated_flags = {{"--device", "export.devices"}};  // --device A --device B: "A,B"
  spec.list_separator = ',';
  spec.positional_key = "export.input";  // wns-export REC.mcap
  spec.positional_most = 1;
  const int parsed = svc::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;

  wns::exporter::ExportOptions o = export_options(config);
  if (o.live == !o.input.empty()) {
    std::cerr << "wns-export: give one input: --input REC.mcap (or REC.mcap) or --live\n";
    return svc::kExitUsage;
  }
  if (o.out.empty()) {
    std::cerr << "wns-export: --out FILE is missing\n";
    return svc::kExitUsage;
  }
  std::string format = config.get_string("export.format");
  if (format.empty()) format = format_from_extension(o.out);
  if (!wns::exports::parse_format(format, o.format)) {
    std::cerr << "wns-export: --format is missing and --out " << o.out
              << " has no known extension (gpx, kml, geojson, csv, nmea)\n";
    return svc::kExitUsage;
  }

  std::atomic<bool> stop{false};
  svc::ShutdownSignals signals([&stop](int) { stop.store(true); });
  wns::exporter::ExportReport r;
  try {
    r = wns::exporter::run_export(o, stop);
  } catch (const wns::mcap::McapError& e) {
    svc::log_error(std::string(e.what()) + " [" + wns::mcap::error_kind_name(e.kind()) + "]");
    return svc::kExitInput;
  } catch (const wns::dds::DdsError& e) {
    svc::log_error(e.what());
    return svc::kExitDds;
  } catch (const std::exception& e) {
    svc::log_error(e.what());
    return svc::kExitRuntimeError;
  }
  for (const std::string& w : r.input.warnings) svc::log_warn(w);
  std::string files;
  for (const std::string& f : r.files) files += (files.empty() ? "" : ", ") + f;
  std::cout << "wns-export: " << r.points_written << " points in " << r.tracks << " tracks written to " << files << " ("
            << wns::exports::format_name(o.format) << "); " << r.input.bad << " bad messages";
  if (r.input.filtered > 0) std::cout << ", " << r.input.filtered << " poses of other devices left out";
  std::cout << "\n";
  if (!r.input.problem.empty()) {
    std::cerr << "wns-export: error: the recording is damaged: " << r.input.problem << "\n"
              << "wns-export: exported the " << r.input.poses << " poses before the damage; " << r.input.bad
              << " bad messages before it";
    if (r.input.lost_hint > 0) std::cerr << ", " << r.input.lost_hint << " records in the damaged chunk lost";
    std::cerr << "\n";
    return svc::kExitInput;
  }
  return svc::kExitOk;
}
