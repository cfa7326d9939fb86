// An independent reader: Debian's gpsbabel reads our GPX, KML and NMEA
// files (gpsbabel -t -i FORMAT -f FILE -o unicsv -F OUT.csv) and the points
// it finds are compared with the poses written: the same number, the same
// coordinates, and for GPX and NMEA the same UTC times (expected times from
// the C library's gmtime, not from our conversion). unicsv prints 6
// decimals of a degree, so coordinates agree to 5e-7 deg (about 5 cm; NMEA
// 5.08e-7 deg, its minutes having 6 decimals).
#include "sample_tracks.hpp"

#include "wns/export/writers.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace wns::exports {
namespace {

namespace fs = std::filesystem;

// Half of unicsv's last decimal, and our own rounding: 9 decimals of a
// degree in GPX and KML, 6 decimals of a minute (8.3e-9 deg) in NMEA.
constexpr double kGpxKmlTolerance_deg = 0.5e-6 + 0.5e-9;
constexpr double kNmeaTolerance_deg = 0.5e-6 + 0.5e-6 / 60.0;

std::vector<std::map<std::string, std::string>> read_unicsv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  const auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string f;
    while (std::getline(ss, f, ',')) {
      if (!f.empty() && f.back() == '\r') f.pop_back();
      if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
      out.push_back(f);
    }
    return out;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

// "YYYY/MM/DD HH:MM:SS.mmm" as gpsbabel's unicsv writes date and time, from
// the GPS time through the C library: Unix time of the GPS epoch 315964800 s,
// GPST - UTC 18 s (the test's times are all in 2022).
std::string expected_unicsv_time(const TrackPoint& p) {
  const double unix_s = 315964800.0 + p.gps_week * 604800.0 + p.tow_s - 18.0;
  const auto whole = static_cast<std::time_t>(std::floor(unix_s));
  const int ms = static_cast<int>(std::lround((unix_s - static_cast<double>(whole)) * 1000.0));
  std::tm tm{};
  gmtime_r(&whole, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d/%02d/%02d %02d:%02d:%02d.%03d", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buf;
}

class Gpsbabel : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wns-export-gpsbabel-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    tracks_ = {testing::walk("east-wearer", 60, 36.5, 127.25, 30.0, 2200, 1000.25),
               testing::walk("west-wearer", 40, -33.45, -70.66, 20.0, 2200, 5000.75)};
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs gpsbabel on a file of ours; the rows of its unicsv output.
  std::vector<std::map<std::string, std::string>> babel(const std::string& format, const fs::path& in) {
    const fs::path out = dir_ / (in.filename().string() + ".unicsv");
    const std::string cmd = std::string(WNS_GPSBABEL) + " -t -i " + format + " -f '" + in.string() +
                            "' -o unicsv,utc=0 -F '" + out.string() + "' 2> '" + out.string() + ".err'";
    const int rc = std::system(cmd.c_str());
    std::ifstream err(out.string() + ".err");
    std::stringstream err_text;
    err_text << err.rdbuf();
    EXPECT_EQ(rc, 0) << cmd << "\n" << err_text.str();
    EXPECT_EQ(err_text.str(), "") << "gpsbabel complained about " << in;
    return read_unicsv(out);
  }

  // Compares gpsbabel's points with ours in order; returns the largest coordinate difference (deg).
  double compare(const std::vector<std::map<std::string, std::string>>& rows, const std::vector<TrackPoint>& points,
                 double tolerance_deg, bool with_times, const std::string& what) {
    EXPECT_EQ(rows.size(), points.size()) << what;
    double worst = 0.0;
    for (std::size_t i = 0; i < rows.size() && i < points.size(); ++i) {
      const auto& r = rows[i];
      const TrackPoint& p = points[i];
      const double dlat = std::fabs(std::stod(r.at("Latitude")) - p.latitude_deg);
      const double dlon = std::fabs(std::stod(r.at("Longitude")) - p.longitude_deg);
      worst = std::max({worst, dlat, dlon});
      EXPECT_LE(dlat, tolerance_deg) << what << " point " << i;
      EXPECT_LE(dlon, tolerance_deg) << what << " point " << i;
      if (r.count("Altitude") != 0) {  // unicsv: 1 decimal
        EXPECT_NEAR(std::stod(r.at("Altitude")), p.height_m, 0.05 + 1e-9) << what;
      }
      if (with_times) {
        if (r.count("Date") == 0 || r.count("Time") == 0) {
          ADD_FAILURE() << what << " has no times";
          continue;
        }
        EXPECT_EQ(r.at("Date") + " " + r.at("Time"), expected_unicsv_time(p)) << what << " point " << i;
      }
    }
    std::cout << what << ": " << rows.size() << " points read back, largest coordinate difference " << worst
              << " deg\n";
    return worst;
  }

  std::vector<TrackPoint> all_points() const {
    std::vector<TrackPoint> all;
    for (const Track& t : tracks_) all.insert(all.end(), t.points.begin(), t.points.end());
    return all;
  }

  fs::path dir_;
  std::vector<Track> tracks_;
};

TEST_F(Gpsbabel, ReadsOurGpxWithTheSamePointsAndTimes) {
  const fs::path f = dir_ / "out.gpx";
  std::ofstream(f) << [&] {
    std::ostringstream s;
    write_gpx(s, tracks_);
    return s.str();
  }();
  compare(babel("gpx", f), all_points(), kGpxKmlTolerance_deg, true, "gpx");
}

TEST_F(Gpsbabel, ReadsOurKmlLineStringsWithTheSamePoints) {
  const fs::path f = dir_ / "out.kml";
  std::ofstream(f) << [&] {
    std::ostringstream s;
    write_kml(s, tracks_);
    return s.str();
  }();
  compare(babel("kml", f), all_points(), kGpxKmlTolerance_deg, false, "kml");
}

TEST_F(Gpsbabel, ReadsOurNmeaWithTheSamePointsAndTimes) {
  for (const Track& t : tracks_) {
    const fs::path f = dir_ / (t.device_id + ".nmea");
    std::ofstream(f, std::ios::binary) << [&] {
      std::ostringstream s;
      write_nmea(s, t);
      return s.str();
    }();
    compare(babel("nmea", f), t.points, kNmeaTolerance_deg, true, "nmea " + t.device_id);
  }
}

TEST_F(Gpsbabel, RejectsAnNmeaSentenceWithAWrongChecksum) {
  // The reader is not blind: one corrupted character and the checksum no
  // longer matches, so gpsbabel drops that sentence and says so.
  std::ostringstream s;
  write_nmea(s, tracks_[0]);
  std::string text = s.str();
  const std::size_t at = text.find("3630.");
  ASSERT_NE(at, std::string::npos);
  text[at + 1] = '7';
  const fs::path f = dir_ / "bad.nmea";
  std::ofstream(f, std::ios::binary) << text;
  const std::string cmd = std::string(WNS_GPSBABEL) + " -t -i nmea -f '" + f.string() + "' -o unicsv -F '" +
                          (dir_ / "bad.csv").string() + "' 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512];
  std::string said;
  while (std::fgets(buf, sizeof buf, p) != nullptr) said += buf;
  ::pclose(p);
  EXPECT_NE(said.find("checksum"), std::string::npos) << said;
}

}  // namespace
}  // namespace wns::exports
