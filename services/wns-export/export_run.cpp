#include "export_run.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace wns::exporter {

namespace {

// Written under a temporary name and renamed, so OUT is never half written.
template <class Write>
void write_file(const std::string& path, Write write) {
  const std::string temp = path + ".part";
  {
    std::ofstream f(temp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot open " + temp + " for writing");
    write(f);
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + temp);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + temp + " to " + path);
}

std::string safe_name(const std::string& id) {
  std::string out = id;
  for (char& c : out) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    if (!ok) c = '_';
  }
  return out;
}

}  // namespace

std::vector<std::string> nmea_paths(const std::string& out, const std::vector<std::string>& device_ids) {
  if (device_ids.size() <= 1) return {out};
  const std::size_t slash = out.find_last_of('/');
  const std::size_t dot = out.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  const std::string stem = has_ext ? out.substr(0, dot) : out;
  const std::string ext = has_ext ? out.substr(dot) : "";
  std::vector<std::string> paths;
  for (const std::string& id : device_ids) paths.push_back(stem + "_" + safe_name(id) + ext);
  return paths;
}

ExportReport run_export(const ExportOptions& options, const std::atomic<bool>& stop) {
  ExportReport report;
  exports::TrackSet set;
  if (options.live) {
    read_live(options.live_options, options.devices, set, report.input, stop);
  } else {
    read_recording(options.input, options.devices, set, report.input);
  }
  const std::vector<exports::Track> tracks = set.tracks();
  report.tracks = tracks.size();
  for (const exports::Track& t : tracks) report.points_written += t.points.size();
  if (options.format == exports::Format::kNmea) {
    std::vector<std::string> ids;
    for (const exports::Track& t : tracks) ids.push_back(t.device_id);
    const std::vector<std::string> paths = nmea_paths(options.out, ids);
    if (tracks.empty()) {
      write_file(options.out, [](std::ostream&) {});
      report.files.push_back(options.out);
    }
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      write_file(paths[i], [&](std::ostream& f) { exports::write_nmea(f, tracks[i]); });
      report.files.push_back(paths[i]);
    }
    return report;
  }
  write_file(options.out, [&](std::ostream& f) {
    switch (options.format) {
      case exports::Format::kGpx: exports::write_gpx(f, tracks); break;
      case exports::Format::kKml: exports::write_kml(f, tracks); break;
      case exports::Format::kGeoJson: exports::write_geojson(f, tracks); break;
      case exports::Format::kCsv: exports::write_csv(f, tracks); break;
      case exports::Format::kNmea: break;  // above
    }
  });
  report.files.push_back(options.out);
  return report;
}

}  // namespace wns::exporter
