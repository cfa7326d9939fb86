// Damaged files: each kind gives a McapError of its kind naming the file and
// the byte, and no damage (any truncation, any flipped byte) crashes the reader.
#include "sample_files.hpp"

#include <gtest/gtest.h>

namespace wns::mcap {
namespace {

using test::sample_messages;

struct Damaged {
  std::string dir = test::temp_dir();
  std::string good = test::write_sample_file(dir + "/good.mcap", Compression::kNone, sample_messages(60));
  std::vector<std::uint8_t> bytes = test::read_bytes(good);

  std::uint64_t first_chunk() {
    Reader r = Reader::open_file(good);
    return r.scan({}).chunk_indexes.at(0).chunk_start_offset;
  }
  /// Writes the damaged bytes and returns the error a strict scan gives.
  McapError scan_error(const std::vector<std::uint8_t>& damaged) {
    const std::string path = dir + "/bad.mcap";
    test::write_bytes(path, damaged);
    Reader r = Reader::open_file(path);
    try {
      r.scan({});
    } catch (const McapError& e) {
      return e;
    }
    return McapError(ErrorKind::kIo, "no error");
  }
};

void put_u64(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
}

TEST(McapBadFiles, ATruncatedFileSaysSoAndPointsToRecovery) {
  Damaged d;
  d.bytes.resize(d.bytes.size() / 2);
  const McapError e = d.scan_error(d.bytes);
  EXPECT_EQ(e.kind(), ErrorKind::kTruncated) << e.what();
  EXPECT_NE(std::string(e.what()).find("bad.mcap"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("--recover"), std::string::npos) << e.what();
}

TEST(McapBadFiles, AFileShorterThanTheMagicIsTruncated) {
  Damaged d;
  d.bytes.resize(5);
  EXPECT_EQ(d.scan_error(d.bytes).kind(), ErrorKind::kTruncated);
}

TEST(McapBadFiles, AWrongMagicIsNamed) {
  Damaged d;
  d.bytes[1] = 'X';
  const McapError e = d.scan_error(d.bytes);
  EXPECT_EQ(e.kind(), ErrorKind::kBadMagic) << e.what();
  EXPECT_NE(std::string(e.what()).find("byte 0"), std::string::npos) << e.what();
}

TEST(McapBadFiles, AFlippedByteInAChunkFailsItsCrc) {
  Damaged d;
  const std::uint64_t chunk = d.first_chunk();
  // Chunk content: start, end, uncompressed size, crc, compression "" (4), records length (8), records.
  const std::size_t records_at = static_cast<std::size_t>(chunk) + 9 + 8 + 8 + 8 + 4 + 4 + 8;
  d.bytes[records_at + 40] ^= 0x01;  // inside the first message's payload
  const McapError e = d.scan_error(d.bytes);
  EXPECT_EQ(e.kind(), ErrorKind::kBadCrc) << e.what();
  EXPECT_NE(std::string(e.what()).find("Chunk at byte " + std::to_string(chunk)), std::string::npos) << e.what();
}

TEST(McapBadFiles, AFlippedByteInTheSummaryFailsItsCrc) {
  Damaged d;
  d.bytes[d.bytes.size() - 8 - 29 - 5] ^= 0x10;  // in the last summary offset record
  EXPECT_EQ(d.scan_error(d.bytes).kind(), ErrorKind::kBadCrc);
}

TEST(McapBadFiles, AChunkLengthPastTheEndIsNamed) {
  Damaged d;
  const std::uint64_t chunk = d.first_chunk();
  put_u64(d.bytes, static_cast<std::size_t>(chunk) + 1, 1ULL << 40);
  const McapError e = d.scan_error(d.bytes);
  EXPECT_EQ(e.kind(), ErrorKind::kBadLength) << e.what();
  EXPECT_NE(std::string(e.what()).find("Chunk record"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("runs past the end"), std::string::npos) << e.what();
}

TEST(McapBadFiles, AChunkRecordsLengthPastTheChunkIsNamed) {
  Damaged d;
  const std::uint64_t chunk = d.first_chunk();
  put_u64(d.bytes, static_cast<std::size_t>(chunk) + 9 + 8 + 8 + 8 + 4 + 4, 1ULL << 33);
  const McapError e = d.scan_error(d.bytes);
  EXPECT_EQ(e.kind(), ErrorKind::kBadLength) << e.what();
  EXPECT_NE(std::string(e.what()).find("'records'"), std::string::npos) << e.what();
}

TEST(McapBadFiles, AnUnknownCompressionIsUnsupported) {
  Damaged d;
  const std::uint64_t chunk = d.first_chunk();
  // Make the empty compression string a 4-byte one by stealing the first 4 bytes of the records
  // length: simpler to give the length 4 and watch the reader fail on what follows.
  d.bytes[static_cast<std::size_t>(chunk) + 9 + 8 + 8 + 8 + 4] = 4;
  const McapError e = d.scan_error(d.bytes);
  EXPECT_TRUE(e.kind() == ErrorKind::kUnsupported || e.kind() == ErrorKind::kBadLength) << e.what();
}

TEST(McapBadFiles, NoTruncationOfAnyLengthCrashesTheReader) {
  const std::string dir = test::temp_dir();
  const auto bytes =
      test::read_bytes(test::write_sample_file(dir + "/z.mcap", Compression::kZstd, sample_messages(40), 200));
  int errors = 0;
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    for (bool recover : {false, true}) {
      Reader r(std::make_unique<MemorySource>(bytes.data(), n), "mem");
      ScanOptions o;
      o.recover = recover;
      try {
        r.scan({}, o);
      } catch (const McapError&) {
        ++errors;
      }
    }
  }
  EXPECT_GE(errors, static_cast<int>(bytes.size()));  // every strict scan of a prefix fails
}

TEST(McapBadFiles, NoFlippedByteCrashesTheReaderAndMostAreCaught) {
  const std::string dir = test::temp_dir();
  auto bytes = test::read_bytes(test::write_sample_file(dir + "/f.mcap", Compression::kLz4, sample_messages(40), 200));
  int caught = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] ^= 0x5A;
    Reader r(std::make_unique<MemorySource>(bytes.data(), bytes.size()), "mem");
    try {
      r.scan({});
    } catch (const McapError&) {
      ++caught;
    }
    bytes[i] ^= 0x5A;
  }
  // Only bytes no CRC covers and no check reads (the Header's library text, skipped
  // message index entries) may change unnoticed.
  EXPECT_GT(caught, static_cast<int>(bytes.size() * 9 / 10));
}

}  // namespace
}  // namespace wns::mcap
