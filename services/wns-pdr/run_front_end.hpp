// Runs a whole log through the front end, reporting bad lines and dropped
// samples on an error stream as "FILE:LINE: message".
#pragma once

#include "wns/pdr/front_end.hpp"
#include "wns/pdr/io/imu_readers.hpp"

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace wns::pdr_cli {

struct RunResult {
  std::vector<pdr::StepRecord> steps;
  std::size_t lines_rejected = 0;   ///< lines that did not parse
  std::size_t samples_dropped = 0;  ///< samples the validator rejected
  std::size_t gaps = 0;
  double duration_s = 0.0;  ///< first to last accepted sample
};

RunResult run_front_end(const std::string& path, const pdr::io::ImuLog& log, const pdr::FrontEndOptions& options,
                        const pdr::StepLengthModel& model, std::ostream& errors, std::size_t max_messages = 20);

}  // namespace wns::pdr_cli
