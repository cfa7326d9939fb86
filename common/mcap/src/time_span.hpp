// The [start, end] log time span of the messages a writer or a reader has
// counted, in a chunk or in a whole file (internal).
#pragma once

#include <algorithm>
#include <cstdint>

namespace wns::mcap::detail {

/// Widens [start_ns, end_ns] to cover [from_ns, to_ns]; when nothing is
/// counted yet (none_yet) the span becomes [from_ns, to_ns].
inline void widen_time_span(bool none_yet, std::uint64_t from_ns, std::uint64_t to_ns, std::uint64_t& start_ns,
                            std::uint64_t& end_ns) {
  if (none_yet) {
    start_ns = from_ns;
    end_ns = to_ns;
    return;
  }
  start_ns = std::min(start_ns, from_ns);
  end_ns = std::max(end_ns, to_ns);
}

}  // namespace wns::mcap::detail
