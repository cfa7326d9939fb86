// wns-export's work once its options are parsed: poses from the input into
// tracks, tracks into the output file(s) of the chosen format.
#pragma once

#include "inputs.hpp"

#include "wns/export/writers.hpp"

#include <set>
#include <string>
#include <vector>

namespace wns::exporter {

struct ExportOptions {
  std::string input;  ///< an MCAP recording; empty with live
  bool live = false;  ///< subscribe to wns_nav_pose instead
  LiveOptions live_options;
  exports::Format format = exports::Format::kGpx;
  std::string out;                ///< the output file (NMEA with several devices: one per device, see nmea_paths)
  std::set<std::string> devices;  ///< empty: every device
};

struct ExportReport {
  InputReport input;
  std::uint64_t points_written = 0;
  std::uint64_t tracks = 0;
  std::vector<std::string> files;  ///< written, in order
};

/// The NMEA output files for these device ids: out itself for one device;
/// for several, out with "_<id>" before its extension (track.nmea ->
/// track_wearer-7.nmea), characters of the id outside [A-Za-z0-9._-] as '_'.
std::vector<std::string> nmea_paths(const std::string& out, const std::vector<std::string>& device_ids);

/// Reads the input and writes the output; stop ends a live input early.
/// Throws mcap::McapError when the recording cannot be read at all,
/// dds::DdsError for the live input, std::runtime_error when an output file
/// cannot be written. A damaged recording is not an error here: what came
/// before the damage is written and report.input.problem says where it is.
ExportReport run_export(const ExportOptions& options, const std::atomic<bool>& stop);

}  // namespace wns::exporter
