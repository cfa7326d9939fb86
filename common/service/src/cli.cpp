#include "wns/service/cli.hpp"

#include "wns/service/log.hpp"
#include "wns/service/shutdown.hpp"

#include <unistd.h>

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
}

int parse_command_line(int argc, char** argv, const CliSpec& spec, Config& config) {
  const auto usage = [&] {
    std::string flags;
    for (const auto& [flag, key] : spec.flag_keys) flags += "  " + flag + " VALUE   sets " + key + "\n";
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
  };
  try {
    // The file first, wherever --config stands, so that flags override it.
    for (int i = 1; i < argc; ++i) {
      if (std::string(argv[i]) == "--config") {
        if (i + 1 >= argc) throw ConfigError("--config needs a file");
        config.load_file(argv[i + 1]);
      }
    }
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--help" || flag == "-h") {
        std::cout << usage();
        return kExitOk;
      }
      if (flag == "--version") {
        std::cout << spec.name << " " << WNS_VERSION << "\n";
        return kExitOk;
      }
      if (i + 1 >= argc) {
        std::cerr << spec.name << ": " << flag << " needs a value (see --help)\n";
        return kExitUsage;
      }
      const std::string value = argv[++i];
      if (flag == "--config") continue;
      if (flag == "--set") {
        config.set(value, "--set");
      } else if (flag == "--log-level") {
        config.set("log.level=" + value, flag);
      } else if (auto it = spec.flag_keys.find(flag); it != spec.flag_keys.end()) {
        config.set(it->second + "=" + value, flag);
      } else {
        std::cerr << spec.name << ": unknown option " << flag << " (see --help)\n";
        return kExitUsage;
      }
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

}  // namespace wns::service
