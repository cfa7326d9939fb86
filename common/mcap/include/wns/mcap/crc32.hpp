// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32), the
// checksum MCAP uses for chunks, the data section and the summary.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wns::mcap {

/// Continues a CRC: crc32_update(crc32_update(0, a), b) == CRC of a then b.
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t size);

}  // namespace wns::mcap
