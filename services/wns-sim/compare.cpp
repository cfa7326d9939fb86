#include "compare.hpp"

#include "wns/service/shutdown.hpp"
#include "wns/sim/runner.hpp"
#include "wns/sim/wearers.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <unistd.h>

namespace wns::sim_cli {

using namespace wns::sim;

namespace {

struct LivePose {
  double north_m = 0.0;
  double east_m = 0.0;
};
using LivePoses = std::map<std::string, std::map<std::uint64_t, LivePose>>;

struct Track {
  std::vector<nav::Vec2> truth;
  std::vector<nav::Vec2> wns_only;
  std::vector<nav::Vec2> offline;
  std::map<std::uint64_t, LivePose> live;
};

/// The filter's position after every step of a run.
std::vector<nav::Vec2> positions(const FilterSetup& setup, const Scenario& s, const nav::LocalFrame& frame,
                                 const RunData& data) {
  return run_filter(setup, s, frame, data).position_ne_m;
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

std::string plot(const std::map<std::string, Track>& tracks, const std::string& png, const std::string& title) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wns-compare-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Track& t = tracks.begin()->second;
  {
    std::ofstream out(dir / "track.dat");
    for (std::size_t k = 0; k < t.truth.size(); ++k) {
      const auto it = t.live.find(k + 1);
      out << (k + 1) << ' ' << t.truth[k].y() << ' ' << t.truth[k].x() << ' ' << t.wns_only[k].y() << ' '
          << t.wns_only[k].x() << ' ';
      if (it != t.live.end()) {
        const double err = std::hypot(it->second.north_m - t.truth[k].x(), it->second.east_m - t.truth[k].y());
        out << it->second.east_m << ' ' << it->second.north_m << ' ' << err;
      } else {
        out << "NaN NaN NaN";
      }
      out << ' ' << (t.offline[k] - t.truth[k]).norm() << ' ' << (t.wns_only[k] - t.truth[k]).norm() << '\n';
    }
  }
  std::ofstream g(dir / "plot.gp");
  g << "set terminal pngcairo size 1200,1000 font 'DejaVu Sans,11'\nset output '" << png << "'\n"
    << "set termoption noenhanced\nset multiplot layout 2,1 title '" << title << " (" << tracks.begin()->first
    << ")'\nset grid\nset key outside right top\n"
    << "set size ratio -1\nset xlabel 'east (m)'\nset ylabel 'north (m)'\nset title 'Track'\n"
    << "plot '" << (dir / "track.dat").string() << "' using 2:3 with lines lw 3 lc rgb 'black' title 'truth', "
    << "'' using 4:5 with lines lw 2 lt 3 title 'dead reckoning only', '' using 6:7 with lines lw 2 lt 1 title 'fused (live)'\n"
    << "set size noratio\nset xlabel 'step'\nset ylabel 'horizontal error (m)'\nset title 'Error against truth'\nset logscale y\n"
    << "plot '' using 1:8 with lines lw 2 lt 1 title 'fused (live)', '' using 1:9 with lines lw 1 lt 2 dt 2 title 'same filter offline', "
    << "'' using 1:10 with lines lw 2 lt 3 title 'dead reckoning only'\nunset multiplot\n";
  g.close();
  const int rc = std::system(("gnuplot '" + (dir / "plot.gp").string() + "'").c_str());
  std::filesystem::remove_all(dir);
  return rc == 0 ? "" : "gnuplot failed";
}

// The poses of a wns-echo --format json file, per wearer and step; false when
// it cannot be opened. A line that is no pose is counted in bad (the first
// five named on stderr).
bool read_live_poses(const std::string& path, LivePoses& live, long& bad) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j.contains("status")) continue;
      live[j.at("device_id").get<std::string>()][j.at("step").get<std::uint64_t>()] =
          LivePose{j.at("north_m").get<double>(), j.at("east_m").get<double>()};
    } catch (const std::exception& e) {
      if (++bad <= 5) std::cerr << path << ":" << number << ": not a pose line: " << e.what() << "\n";
    }
  }
  return true;
}

}  // namespace

int compare_live_run(const Scenario& s, const CompareRequest& r) {
  LivePoses live;
  long bad = 0;
  if (!read_live_poses(r.poses_path, live, bad)) {
    std::cerr << "wns-sim: cannot open " << r.poses_path << "\n";
    return wns::service::kExitInput;
  }
  const nav::LocalFrame frame(nav::Geodetic{s.lat_deg * nav::kDegToRad, s.lon_deg * nav::kDegToRad, s.height_m});
  FilterSetup chosen;
  FilterSetup wns_only;
  bool found = false;
  for (const FilterSetup& f : default_filters(s)) {
    if (f.name == r.filter) {
      chosen = f;
      found = true;
    }
    if (f.name == "wns_only") wns_only = f;
  }
  if (!found) {
    std::cerr << "wns-sim: no filter named " << r.filter << "\n";
    return wns::service::kExitUsage;
  }
  std::map<std::string, Track> tracks;
  std::printf("%-14s %6s %9s %12s %12s %12s\n", "wearer", "poses", "missing", "live_rms_m", "offline_rms_m",
              "wns_only_m");
  std::vector<double> all_live;
  std::vector<double> all_offline;
  long missing_total = 0;
  for (int k = 0; k < static_cast<int>(live.size()) + 1000 && k < 100000; ++k) {
    const std::string id = wearer_id(r.device_prefix, k);
    auto it = live.find(id);
    if (it == live.end()) {
      if (k >= static_cast<int>(live.size())) break;
      continue;
    }
    const RunData data = generate_run(s, frame, r.first_run + k, r.seed);
    Track t;
    for (const TruthStep& ts : data.truth) t.truth.push_back(ts.d_ne_m);
    t.offline = positions(chosen, s, frame, data);
    t.wns_only = positions(wns_only, s, frame, data);
    t.live = it->second;
    std::vector<double> e_live;
    std::vector<double> e_off;
    long missing = 0;
    for (std::size_t i = 0; i < t.truth.size(); ++i) {
      e_off.push_back((t.offline[i] - t.truth[i]).norm());
      auto p = t.live.find(i + 1);
      if (p == t.live.end()) {
        ++missing;
        continue;
      }
      e_live.push_back(std::hypot(p->second.north_m - t.truth[i].x(), p->second.east_m - t.truth[i].y()));
    }
    missing_total += missing;
    all_live.insert(all_live.end(), e_live.begin(), e_live.end());
    all_offline.insert(all_offline.end(), e_off.begin(), e_off.end());
    std::printf("%-14s %6zu %9ld %12.3f %12.3f %12.3f\n", id.c_str(), t.live.size(), missing, rms(e_live), rms(e_off),
                (t.wns_only.back() - t.truth.back()).norm());
    tracks[id] = std::move(t);
  }
  if (tracks.empty()) {
    std::cerr << "wns-sim: no poses of wearers " << r.device_prefix << "-NNN in " << r.poses_path << " (" << bad
              << " lines rejected)\n";
    return wns::service::kExitInput;
  }
  std::printf("all wearers: live rms %.3f m, offline rms %.3f m (filter %s), ratio %.3f, missing poses %ld\n",
              rms(all_live), rms(all_offline), r.filter.c_str(), rms(all_live) / rms(all_offline), missing_total);
  if (!r.plot_path.empty()) {
    const std::string e = plot(tracks, r.plot_path, s.name + " live run against truth");
    if (!e.empty()) {
      std::cerr << "wns-sim: " << e << "\n";
      return wns::service::kExitRuntimeError;
    }
  }
  return 0;
}

}  // namespace wns::sim_cli
