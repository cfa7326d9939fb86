// Writes valid MCAP files (each compression, a few chunks) as the fuzzer's seeds.
// usage: mcap_seed_files OUT_DIR
#include "sample_files.hpp"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mcap_seed_files OUT_DIR\n");
    return 2;
  }
  using wns::mcap::Compression;
  const std::string dir = argv[1];
  try {
    const auto messages = wns::mcap::test::sample_messages(12);
    wns::mcap::test::write_sample_file(dir + "/none.mcap", Compression::kNone, messages, 120);
    wns::mcap::test::write_sample_file(dir + "/zstd.mcap", Compression::kZstd, messages, 120);
    wns::mcap::test::write_sample_file(dir + "/lz4.mcap", Compression::kLz4, messages, 120);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcap_seed_files: %s\n", e.what());
    return 1;
  }
  return 0;
}
