#include "wns/service/cli.hpp"

#include "wns/service/log.hpp"
#include "wns/service/shutdown.hpp"

#include <unistd.h>

#include <algorithm>
#include <climits>
#include <iostream>

#ifndef WNS_VERSION
#define WNS_VERSION "0.0.0"
#endif
#ifndef WNS_DEFAULT_DDS_PROFILES
#define WNS_DEFAULT_DDS_PROFILES ""
#endif

namespace wns::service {

namespace {

// The profile files of an installed copy (PREFIX/bin/wns-x beside
// PREFIX/share/wns-gps/dds/), else those of the source tree it was built from.
std::string default_dds_profiles() {
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    const std::string path(exe, static_cast<std::size_t>(n));
    const std::size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash);
    if (dir.size() > 4 && dir.compare(dir.size() - 4, 4, "/bin") == 0) {
      const std::string share = dir.substr(0, dir.size() - 4) + "/share/wns-gps/dds/";
      if (access((share + "wns-qos.xml").c_str(), R_OK) == 0 && access((share + "loopback.xml").c_str(), R_OK) == 0) {
        return share + "wns-qos.xml," + share + "loopback.xml";
      }
    }
  }
  return WNS_DEFAULT_DDS_PROFILES;
}

}  // namespace

void add_common_keys(Config& config) {
  config.add_string("log.level", "info", "error, warn, info or debug", [](const std::string& v) {
    LogLevel l;
    return parse_log_level(v, l) ? std::string() : "must be error, warn, info or debug";
  });
  config.add_int("dds.domain_id", 0, 0, 232, "", "DDS domain");
  config.add_string("dds.profiles", default_dds_profiles(),
                    "comma-separated Fast DDS XML files: the QoS profiles and the participant profile "
                    "(empty: FASTRTPS_DEFAULT_PROFILES_FILE)");
  config.add_string("dds.participant_profile", "loopback",
                    "participant profile to create the participant from (loopback keeps all traffic on this machine)");
  config.add_int("dds.shards", 32, 0, 1024, "",
                 "wearer shards: the IMU, step and epoch writers publish each wearer into the DDS partition of its "
                 "shard (wns.shard.K), and fusion instances sharing the wearers subscribe to the shards they own; "
                 "the same on every gateway and fusion instance; 0: the default partition only");
}

namespace {

std::string usage_of(const CliSpec& spec, const Config& config) {
  std::string flags;
  for (const auto& [flag, key] : spec.flag_keys) flags += "  " + flag + " VALUE   sets " + key + "\n";
  for (const auto& [flag, m] : spec.multi_value_flags) {
    std::string values;
    std::string keys;
    for (const std::string& k : m.keys) {
      values += " VALUE";
      keys += (keys.empty() ? "" : ", ") + k;
    }
    flags += "  " + flag + values + "   sets " + keys + "\n";
    if (!m.word.empty()) flags += "  " + flag + " " + m.word + "   sets " + m.word_key + "\n";
  }
  for (const auto& [flag, key] : spec.switch_flags) flags += "  " + flag + "   sets " + key + " true\n";
  for (const auto& [flag, key] : spec.repeated_flags)
    flags += "  " + flag + " VALUE   (repeatable) adds to " + key + "\n";
  if (spec.positional_most == 1) {
    flags += "  ARG   (a word without a flag) sets " + spec.positional_key + "\n";
  } else if (!spec.positional_key.empty()) {
    flags += "  ARG ...   (words without a flag) add to " + spec.positional_key + "\n";
  }
  return "usage: " + spec.name + " [--config FILE] [--set KEY=VALUE]... [--log-level LEVEL] [flags]\n\n" +
         spec.summary + "\n\nflags:\n" + flags +
         "  --config FILE   JSON configuration (nested objects give dotted keys)\n"
         "  --set KEY=VALUE override one key (after the file)\n"
         "  --log-level L   error, warn, info or debug\n"
         "  --help, --version\n\n"
         "configuration keys:\n" +
         config.describe() +
         "\nexit status: 0 done, 1 runtime error, 2 bad command line, 3 bad configuration, "
         "4 DDS set-up failed, 5 input cannot be opened\n";
}

/// Appends one value to a list key.
void append(Config& config, const std::string& key, const std::string& value, char separator,
            const std::string& where) {
  const std::string& now = config.get_string(key);
  config.set(key + "=" + (config.is_set(key) && !now.empty() ? now + separator : std::string()) + value, where);
}

/// The flag at argv[i] with its values; i moves past them. Returns -1 to go
/// on or an exit status (a bad flag or a missing value, with its message printed).
int take_flag(int argc, char** argv, int& i, const CliSpec& spec, Config& config, std::size_t& words) {
  const std::string flag = argv[i];
  const auto missing = [&](std::size_t n) {
    std::cerr << spec.name << ": " << flag << " needs " << n << " value(s) (see --help)\n";
    return kExitUsage;
  };
  if (auto it = spec.switch_flags.find(flag); it != spec.switch_flags.end()) {
    config.set(it->second + "=true", flag);
    return -1;
  }
  if (auto it = spec.multi_value_flags.find(flag); it != spec.multi_value_flags.end()) {
    const MultiValueFlag& m = it->second;
    if (!m.word.empty() && i + 1 < argc && argv[i + 1] == m.word) {
      config.set(m.word_key + "=true", flag);
      ++i;
      return -1;
    }
    if (i + static_cast<int>(m.keys.size()) >= argc) return missing(m.keys.size());
    for (const std::string& key : m.keys) config.set(key + "=" + argv[++i], flag);
    return -1;
  }
  if (flag.rfind("--", 0) != 0) {
    if (spec.positional_key.empty()) {
      std::cerr << spec.name << ": unexpected argument " << flag << " (see --help)\n";
      return kExitUsage;
    }
    if (spec.positional_most != 0 && ++words > spec.positional_most) {
      std::cerr << spec.name << ": unexpected argument " << flag << ", " << spec.positional_most
                << " at the most (see --help)\n";
      return kExitUsage;
    }
    if (spec.positional_most == 1) {
      config.set(spec.positional_key + "=" + flag, "argument");
    } else {
      append(config, spec.positional_key, flag, spec.list_separator, "argument");
    }
    return -1;
  }
  if (i + 1 >= argc) return missing(1);
  const std::string value = argv[++i];
  if (flag == "--config") return -1;
  if (flag == "--set") {
    config.set(value, "--set");
  } else if (flag == "--log-level") {
    config.set("log.level=" + value, flag);
  } else if (auto f = spec.flag_keys.find(flag); f != spec.flag_keys.end()) {
    config.set(f->second + "=" + value, flag);
  } else if (auto r = spec.repeated_flags.find(flag); r != spec.repeated_flags.end()) {
    append(config, r->second, value, spec.list_separator, flag);
  } else {
    std::cerr << spec.name << ": unknown option " << flag << " (see --help)\n";
    return kExitUsage;
  }
  return -1;
}

}  // namespace

int parse_command_line(int argc, char** argv, const CliSpec& spec, Config& config) {
  try {
    // The file first, wherever --config stands, so that flags override it.
    for (int i = 1; i < argc; ++i) {
      if (std::string(argv[i]) == "--config") {
        if (i + 1 >= argc) throw ConfigError("--config needs a file");
        config.load_file(argv[i + 1]);
      }
    }
    std::size_t words = 0;  // bare words so far
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--help" || flag == "-h") {
        std::cout << usage_of(spec, config);
        return kExitOk;
      }
      if (flag == "--version") {
        std::cout << spec.name << " " << WNS_VERSION << "\n";
        return kExitOk;
      }
      if (const int status = take_flag(argc, argv, i, spec, config, words); status >= 0) return status;
    }
  } catch (const ConfigError& e) {
    std::cerr << spec.name << ": " << e.what() << "\n";
    return kExitConfig;
  }
  install_crash_handler();
  LogLevel level = LogLevel::kInfo;
  parse_log_level(config.get_string("log.level"), level);
  set_log_level(level);
  set_log_name(spec.name);
  return -1;
}

int parse_command_line(int argc, char** argv, const CliSpec& spec, Config& config,
                       const std::function<std::string(const Config&)>& check_together) {
  const int status = parse_command_line(argc, argv, spec, config);
  if (status >= 0) return status;
  if (const std::string reason = check_together(config); !reason.empty()) {
    std::cerr << spec.name << ": " << reason << " (see --help)\n";
    return kExitUsage;
  }
  return -1;
}

std::vector<std::string> split_list(const std::string& joined, char separator) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < joined.size()) {
    const std::size_t end = std::min(joined.find(separator, begin), joined.size());
    if (end > begin) out.push_back(joined.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

}  // namespace wns::service
