// One registry of a service's configuration keys: each key has a type, a
// default, a unit and a description; a JSON config file and command-line
// overrides (--set key=value) are checked against it at start-up, and a bad
// key or value stops start-up with a message naming it.
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace wns::service {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using ConfigValue = std::variant<bool, long long, double, std::string>;

class Config {
 public:
  /// Declares a key. check returns an error text for a bad value, or "".
  void add_bool(const std::string& key, bool fallback, const std::string& help);
  void add_int(const std::string& key, long long fallback, long long min, long long max, const std::string& unit,
               const std::string& help);
  void add_double(const std::string& key, double fallback, double min, double max, const std::string& unit,
                  const std::string& help);
  void add_string(const std::string& key, const std::string& fallback, const std::string& help,
                  std::function<std::string(const std::string&)> check = {});

  /// Reads a JSON object; nested objects give dotted keys ({"dds": {"domain_id": 3}} -> dds.domain_id).
  void load_file(const std::string& path);
  /// key=value from the command line; the value is parsed as the key's type.
  void set(const std::string& assignment, const std::string& where = "--set");

  bool get_bool(const std::string& key) const;
  long long get_int(const std::string& key) const;
  double get_double(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;
  bool is_set(const std::string& key) const;  ///< given in a file or on the command line

  /// Every key with its type, unit, default and description, for --help.
  std::string describe() const;

 private:
  struct Entry {
    ConfigValue value;
    ConfigValue fallback;
    double min = 0.0;
    double max = 0.0;
    std::string unit;
    std::string help;
    std::function<std::string(const std::string&)> check;
    bool set = false;
  };
  void assign(const std::string& key, const std::string& text, const std::string& where);
  const Entry& entry(const std::string& key) const;
  std::map<std::string, Entry> entries_;
};

}  // namespace wns::service
