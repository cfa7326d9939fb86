// Salvages a damaged or unclosed MCAP file (a killed recorder's ".part"
// file): every message of every complete, valid chunk before the first
// damage is rewritten, with its schemas and channels, into a new valid file.
#pragma once

#include "wns/mcap/writer.hpp"

#include <string>

namespace wns::mcap {

struct RecoverReport {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  bool was_complete = false;  ///< the input had no damage at all
  std::string problem;        ///< where reading stopped, "" when complete
};

/// Throws McapError when the input cannot be read at all (no magic) or the output cannot be written.
RecoverReport recover(const std::string& in_path, const std::string& out_path, const WriterOptions& options);

}  // namespace wns::mcap
