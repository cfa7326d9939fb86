// Chunk compression: "" (none), "zstd" (libzstd) and "lz4" (the LZ4 frame
// format, liblz4), as the MCAP spec names them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wns::mcap {

enum class Compression { kNone, kZstd, kLz4 };

/// "", "zstd" or "lz4".
const char* compression_name(Compression c);
/// From "none"/"" , "zstd" or "lz4"; false for anything else.
bool parse_compression(const std::string& text, Compression& out);

/// Largest uncompressed chunk this library accepts when reading (a guard
/// against a corrupt size field asking for gigabytes).
constexpr std::uint64_t kMaxChunkUncompressedBytes = 256ULL << 20;

std::vector<std::uint8_t> compress(Compression c, const std::uint8_t* data, std::size_t size, int zstd_level);

/// Decompresses to exactly uncompressed_size bytes; throws McapError
/// (kUnsupported for an unknown name, kBadRecord when the data does not
/// decompress to that size). `where` names the chunk in the message.
std::vector<std::uint8_t> decompress(const std::string& compression, const std::uint8_t* data, std::size_t size,
                                     std::uint64_t uncompressed_size, const std::string& where);

}  // namespace wns::mcap
