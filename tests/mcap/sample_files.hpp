// Small MCAP files for the tests: a known set of messages on two channels,
// written through wns::mcap::Writer into a fresh temporary directory.
#pragma once

#include "wns/mcap/reader.hpp"
#include "wns/mcap/writer.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace wns::mcap::test {

struct SampleMessage {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

/// A fresh directory, removed with its files when the test program ends.
inline std::string temp_dir() {
  struct Dirs {
    std::vector<std::string> paths;
    ~Dirs() {
      std::error_code ignored;
      for (const std::string& p : paths) std::filesystem::remove_all(p, ignored);
    }
  };
  static Dirs dirs;
  char pattern[] = "/tmp/wns-mcap-test.XXXXXX";
  const char* dir = mkdtemp(pattern);
  if (dir == nullptr) throw std::runtime_error("cannot create a temporary directory");
  dirs.paths.emplace_back(dir);
  return dir;
}

/// n messages alternating between channel 0 ("a") and 1 ("b"), payload sizes 0..40 bytes.
inline std::vector<SampleMessage> sample_messages(int n) {
  std::vector<SampleMessage> out;
  for (int i = 0; i < n; ++i) {
    SampleMessage m;
    m.channel = static_cast<std::uint16_t>(i % 2);
    m.sequence = static_cast<std::uint32_t>(i);
    m.log_time_ns = 1'000'000'000ULL + static_cast<std::uint64_t>(i) * 10'000'000ULL;
    m.publish_time_ns = m.log_time_ns - 1000;
    for (int k = 0; k < i % 41; ++k) m.data.push_back(static_cast<std::uint8_t>(i * 7 + k));
    out.push_back(m);
  }
  return out;
}

inline void write_sample(Writer& w, const std::vector<SampleMessage>& messages) {
  const std::uint16_t s = w.add_schema("test::A", "omgidl", "module test { struct A { long x; }; };");
  w.add_channel(s, "a", "cdr", {{"qos_profile", "imu_reader"}});
  w.add_channel(0, "b", "cdr");
  for (const SampleMessage& m : messages) {
    w.write(m.channel, m.sequence, m.log_time_ns, m.publish_time_ns, m.data.data(), m.data.size());
  }
}

inline std::string write_sample_file(const std::string& path, Compression c, const std::vector<SampleMessage>& messages,
                                     std::size_t chunk_size_bytes = 256) {
  WriterOptions o;
  o.compression = c;
  o.chunk_size_bytes = chunk_size_bytes;
  Writer w(path, o);
  write_sample(w, messages);
  w.close();
  return path;
}

inline std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

/// Every message of a file, in file order.
inline std::vector<SampleMessage> read_all(Reader& r, ScanResult* result = nullptr, const ScanOptions& o = {}) {
  std::vector<SampleMessage> out;
  ScanResult s = r.scan(
      [&out](const Channel& ch, const MessageView& m) {
        out.push_back(
            {ch.id, m.sequence, m.log_time_ns, m.publish_time_ns, std::vector<std::uint8_t>(m.data, m.data + m.size)});
      },
      o);
  if (result != nullptr) *result = s;
  return out;
}

inline bool same(const SampleMessage& a, const SampleMessage& b) {
  return a.channel == b.channel && a.sequence == b.sequence && a.log_time_ns == b.log_time_ns &&
         a.publish_time_ns == b.publish_time_ns && a.data == b.data;
}

}  // namespace wns::mcap::test
