// Opening a decoder's input file by path (internal): the read_* functions of
// the file formats are their parse_* functions on the opened stream.
#pragma once

#include "wns/gnss/diagnostics.hpp"

#include <fstream>
#include <ios>
#include <string>

namespace wns::gnss {

/// parse(stream) on the file at path; when it cannot be opened, a File whose
/// one error is "cannot open file" at line 0.
template <typename File, typename Parse>
File parse_opened_file(const std::string& path, Parse&& parse, std::ios::openmode mode = std::ios::in) {
  std::ifstream in(path, mode);
  if (!in) {
    File out;
    out.errors.push_back(ParseError{path, 0, "cannot open file"});
    return out;
  }
  return parse(in);
}

}  // namespace wns::gnss
