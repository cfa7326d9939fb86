// The receiver files wns-gnss reads, decoded with their counters printed.
#pragma once

#include <wns/gnss/diagnostics.hpp>
#include <wns/gnss/rinex_nav.hpp>
#include <wns/gnss/rinex_obs.hpp>

#include <string>
#include <vector>

namespace wns::gnss_cli {

/// Prints up to 20 decoding errors to stderr, then how many more there were.
void report_errors(const std::vector<gnss::ParseError>& errors);

/// A UBX log: observation epochs and the ephemerides decoded from it.
bool load_ubx(const std::string& path, gnss::ObsFile& obs, gnss::NavFile& nav);

/// An Android GnssLogger log with its RINEX navigation file.
bool load_android(const std::string& log_path, const std::string& nav_path, gnss::ObsFile& obs, gnss::NavFile& nav);

/// A RINEX navigation file.
bool load_rinex_nav(const std::string& path, gnss::NavFile& nav);

}  // namespace wns::gnss_cli
