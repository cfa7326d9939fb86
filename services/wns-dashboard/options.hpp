// wns-dashboard configuration: the keys, and the options they give.
#pragma once

#include "server.hpp"

#include "wns/service/config.hpp"

namespace wns::dashboard {

struct BridgeOptions {
  int leap_seconds = 18;        ///< GPS - UTC, s, for LocationFix timestamps
  double up_variance_m2 = 0.0;  ///< LocationFix up variance, m^2 (the filter holds the height)
  bool steps = true;            ///< bridge wns_step_event too
  bool gnss_epochs = true;      ///< bridge wns_gnss_epoch (summaries) too
  double exit_after_s = 0.0;    ///< stop after this long, s (0: on SIGINT/SIGTERM only)
};

void add_keys(service::Config& config);
ServerOptions server_options(const service::Config& config);
BridgeOptions bridge_options(const service::Config& config);

}  // namespace wns::dashboard
