#include "wns/sim/scenario.hpp"
#include "wns/nav/time_constants.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace wns::sim {

namespace {

using nlohmann::json;

// A JSON object whose keys are checked against the ones read from it.
class Fields {
 public:
  Fields(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) fail(path_, "must be an object");
  }

  static void fail(const std::string& field, const std::string& what) {
    throw ScenarioError("scenario field '" + field + "' " + what);
  }

  std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const json& get(const std::string& key) {
    seen_.insert(key);
    auto it = j_.find(key);
    if (it == j_.end()) fail(name(key), "is missing");
    return *it;
  }
  bool has(const std::string& key) const { return j_.contains(key); }

  double number(const std::string& key) {
    const json& v = get(key);
    if (!v.is_number()) fail(name(key), "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(name(key), "must be finite");
    return x;
  }
  double number_or(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }
  double non_negative(const std::string& key) {
    const double x = number(key);
    if (x < 0.0) fail(name(key), "must be >= 0 (got " + std::to_string(x) + ")");
    return x;
  }
  double positive(const std::string& key) {
    const double x = number(key);
    if (!(x > 0.0)) fail(name(key), "must be > 0 (got " + std::to_string(x) + ")");
    return x;
  }
  long long integer(const std::string& key) {
    const json& v = get(key);
    if (!v.is_number_integer()) fail(name(key), "must be an integer");
    return v.get<long long>();
  }
  int positive_int(const std::string& key) {
    const long long x = integer(key);
    if (x < 1 || x > 100000000) fail(name(key), "must be a positive integer (got " + std::to_string(x) + ")");
    return static_cast<int>(x);
  }
  std::string text(const std::string& key) {
    const json& v = get(key);
    if (!v.is_string()) fail(name(key), "must be a string");
    return v.get<std::string>();
  }
  const json& array(const std::string& key) {
    const json& v = get(key);
    if (!v.is_array()) fail(name(key), "must be an array");
    return v;
  }
  Fields object(const std::string& key) { return Fields(get(key), name(key)); }

  /// Every key not read is an error, except "x-" extensions where allowed.
  void finish(bool allow_extensions = false) const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (seen_.count(it.key()) != 0) continue;
      if (allow_extensions && it.key().rfind("x-", 0) == 0) continue;
      fail(name(it.key()), "is not a field of wns-scenario/1");
    }
  }

 private:
  const json& j_;
  std::string path_;
  std::set<std::string> seen_;
};

}  // namespace

int Scenario::total_steps() const {
  int n = 0;
  for (const Leg& leg : legs) n += leg.steps;
  return n;
}

namespace {

void parse_monte_carlo(Fields& top, Scenario& s) {
  Fields mc = top.object("monte_carlo");
  s.runs = mc.positive_int("runs");
  const long long seed = mc.integer("seed");
  if (seed < 0) Fields::fail("monte_carlo.seed", "must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  mc.finish();
}

void parse_start(Fields& top, Scenario& s) {
  Fields start = top.object("start");
  s.lat_deg = start.number("lat_deg");
  if (std::abs(s.lat_deg) > 89.0) Fields::fail("start.lat_deg", "must lie in [-89, 89]");
  s.lon_deg = start.number("lon_deg");
  if (std::abs(s.lon_deg) > 180.0) Fields::fail("start.lon_deg", "must lie in [-180, 180]");
  s.height_m = start.number("height_m");
  const long long week = start.integer("gps_week");
  if (week < 0) Fields::fail("start.gps_week", "must be >= 0");
  s.gps_week = static_cast<int>(week);
  s.gps_tow_s = start.non_negative("gps_tow_s");
  if (s.gps_tow_s >= nav::kSecondsPerWeek_s) Fields::fail("start.gps_tow_s", "must be below 604800");
  start.finish();
}

void parse_gait(Fields& top, Scenario& s) {
  const json& gait = top.array("gait");
  if (gait.empty()) Fields::fail("gait", "must not be empty");
  for (std::size_t i = 0; i < gait.size(); ++i) {
    Fields part(gait[i], "gait[" + std::to_string(i) + "]");
    GaitPart g;
    g.steps = part.positive_int("steps");
    g.frequency_hz = part.positive("frequency_hz");
    g.length_m = part.positive("length_m");
    part.finish();
    s.gait.push_back(g);
  }
}

/// The satellites; their PRNs, each once.
std::set<int> parse_satellites(Fields& top, Scenario& s) {
  const json& sats = top.array("satellites");
  std::set<int> prns;
  for (std::size_t i = 0; i < sats.size(); ++i) {
    const std::string where = "satellites[" + std::to_string(i) + "]";
    Fields f(sats[i], where);
    SatelliteSpec sat;
    sat.prn = f.positive_int("prn");
    if (!prns.insert(sat.prn).second) Fields::fail(where + ".prn", "repeats PRN " + std::to_string(sat.prn));
    sat.azimuth_deg = f.number("azimuth_deg");
    sat.elevation_deg = f.number("elevation_deg");
    if (!(sat.elevation_deg > 0.0 && sat.elevation_deg <= 90.0))
      Fields::fail(where + ".elevation_deg", "must lie in (0, 90]");
    sat.azimuth_rate_dps = f.number_or("azimuth_rate_dps", 0.0);
    sat.elevation_rate_dps = f.number_or("elevation_rate_dps", 0.0);
    f.finish();
    s.satellites.push_back(sat);
  }
  return prns;
}

/// The legs, each visible PRN one of prns.
void parse_legs(Fields& top, const std::set<int>& prns, Scenario& s) {
  const json& legs = top.array("legs");
  if (legs.empty()) Fields::fail("legs", "must not be empty");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string where = "legs[" + std::to_string(i) + "]";
    Fields f(legs[i], where);
    Leg leg;
    leg.steps = f.positive_int("steps");
    leg.heading_deg = f.number("heading_deg");
    const json& vis = f.array("visible");
    for (std::size_t k = 0; k < vis.size(); ++k) {
      const std::string vk = where + ".visible[" + std::to_string(k) + "]";
      if (!vis[k].is_number_integer()) Fields::fail(vk, "must be an integer PRN");
      const int prn = vis[k].get<int>();
      if (prns.count(prn) == 0) Fields::fail(vk, "names PRN " + std::to_string(prn) + ", which is not in satellites");
      leg.visible.push_back(prn);
    }
    f.finish();
    s.legs.push_back(leg);
  }
}

void parse_errors(Fields& top, ErrorModel& m) {
  Fields e = top.object("errors");
  m.initial_heading_error_deg = e.number("initial_heading_error_deg");
  m.gyro_bias_sigma_dps = e.non_negative("gyro_bias_sigma_dps");
  m.gyro_white_noise_dps_rthz = e.non_negative("gyro_white_noise_dps_rthz");
  m.gyro_rate_hz = e.positive("gyro_rate_hz");
  m.step_length_bias_sigma_m = e.non_negative("step_length_bias_sigma_m");
  m.step_length_white_sigma_m = e.non_negative("step_length_white_sigma_m");
  m.step_time_jitter_sigma_s = e.non_negative("step_time_jitter_sigma_s");
  m.pseudorange_white_sigma_m = e.non_negative("pseudorange_white_sigma_m");
  m.multipath_sigma_m = e.non_negative("multipath_sigma_m");
  m.multipath_correlation_s = e.positive("multipath_correlation_s");
  m.troposphere_residual_zenith_m = e.non_negative("troposphere_residual_zenith_m");
  m.clock_initial_bias_sigma_m = e.non_negative("clock_initial_bias_sigma_m");
  m.clock_initial_drift_sigma_mps = e.non_negative("clock_initial_drift_sigma_mps");
  m.clock_bias_psd_m2_per_s = e.non_negative("clock_bias_psd_m2_per_s");
  m.clock_drift_psd_m2_per_s3 = e.non_negative("clock_drift_psd_m2_per_s3");
  if (e.has("carrier_phase_sigma_m")) m.carrier_phase_sigma_m = e.non_negative("carrier_phase_sigma_m");
  e.finish();
}

}  // namespace

Scenario parse_scenario(const std::string& json_text) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw ScenarioError(std::string("scenario is not valid JSON: ") + e.what());
  }
  Fields top(root, "");
  Scenario s;
  if (top.text("format") != "wns-scenario/1") Fields::fail("format", "must be \"wns-scenario/1\"");
  s.name = top.text("name");
  s.description = top.has("description") ? top.text("description") : std::string();
  parse_monte_carlo(top, s);
  parse_start(top, s);
  parse_gait(top, s);
  const std::set<int> prns = parse_satellites(top, s);
  parse_legs(top, prns, s);
  parse_errors(top, s.errors);
  Fields gnss = top.object("gnss");
  s.epoch_interval_s = gnss.positive("epoch_interval_s");
  gnss.finish();
  top.finish(/*allow_extensions=*/true);
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError("cannot open scenario file " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return parse_scenario(buffer.str());
  } catch (const ScenarioError& e) {
    throw ScenarioError(path + ": " + e.what());
  }
}

}  // namespace wns::sim
