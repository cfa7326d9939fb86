// Wearable devices over serial, UDP, TCP or a CSV file: their IMU frames
// go out as ImuBatch samples and through one WNS front end per device,
// whose steps go out as StepEvent samples.
#pragma once

#include "wns/service/config.hpp"

#include "wns/dds/shards.hpp"

#include <functional>

namespace wns::sensor_gateway {

void add_device_keys(service::Config& config);
/// Throws service::ConfigError naming the key.
void check_device_keys(const service::Config& config);

/// Runs until stop is called (from any thread) or the input ends; returns the exit status.
/// Each device's samples go to the writer of its shard.
int run_device_input(const service::Config& config, dds::WearerWriters& imu, dds::WearerWriters& steps,
                     std::function<void(std::function<void()>)> on_stop);

}  // namespace wns::sensor_gateway
