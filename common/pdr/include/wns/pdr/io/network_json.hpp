// Weights file of the step-length network:
// {"format": "wns-pdr-network/1",
//  "inputs": ["frequency_hz", "vertical_accel_std_mps2", "peak_to_peak_quarter_root"],
//  "input_mean": [3], "input_scale": [3], "w1": [[3] x hidden], "b1": [hidden],
//  "w2": [hidden], "b2": number}
#pragma once

#include "wns/pdr/neural_step_length.hpp"

#include <string>

namespace wns::pdr::io {

/// False with a message naming the key on a bad or missing file.
bool read_network_json(const std::string& path, NetworkWeights& weights, std::string& error);
std::string network_to_json(const NetworkWeights& weights);
bool write_network_json(const std::string& path, const NetworkWeights& weights, std::string& error);

}  // namespace wns::pdr::io
