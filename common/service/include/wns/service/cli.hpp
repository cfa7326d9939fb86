// The command line every service shares: --help, --version, --config FILE,
// --set key=value, --log-level LEVEL, plus flags that stand for config keys.
#pragma once

#include "wns/service/config.hpp"

#include <map>
#include <string>

namespace wns::service {

struct CliSpec {
  std::string name;                              ///< e.g. "wns-fusion"
  std::string summary;                           ///< one paragraph for --help
  std::map<std::string, std::string> flag_keys;  ///< "--scenario" -> "sim.scenario"
};

/// Declares log.level and the dds.* keys.
void add_common_keys(Config& config);

/// Parses argv into config (file first, then flags in order). Returns -1 to
/// go on, or the exit status to leave with (help and version print and give
/// 0; a bad flag, file or value prints the reason and gives kExitUsage or kExitConfig).
int parse_command_line(int argc, char** argv, const CliSpec& spec, Config& config);

}  // namespace wns::service
