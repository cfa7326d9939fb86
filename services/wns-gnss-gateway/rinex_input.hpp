// RINEX observation and navigation files replayed as one receiver's GNSS
// epochs, with each satellite's state at transmission, clock and modelled
// atmosphere computed from the broadcast ephemeris (wns_gnss).
#pragma once

#include "wns/nav/types.hpp"
#include "wns/service/config.hpp"

#include <string>
#include <vector>

namespace wns::gnss_gateway {

void add_rinex_keys(service::Config& config);

struct RinexEpochs {
  std::vector<nav::GnssEpoch> epochs;
  int gps_week = 0;
  int file_errors = 0;      ///< lines or records the readers rejected (each logged)
  int unusable_epochs = 0;  ///< no satellite with an ephemeris above the mask
};

/// Throws service::ConfigError naming the key (files that cannot be read included).
RinexEpochs load_rinex(const service::Config& config);

}  // namespace wns::gnss_gateway
