// wns-fusion configuration: the keys, and the engine options they give.
#pragma once

#include "wns/fusion/engine.hpp"
#include "wns/service/config.hpp"

namespace wns::fusion_service {

void add_keys(service::Config& config);
/// Throws service::ConfigError naming the key.
fusion::EngineOptions engine_options(const service::Config& config);

}  // namespace wns::fusion_service
