#include "wns/mcap/compression.hpp"

#include "wns/mcap/records.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <memory>

namespace wns::mcap {

const char* compression_name(Compression c) {
  switch (c) {
    case Compression::kZstd: return "zstd";
    case Compression::kLz4: return "lz4";
    default: return "";
  }
}

bool parse_compression(const std::string& text, Compression& out) {
  if (text.empty() || text == "none") {
    out = Compression::kNone;
  } else if (text == "zstd") {
    out = Compression::kZstd;
  } else if (text == "lz4") {
    out = Compression::kLz4;
  } else {
    return false;
  }
  return true;
}

std::vector<std::uint8_t> compress(Compression c, const std::uint8_t* data, std::size_t size, int zstd_level) {
  std::vector<std::uint8_t> out;
  if (c == Compression::kZstd) {
    out.resize(ZSTD_compressBound(size));
    const std::size_t n = ZSTD_compress(out.data(), out.size(), data, size, zstd_level);
    if (ZSTD_isError(n))
      throw McapError(ErrorKind::kIo, std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
    out.resize(n);
  } else if (c == Compression::kLz4) {
    LZ4F_preferences_t prefs{};
    prefs.frameInfo.contentSize = size;
    out.resize(LZ4F_compressFrameBound(size, &prefs));
    const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), data, size, &prefs);
    if (LZ4F_isError(n))
      throw McapError(ErrorKind::kIo, std::string("lz4 compression failed: ") + LZ4F_getErrorName(n));
    out.resize(n);
  } else {
    out.assign(data, data + size);
  }
  return out;
}

namespace {

struct Lz4Context {
  LZ4F_dctx* ctx = nullptr;
  Lz4Context() { LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION); }
  ~Lz4Context() { LZ4F_freeDecompressionContext(ctx); }
  Lz4Context(const Lz4Context&) = delete;
  Lz4Context& operator=(const Lz4Context&) = delete;
};

}  // namespace

std::vector<std::uint8_t> decompress(const std::string& compression, const std::uint8_t* data, std::size_t size,
                                     std::uint64_t uncompressed_size, const std::string& where) {
  if (uncompressed_size > kMaxChunkUncompressedBytes) {
    throw McapError(ErrorKind::kBadLength, where + ": uncompressed size " + std::to_string(uncompressed_size) +
                                               " bytes is more than this reader accepts (" +
                                               std::to_string(kMaxChunkUncompressedBytes) + ")");
  }
  std::vector<std::uint8_t> out(static_cast<std::size_t>(uncompressed_size));
  if (compression.empty()) {
    if (size != uncompressed_size) {
      throw McapError(ErrorKind::kBadLength, where + ": uncompressed chunk holds " + std::to_string(size) +
                                                 " bytes of records but says " + std::to_string(uncompressed_size));
    }
    if (size > 0) out.assign(data, data + size);
  } else if (compression == "zstd") {
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
    if (ZSTD_isError(n)) {
      throw McapError(ErrorKind::kBadRecord, where + ": zstd data does not decompress: " + ZSTD_getErrorName(n));
    }
    if (n != uncompressed_size) {
      throw McapError(ErrorKind::kBadLength, where + ": zstd data decompresses to " + std::to_string(n) +
                                                 " bytes, the chunk says " + std::to_string(uncompressed_size));
    }
  } else if (compression == "lz4") {
    Lz4Context ctx;
    if (ctx.ctx == nullptr) throw McapError(ErrorKind::kIo, where + ": cannot create an lz4 context");
    std::size_t in_pos = 0;
    std::size_t out_pos = 0;
    while (true) {
      std::size_t out_n = out.size() - out_pos;
      std::size_t in_n = size - in_pos;
      const std::size_t hint = LZ4F_decompress(ctx.ctx, out.data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
      if (LZ4F_isError(hint)) {
        throw McapError(ErrorKind::kBadRecord, where + ": lz4 data does not decompress: " + LZ4F_getErrorName(hint));
      }
      in_pos += in_n;
      out_pos += out_n;
      if (hint == 0) break;  // frame complete
      if (in_n == 0 && out_n == 0) {
        throw McapError(ErrorKind::kBadLength, where + ": lz4 frame ends early or holds more than " +
                                                   std::to_string(uncompressed_size) + " bytes");
      }
    }
    if (out_pos != uncompressed_size || in_pos != size) {
      throw McapError(ErrorKind::kBadLength, where + ": lz4 frame decompresses to " + std::to_string(out_pos) +
                                                 " bytes, the chunk says " + std::to_string(uncompressed_size));
    }
  } else {
    throw McapError(ErrorKind::kUnsupported, where + ": unknown compression '" + compression + "'");
  }
  return out;
}

}  // namespace wns::mcap
