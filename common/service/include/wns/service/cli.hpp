// The command line every service and tool shares: --help, --version,
// --config FILE, --set key=value, --log-level LEVEL, plus flags that stand
// for config keys. A flag takes one value, several values (one key each), no
// value (a switch that sets a bool key), or may be repeated (its values
// joined into one list key); whatever it sets is checked as the key's type.
#pragma once

#include "wns/service/config.hpp"

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace wns::service {

/// A flag with several values: argv's next keys.size() words set keys in
/// order, or the one word `word` sets the bool key word_key (--truth header).
struct MultiValueFlag {
  std::vector<std::string> keys;
  std::string word;
  std::string word_key;
};

struct CliSpec {
  CliSpec() = default;
  /// A tool whose flags each take one value.
  CliSpec(std::string name_, std::string summary_, std::map<std::string, std::string> flag_keys_)
      : name(std::move(name_)), summary(std::move(summary_)), flag_keys(std::move(flag_keys_)) {}

  std::string name;                                         ///< e.g. "wns-fusion"
  std::string summary;                                      ///< one paragraph for --help
  std::map<std::string, std::string> flag_keys;             ///< "--scenario" -> "sim.scenario"
  std::map<std::string, MultiValueFlag> multi_value_flags;  ///< "--rinex" -> {gnss.obs, gnss.nav}
  std::map<std::string, std::string> switch_flags;          ///< "--raw-imu" -> "sim.raw_imu" (a bool key, set true)
  /// "--walk" -> "train.walks": each occurrence appends its value to the string
  /// key, the values separated by list_separator.
  std::map<std::string, std::string> repeated_flags;
  char list_separator = ';';
  /// Words that are not flags go to this string key (the values joined by
  /// list_separator when there are several); empty: a word is an error.
  std::string positional_key;
  /// At most this many such words (0: any number). With 1 the word sets the
  /// key as its flag would (wns-info FILE is wns-info --input FILE).
  std::size_t positional_most = 0;
};

/// Declares log.level and the dds.* keys.
void add_common_keys(Config& config);

/// Parses argv into config (file first, then flags in order). Returns -1 to
/// go on, or the exit status to leave with (help and version print and give
/// 0; a bad flag, file or value prints the reason and gives kExitUsage or kExitConfig).
int parse_command_line(int argc, char** argv, const CliSpec& spec, Config& config);

/// The same, then the tool's check of its keys together (required flags and
/// combinations): a non-empty reason is printed as "NAME: REASON (see
/// --help)" and gives kExitUsage.
int parse_command_line(int argc, char** argv, const CliSpec& spec, Config& config,
                       const std::function<std::string(const Config&)>& check_together);

/// The list a repeated flag or the positional words left in a string key.
std::vector<std::string> split_list(const std::string& joined, char separator = ';');

}  // namespace wns::service
