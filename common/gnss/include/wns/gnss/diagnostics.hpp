// Decoder diagnostics: every rejected record is reported with the file and
// line (or byte offset) where it was found; decoding goes on after it.
#pragma once

#include <string>
#include <vector>

namespace wns::gnss {

struct ParseError {
  std::string file;     ///< file name as given to the decoder
  long line = 0;        ///< 1-based line number (byte offset for binary streams)
  std::string message;  ///< what was wrong and what was dropped
};

/// "file:line: message"
std::string to_string(const ParseError& e);

}  // namespace wns::gnss
