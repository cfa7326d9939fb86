// wns-fusion configuration: the keys, and the engine options they give.
#pragma once

#include "wns/fusion/engine.hpp"
#include "wns/service/config.hpp"

namespace wns::fusion_service {

/// Fusion instances sharing the wearers (README, "Scale-out").
struct ShareOptions {
  std::string instance_id;  ///< empty: this instance runs every wearer alone
  double heartbeat_period_s = 0.2;
  double member_timeout_s = 1.0;  ///< an instance not heard for longer is gone and its wearers are taken over
  bool enabled() const { return !instance_id.empty(); }
};

void add_keys(service::Config& config);
/// Throws service::ConfigError naming the key.
ShareOptions share_options(const service::Config& config);
/// Throws service::ConfigError naming the key.
fusion::EngineOptions engine_options(const service::Config& config);

}  // namespace wns::fusion_service
