#include "wns/service/config.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace wns::service {

namespace {
std::string type_name(const ConfigValue& v) {
  switch (v.index()) {
    case 0: return "bool";
    case 1: return "integer";
    case 2: return "number";
    default: return "string";
  }
}
std::string show(const ConfigValue& v) {
  std::ostringstream os;
  if (const bool* b = std::get_if<bool>(&v)) os << (*b ? "true" : "false");
  else if (const long long* i = std::get_if<long long>(&v)) os << *i;
  else if (const double* d = std::get_if<double>(&v)) os << *d;
  else os << '"' << std::get<std::string>(v) << '"';
  return os.str();
}
}  // namespace

void Config::add_bool(const std::string& key, bool fallback, const std::string& help) {
  entries_[key] = Entry{fallback, fallback, 0, 0, "", help, {}, false};
}
void Config::add_int(const std::string& key, long long fallback, long long min, long long max, const std::string& unit,
                     const std::string& help) {
  entries_[key] = Entry{fallback, fallback, static_cast<double>(min), static_cast<double>(max), unit, help, {}, false};
}
void Config::add_double(const std::string& key, double fallback, double min, double max, const std::string& unit,
                        const std::string& help) {
  entries_[key] = Entry{fallback, fallback, min, max, unit, help, {}, false};
}
void Config::add_string(const std::string& key, const std::string& fallback, const std::string& help,
                        std::function<std::string(const std::string&)> check) {
  entries_[key] = Entry{fallback, fallback, 0, 0, "", help, std::move(check), false};
}

void Config::assign(const std::string& key, const std::string& text, const std::string& where) {
  auto it = entries_.find(key);
  if (it == entries_.end()) throw ConfigError(where + ": unknown configuration key '" + key + "'");
  Entry& e = it->second;
  const std::string bad = where + ": configuration key '" + key + "' ";
  try {
    std::size_t used = 0;
    switch (e.value.index()) {
      case 0:
        if (text == "true" || text == "1") e.value = true;
        else if (text == "false" || text == "0") e.value = false;
        else throw ConfigError(bad + "must be true or false, got '" + text + "'");
        break;
      case 1: {
        const long long v = std::stoll(text, &used);
        if (used != text.size()) throw std::invalid_argument(text);
        if (v < e.min || v > e.max) {
          throw ConfigError(bad + "must lie in [" + show(static_cast<long long>(e.min)) + ", " +
                            show(static_cast<long long>(e.max)) + "], got " + text);
        }
        e.value = v;
        break;
      }
      case 2: {
        const double v = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(text);
        if (v < e.min || v > e.max) {
          throw ConfigError(bad + "must lie in [" + show(e.min) + ", " + show(e.max) + "] " + e.unit + ", got " + text);
        }
        e.value = v;
        break;
      }
      default:
        if (e.check) {
          const std::string problem = e.check(text);
          if (!problem.empty()) throw ConfigError(bad + problem);
        }
        e.value = text;
    }
  } catch (const std::invalid_argument&) {
    throw ConfigError(bad + "must be " + type_name(e.value) + ", got '" + text + "'");
  } catch (const std::out_of_range&) {
    throw ConfigError(bad + "is out of range: '" + text + "'");
  }
  e.set = true;
}

void Config::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open configuration file " + path);
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) throw ConfigError(path + ": must hold a JSON object");
  std::function<void(const nlohmann::json&, const std::string&)> walk = [&](const nlohmann::json& j,
                                                                            const std::string& prefix) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
      if (it->is_object()) {
        walk(*it, key);
      } else if (it->is_string()) {
        assign(key, it->get<std::string>(), path);
      } else if (it->is_boolean() || it->is_number()) {
        assign(key, it->dump(), path);
      } else {
        throw ConfigError(path + ": configuration key '" + key + "' has an unsupported JSON type");
      }
    }
  };
  walk(root, "");
}

void Config::set(const std::string& assignment, const std::string& where) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError(where + ": expected key=value, got '" + assignment + "'");
  assign(assignment.substr(0, eq), assignment.substr(eq + 1), where);
}

const Config::Entry& Config::entry(const std::string& key) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) throw ConfigError("configuration key '" + key + "' is not declared");
  return it->second;
}

bool Config::get_bool(const std::string& key) const { return std::get<bool>(entry(key).value); }
long long Config::get_int(const std::string& key) const { return std::get<long long>(entry(key).value); }
double Config::get_double(const std::string& key) const { return std::get<double>(entry(key).value); }
const std::string& Config::get_string(const std::string& key) const { return std::get<std::string>(entry(key).value); }
bool Config::is_set(const std::string& key) const { return entry(key).set; }

std::string Config::describe() const {
  std::ostringstream os;
  for (const auto& [key, e] : entries_) {
    os << "  " << key << " (" << type_name(e.fallback);
    if (!e.unit.empty()) os << ", " << e.unit;
    os << ", default " << show(e.fallback) << ")\n      " << e.help << "\n";
  }
  return os.str();
}

}  // namespace wns::service
