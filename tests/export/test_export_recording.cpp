// End to end from a recording made with the recorder's own file side: every
// format, one point per pose; --device; a damaged or truncated recording
// exported up to the damage with the damage reported; and the wns-export
// executable's messages and exit status on such a file.
#include "sample_recording.hpp"
#include "sample_tracks.hpp"

#include "export_run.hpp"

#include "wns/mcap/reader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace wns::exports {
namespace {

namespace fs = std::filesystem;
using exporter::ExportOptions;
using exporter::ExportReport;
using exporter::run_export;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// Points in an output file, counted in the format's own terms.
std::size_t points_in(Format f, const fs::path& path) {
  const std::string text = read_text(path);
  switch (f) {
    case Format::kGpx: return count_of(text, "<trkpt ");
    case Format::kKml: {
      std::size_t n = 0;
      std::istringstream lines(text);
      std::string line;
      bool inside = false;
      while (std::getline(lines, line)) {
        if (line.find("</coordinates>") != std::string::npos) inside = false;
        else if (inside) ++n;
        else if (line.find("<coordinates>") != std::string::npos) inside = true;
      }
      return n + count_of(text, "<Point>");
    }
    case Format::kGeoJson: {
      const nlohmann::json j = nlohmann::json::parse(text);
      std::size_t n = 0;
      for (const auto& f : j.at("features")) {
        n += f.at("geometry").at("type") == "Point" ? 1 : f.at("geometry").at("coordinates").size();
      }
      return n;
    }
    case Format::kCsv: return count_of(text, "\n") - 1;  // less the header
    case Format::kNmea: return count_of(text, "$GPGGA,");
  }
  return 0;
}

class FromRecording : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wns-export-rec-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    tracks_ = {testing::walk("wearer-1", 120, 36.5, 127.25, 30.0, 2200, 1000.0),
               testing::walk("wearer-2", 90, 36.6, 127.30, 25.0, 2200, 1010.25),
               testing::walk("wearer-3", 1, 36.7, 127.35, 10.0, 2200, 1020.5)};
  }
  void TearDown() override { fs::remove_all(dir_); }

  ExportOptions options(const fs::path& input, Format f, const std::string& out) const {
    ExportOptions o;
    o.input = input.string();
    o.format = f;
    o.out = (dir_ / out).string();
    return o;
  }

  fs::path dir_;
  std::vector<Track> tracks_;
  std::atomic<bool> stop_{false};
};

TEST_F(FromRecording, EveryFormatHasOnePointPerPoseOfTheRecording) {
  const fs::path rec = dir_ / "walk.mcap";
  const std::size_t written = testing::write_recording(rec.string(), tracks_);
  ASSERT_EQ(written, 211U);
  // The poses in the file, as its own reader counts them.
  mcap::Reader reader = mcap::Reader::open_file(rec.string());
  std::size_t poses_in_file = 0;
  reader.scan([&](const mcap::Channel& ch, const mcap::MessageView&) { poses_in_file += ch.topic == "wns_nav_pose"; });
  ASSERT_EQ(poses_in_file, written);

  for (const Format f : {Format::kGpx, Format::kKml, Format::kGeoJson, Format::kCsv, Format::kNmea}) {
    SCOPED_TRACE(format_name(f));
    const ExportReport r = run_export(options(rec, f, std::string("walk.") + format_name(f)), stop_);
    EXPECT_EQ(r.input.problem, "");
    EXPECT_EQ(r.input.bad, 0U);
    EXPECT_GT(r.input.other, 0U);  // the status messages, passed over
    EXPECT_EQ(r.tracks, 3U);
    EXPECT_EQ(r.points_written, poses_in_file);
    std::size_t points = 0;
    for (const std::string& file : r.files) points += points_in(f, file);
    EXPECT_EQ(points, poses_in_file);
    if (f == Format::kNmea) {
      // Several wearers: one file each, named after the device.
      ASSERT_EQ(r.files.size(), 3U);
      EXPECT_EQ(fs::path(r.files[0]).filename(), "walk_wearer-1.nmea");
      EXPECT_EQ(points_in(f, r.files[1]), 90U);
    } else {
      ASSERT_EQ(r.files.size(), 1U);
    }
  }
}

TEST_F(FromRecording, TheCsvRowsCarryTheRecordedValues) {
  const fs::path rec = dir_ / "walk.mcap";
  testing::write_recording(rec.string(), tracks_);
  const ExportReport r = run_export(options(rec, Format::kCsv, "walk.csv"), stop_);
  std::ostringstream expected;
  write_csv(expected, tracks_);  // tracks_ are in device order, as the exporter sorts them
  EXPECT_EQ(read_text(r.files.at(0)), expected.str());
}

TEST_F(FromRecording, DeviceSelectsTheTracks) {
  const fs::path rec = dir_ / "walk.mcap";
  testing::write_recording(rec.string(), tracks_);
  ExportOptions o = options(rec, Format::kNmea, "one.nmea");
  o.devices = {"wearer-2"};
  const ExportReport r = run_export(o, stop_);
  EXPECT_EQ(r.tracks, 1U);
  EXPECT_EQ(r.input.filtered, 121U);
  ASSERT_EQ(r.files.size(), 1U);  // one wearer: the file asked for
  EXPECT_EQ(r.files[0], o.out);
  EXPECT_EQ(points_in(Format::kNmea, r.files[0]), 90U);
}

TEST_F(FromRecording, AMessageThatDoesNotDecodeIsCountedAndTheRestExported) {
  const fs::path rec = dir_ / "garbled.mcap";
  testing::RecordingSpec spec;
  spec.garbled = {5, 100};
  const std::size_t written = testing::write_recording(rec.string(), tracks_, spec);
  const ExportReport r = run_export(options(rec, Format::kGpx, "garbled.gpx"), stop_);
  EXPECT_EQ(r.input.problem, "");
  EXPECT_EQ(r.input.bad, 2U);
  EXPECT_EQ(r.points_written, written - 2);
  // Messages 1-4 are poses 0-3, message 5 a status, so pose 5 is message 7.
  ASSERT_FALSE(r.input.warnings.empty());
  EXPECT_NE(r.input.warnings[0].find("message 7 "), std::string::npos) << r.input.warnings[0];
}

// Cuts the file at a fraction of its length.
fs::path truncated_copy(const fs::path& rec, double fraction) {
  const std::string bytes = read_text(rec);
  const fs::path cut = rec.string() + ".cut.mcap";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, static_cast<std::size_t>(bytes.size() * fraction));
  return cut;
}

TEST_F(FromRecording, ATruncatedRecordingIsExportedUpToTheDamageWhichIsReported) {
  const fs::path rec = dir_ / "walk.mcap";
  testing::RecordingSpec spec;
  spec.compression = mcap::Compression::kNone;
  spec.chunk_size_bytes = 3000;  // many small chunks, so that most survive the cut
  const std::size_t written = testing::write_recording(rec.string(), tracks_, spec);
  const fs::path cut = truncated_copy(rec, 0.6);
  const ExportReport r = run_export(options(cut, Format::kGeoJson, "cut.geojson"), stop_);
  EXPECT_NE(r.input.problem.find(cut.string()), std::string::npos) << r.input.problem;
  EXPECT_NE(r.input.problem.find("byte"), std::string::npos) << r.input.problem;
  // Every complete chunk before the cut: more than half the poses, not all.
  EXPECT_GT(r.points_written, written / 2);
  EXPECT_LT(r.points_written, written);
  EXPECT_EQ(points_in(Format::kGeoJson, r.files.at(0)), r.points_written);
}

TEST_F(FromRecording, ACorruptChunkStopsTheExportThereWithItsOffset) {
  const fs::path rec = dir_ / "walk.mcap";
  testing::RecordingSpec spec;
  spec.compression = mcap::Compression::kNone;
  spec.chunk_size_bytes = 3000;
  const std::size_t written = testing::write_recording(rec.string(), tracks_, spec);
  std::string bytes = read_text(rec);
  const std::size_t at = bytes.size() / 2;
  bytes[at] = static_cast<char>(bytes[at] ^ 0x5A);  // one byte flipped inside the data section
  const fs::path bad = dir_ / "flipped.mcap";
  std::ofstream(bad, std::ios::binary) << bytes;
  const ExportReport r = run_export(options(bad, Format::kCsv, "flipped.csv"), stop_);
  EXPECT_NE(r.input.problem.find(bad.string()), std::string::npos) << r.input.problem;
  EXPECT_NE(r.input.problem.find("byte"), std::string::npos) << r.input.problem;
  EXPECT_GT(r.points_written, 0U);
  EXPECT_LT(r.points_written, written);
  EXPECT_EQ(points_in(Format::kCsv, r.files.at(0)), r.points_written);
}

TEST_F(FromRecording, ANonRecordingIsAnErrorNamingTheFile) {
  const fs::path bad = dir_ / "not.mcap";
  std::ofstream(bad) << "not an mcap file at all";
  try {
    run_export(options(bad, Format::kGpx, "x.gpx"), stop_);
    FAIL() << "no error";
  } catch (const mcap::McapError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.gpx"));
}

// The executable on a truncated file: partial output, the damage and the
// bad-message count on stderr, exit status 5.
TEST_F(FromRecording, TheToolReportsTheDamageAndExitsWithFive) {
  const fs::path rec = dir_ / "walk.mcap";
  testing::RecordingSpec spec;
  spec.compression = mcap::Compression::kNone;
  spec.chunk_size_bytes = 3000;
  spec.garbled = {3};
  testing::write_recording(rec.string(), tracks_, spec);
  const fs::path cut = truncated_copy(rec, 0.5);
  const fs::path out = dir_ / "cut.csv";
  const fs::path err = dir_ / "err.txt";
  const std::string cmd = std::string(WNS_EXPORT_BIN) + " '" + cut.string() + "' --out '" + out.string() + "' > '" +
                          (dir_ / "out.txt").string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 5);
  const std::string said = read_text(err);
  std::cout << said;  // what a user sees, in the test log
  EXPECT_NE(said.find("damaged"), std::string::npos) << said;
  EXPECT_NE(said.find(cut.string() + ": "), std::string::npos) << said;
  EXPECT_NE(said.find("byte"), std::string::npos) << said;
  EXPECT_NE(said.find("1 bad messages"), std::string::npos) << said;
  ASSERT_TRUE(fs::exists(out));
  EXPECT_GT(points_in(Format::kCsv, out), 0U);
  EXPECT_NE(read_text(dir_ / "out.txt").find(std::to_string(points_in(Format::kCsv, out)) + " points"),
            std::string::npos);
}

TEST_F(FromRecording, TheToolNamesAMissingOption) {
  const std::string cmd = std::string(WNS_EXPORT_BIN) + " --live > /dev/null 2> '" + (dir_ / "e.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(read_text(dir_ / "e.txt").find("--out"), std::string::npos);
  const std::string cmd2 = std::string(WNS_EXPORT_BIN) + " x.mcap --out y --format shp > /dev/null 2> '" +
                           (dir_ / "e2.txt").string() + "'";
  const int status2 = std::system(cmd2.c_str());
  ASSERT_TRUE(WIFEXITED(status2));
  EXPECT_NE(WEXITSTATUS(status2), 0);
  EXPECT_NE(read_text(dir_ / "e2.txt").find("--format"), std::string::npos) << read_text(dir_ / "e2.txt");
}

}  // namespace
}  // namespace wns::exports
