// What wns-info prints about a recording: per channel the topic, type,
// message count and rate; the duration and compression of the file.
#pragma once

#include "wns/mcap/reader.hpp"

#include <ostream>
#include <string>

namespace wns::info {

/// Prints the summary of a fully checked scan.
void print_summary(std::ostream& out, const std::string& path, std::uint64_t file_bytes, const mcap::Reader& reader,
                   const mcap::ScanResult& scan);

/// One line: log time, publish time (ns), topic, sequence, size, the payload in hex.
void print_message(std::ostream& out, const mcap::Channel& channel, const mcap::MessageView& message);

}  // namespace wns::info
