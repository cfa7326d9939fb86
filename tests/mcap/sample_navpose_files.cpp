// Writes the MCAP files the independent reader check opens: NavPose
// messages with known values through the recorder's file side, with each
// compression, a rotated set, and a killed recorder's unclosed file.
// usage: sample_navpose_files OUT_DIR
#include "recorder.hpp"

#include "wnsPubSubTypes.h"

#include <cstdio>
#include <cstring>
#include <filesystem>

namespace {

std::vector<std::uint8_t> navpose_bytes(int i) {
  wns::msg::NavPose p;
  p.device_id("wearer-7");
  p.gps_week(2200);
  p.t_s(100.5 + i);
  p.step_index(static_cast<unsigned long long>(i + 1));
  p.latitude_deg(36.5 + 1e-6 * i);
  p.longitude_deg(127.25);
  p.height_m(52.0);
  p.heading_rad(0.25);
  p.position_covariance_m2({4.0, 0.5, 0.5, 9.0});
  p.satellites_used(5);
  p.mode(wns::msg::NAV_TIGHTLY_COUPLED);
  wns::msg::NavPosePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  type.serialize(&p, &payload);
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

void write_set(const std::string& output, wns::mcap::Compression c, std::uint64_t split_size_bytes, int n, bool close) {
  wns::record::RecordOptions o;
  o.output = output;
  o.writer.compression = c;
  o.writer.chunk_size_bytes = 2000;
  o.writer.profile = "wns-gps";
  o.split_size_bytes = split_size_bytes;
  const auto* pose = wns::dds::find_topic("wns_nav_pose");
  wns::record::RecordingFiles files(o, {pose});
  for (int i = 0; i < n; ++i) {
    const std::uint64_t t_ns = 1'700'000'000'000'000'000ULL + static_cast<std::uint64_t>(i) * 500'000'000ULL;
    files.write(0, t_ns, t_ns - 1000, navpose_bytes(i));
  }
  if (close) {
    files.close();
  } else {
    files.flush();  // then "killed": copy what is on disk
    std::filesystem::copy_file(output + ".part", output + ".killed.part",
                               std::filesystem::copy_options::overwrite_existing);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: sample_navpose_files OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    write_set(dir + "/pose_none.mcap", wns::mcap::Compression::kNone, 0, 50, true);
    write_set(dir + "/pose_zstd.mcap", wns::mcap::Compression::kZstd, 0, 50, true);
    write_set(dir + "/pose_lz4.mcap", wns::mcap::Compression::kLz4, 0, 50, true);
    write_set(dir + "/pose_rotated.mcap", wns::mcap::Compression::kZstd, 12000, 200, true);
    write_set(dir + "/pose_killed.mcap", wns::mcap::Compression::kZstd, 0, 60, false);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sample_navpose_files: %s\n", e.what());
    return 1;
  }
  return 0;
}
