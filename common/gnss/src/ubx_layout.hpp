// The layout of a UBX message made of a fixed header and a number of
// repeated blocks, the number a byte of the header (internal): RXM-RAWX,
// RXM-SFRBX.
#pragma once

#include "wns/gnss/ubx.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace wns::gnss {

struct UbxBlockLayout {
  std::uint8_t msg_class;
  std::uint8_t msg_id;
  const char* name;          ///< "RXM-RAWX"
  std::size_t header_bytes;  ///< the fixed part
  std::size_t count_at;      ///< the header byte that counts the blocks
  std::size_t block_bytes;
  const char* blocks;  ///< what the blocks are, for the error ("measurements")
};

/// The number of blocks of f; nullopt with error when f is not the message
/// of layout, is shorter than its header or does not hold exactly its blocks.
std::optional<std::size_t> ubx_block_count(const UbxFrame& f, const UbxBlockLayout& layout, std::string& error);

}  // namespace wns::gnss
