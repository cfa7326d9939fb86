#include "options.hpp"

#include "wns/fusion/handheld.hpp"
#include "wns/sim/runner.hpp"
#include "wns/sim/scenario.hpp"

#include <cmath>

namespace wns::fusion_service {

using service::Config;
using service::ConfigError;

void add_keys(Config& c) {
  c.add_string("scenario", "",
               "a wns-scenario/1 file: the start point and heading, and the filter noise from its error model "
               "(for simulated wearers); empty: the start.* and filter.* keys");
  c.add_string("filter.variant", "multipath", "multipath (default, the best), exact or paper (Cho & Park 2002)",
               [](const std::string& v) {
                 return v == "multipath" || v == "exact" || v == "paper" ? "" : "must be multipath, exact or paper";
               });
  c.add_string("filter.tuning", "simulation",
               "simulation (the filter.* keys, tuned on the paper's simulated walks) or handheld (wns-fuse's "
               "tuning for a handheld receiver and IMU on a real walk: the multipath variant, start sigmas for a "
               "start estimated from the walk, body sway noise; the other filter.* keys stay unset)",
               [](const std::string& v) {
                 return v == "simulation" || v == "handheld" ? "" : "must be simulation or handheld";
               });
  c.add_string("start.from", "walk",
               "without a scenario or start.lat_deg/lon_deg: walk (as wns-fuse: the mean of the single point "
               "fixes before the first step, the heading from the course over start.course_window_s after it; "
               "inputs are held until then) or first-fix (the first single point fix, heading start.heading_deg)",
               [](const std::string& v) { return v == "walk" || v == "first-fix" ? "" : "must be walk or first-fix"; });
  c.add_double("start.window_s", 10.0, 0.1, 600.0, "s",
               "start.from walk: fixes averaged for the start point, before the first step");
  c.add_double("start.course_window_s", 6.0, 1.1, 600.0, "s",
               "start.from walk: the course is taken to the fixes this long after the first step");
  c.add_double("start.max_hold_s", 120.0, 1.0, 3600.0, "s",
               "start.from walk: inputs held at most this long (data time) waiting for a start");
  c.add_double("start.lat_deg", 0.0, -90.0, 90.0, "deg", "start point latitude (WGS-84); unset: start.from");
  c.add_double("start.lon_deg", 0.0, -180.0, 180.0, "deg", "start point longitude");
  c.add_double("start.height_m", 0.0, -1000.0, 10000.0, "m", "start point ellipsoidal height");
  c.add_double("start.heading_deg", 0.0, -360.0, 360.0, "deg",
               "initial heading, from north toward east (with start.lat_deg/lon_deg, or start.from first-fix)");
  c.add_double("filter.init_heading_sigma_deg", 10.0, 0.01, 180.0, "deg", "initial heading uncertainty, 1 sigma");
  c.add_double("filter.pseudorange_sigma_m", 1.05, 0.01, 100.0, "m", "white pseudorange noise, 1 sigma");
  c.add_double("filter.multipath_sigma_m", 1.0, 0.01, 100.0, "m", "multipath state steady-state sigma");
  c.add_double("filter.multipath_correlation_s", 60.0, 0.1, 3600.0, "s", "multipath correlation time");
  c.add_double("filter.gyro_arw_dps_rthz", 0.05, 0.0, 10.0, "deg/s/sqrt(Hz)", "gyro angle random walk");
  c.add_double("filter.gyro_bias_sigma_dps", 0.1, 0.0001, 10.0, "deg/s", "initial gyro bias uncertainty");
  c.add_double("filter.step_length_bias_sigma_m", 0.02, 0.001, 1.0, "m", "initial step length bias uncertainty");
  c.add_double("filter.step_length_white_sigma_m", 0.03, 0.0, 1.0, "m", "per-step white step length error");
  c.add_double("filter.step_time_sigma_s", 0.01, 0.0, 1.0, "s", "error of a detected step instant");
  c.add_double("filter.clock_bias_psd_m2_per_s", 0.009, 0.0, 1e6, "m^2/s", "receiver clock bias random walk");
  c.add_double("filter.clock_drift_psd_m2_per_s3", 0.0355, 0.0, 1e6, "m^2/s^3", "receiver clock drift random walk");
  c.add_double("filter.gate_alpha", 1e-3, 1e-12, 0.5, "", "false-alarm probability of the per-satellite gate");
  c.add_double("fusion.reorder_window_s", 0.0, 0.0, 60.0, "s",
               "inputs are held until this much newer data arrived, or (> 0) until both of the wearer's streams "
               "passed them, so the filter takes steps and epochs in time order however the two gateways' "
               "streams interleave (0: at once; epochs up to one step late are still used exactly; a replay of "
               "real files through both gateways wants more than the lag between their starts times the replay "
               "rate, e.g. 30)");
  c.add_double("fusion.dead_reckoning_after_s", 3.0, 0.1, 3600.0, "s",
               "no applied epoch for this long: dead reckoning mode");
  c.add_double("fusion.status_period_s", 1.0, 0.05, 3600.0, "s", "FusionStatus period");
  c.add_int("fusion.max_wearers", 100000, 1, 10000000, "", "wearers one process serves");
  c.add_string("fusion.instance_id", "",
               "this instance's name among fusion instances sharing the wearers (empty: it runs every wearer alone)");
  c.add_double("fusion.heartbeat_period_s", 0.2, 0.01, 10.0, "s", "period of a sharing instance's heartbeat");
  c.add_double("fusion.member_timeout_s", 1.0, 0.05, 60.0, "s",
               "a sharing instance not heard for this long is gone: its wearers are taken over");
  c.add_int("fusion.standby_capacity", 256, 1, 100000, "",
            "inputs held per wearer another instance runs, since its last checkpoint");
  c.add_int("fusion.checkpoint_every_steps", 1, 1, 1000, "",
            "a sharing instance checkpoints a wearer after every this many steps (a takeover publishes the steps "
            "after the last checkpoint again)");
  c.add_double("run.exit_after_idle_s", 0.0, 0.0, 86400.0, "s",
               "leave after this long without input once input has come (0: run until a signal)");
}

namespace {

// The start point and filter of a scenario (simulated wearers).
void scenario_options(const Config& c, fusion::EngineOptions& o) {
  if (c.get_string("filter.tuning") != "simulation") {
    throw ConfigError("filter.tuning: a scenario sets the filter from its error model; leave filter.tuning unset");
  }
  sim::Scenario s;
  try {
    s = sim::load_scenario(c.get_string("scenario"));
  } catch (const sim::ScenarioError& e) {
    throw ConfigError(std::string("scenario: ") + e.what());
  }
  const std::string& variant = c.get_string("filter.variant");
  const std::string name = variant == "paper"   ? "tightly_coupled"
                           : variant == "exact" ? "tightly_coupled_exact"
                                                : "tightly_coupled_multipath";
  for (const sim::FilterSetup& f : sim::default_filters(s)) {
    if (f.name == name) o.filter = f.options;
  }
  fusion::StartPoint start;
  start.position = nav::Geodetic{s.lat_deg * nav::kDegToRad, s.lon_deg * nav::kDegToRad, s.height_m};
  start.heading_rad = (s.legs.front().heading_deg + s.errors.initial_heading_error_deg) * nav::kDegToRad;
  o.start = start;
}

// The filter.* keys (filter.tuning simulation).
nav::FilterOptions filter_keys(const Config& c) {
  nav::FilterOptions f;
  const std::string& variant = c.get_string("filter.variant");
  f.discretization = variant == "paper" ? nav::Discretization::kPaperContinuous : nav::Discretization::kExactStep;
  f.epoch_timing = variant == "paper" ? nav::EpochTiming::kExtrapolateLastStep : nav::EpochTiming::kInterpolateNextStep;
  if (variant == "paper") f.noise.velocity_psd_m2_per_s3 = 3.0e-4;
  f.multipath_states = variant == "multipath";
  f.init_heading_sigma_rad = c.get_double("filter.init_heading_sigma_deg") * nav::kDegToRad;
  f.pseudorange_sigma_m = c.get_double("filter.pseudorange_sigma_m");
  f.multipath_sigma_m = c.get_double("filter.multipath_sigma_m");
  f.multipath_correlation_s = c.get_double("filter.multipath_correlation_s");
  f.noise.heading_psd_rad2_per_s = std::pow(c.get_double("filter.gyro_arw_dps_rthz") * nav::kDegToRad, 2);
  f.init_gyro_bias_sigma_radps = c.get_double("filter.gyro_bias_sigma_dps") * nav::kDegToRad;
  f.init_step_length_sigma_m = c.get_double("filter.step_length_bias_sigma_m");
  f.noise.step_length_white_sigma_m = c.get_double("filter.step_length_white_sigma_m");
  f.noise.step_time_sigma_s = c.get_double("filter.step_time_sigma_s");
  f.noise.clock_bias_psd_m2_per_s = c.get_double("filter.clock_bias_psd_m2_per_s");
  f.noise.clock_drift_psd_m2_per_s3 = c.get_double("filter.clock_drift_psd_m2_per_s3");
  f.gate_alpha = c.get_double("filter.gate_alpha");
  return f;
}

// filter.tuning handheld: wns-fuse's options; a filter.* key set beside it would be ignored, so it is refused.
nav::FilterOptions handheld_keys(const Config& c) {
  for (const char* key :
       {"filter.init_heading_sigma_deg", "filter.pseudorange_sigma_m", "filter.multipath_sigma_m",
        "filter.multipath_correlation_s", "filter.gyro_arw_dps_rthz", "filter.gyro_bias_sigma_dps",
        "filter.step_length_bias_sigma_m", "filter.step_length_white_sigma_m", "filter.step_time_sigma_s",
        "filter.clock_bias_psd_m2_per_s", "filter.clock_drift_psd_m2_per_s3", "filter.gate_alpha"}) {
    if (c.is_set(key)) throw ConfigError(std::string(key) + ": not used with filter.tuning=handheld; leave it unset");
  }
  if (c.get_string("filter.variant") != "multipath") {
    throw ConfigError("filter.variant: filter.tuning=handheld is the multipath variant");
  }
  return fusion::handheld_filter_options();
}

// Without a scenario: a configured start point, or the start.from method.
void start_keys(const Config& c, fusion::EngineOptions& o) {
  if (c.is_set("start.lat_deg") || c.is_set("start.lon_deg")) {
    fusion::StartPoint start;
    start.position = nav::Geodetic{c.get_double("start.lat_deg") * nav::kDegToRad,
                                   c.get_double("start.lon_deg") * nav::kDegToRad, c.get_double("start.height_m")};
    start.heading_rad = c.get_double("start.heading_deg") * nav::kDegToRad;
    o.start = start;
  }
  o.unknown_start = c.get_string("start.from") == "walk" ? fusion::StartMethod::kWalk : fusion::StartMethod::kFirstFix;
  o.unknown_start_heading_rad = c.get_double("start.heading_deg") * nav::kDegToRad;
  o.walk_start.start_window_s = c.get_double("start.window_s");
  o.walk_start.course_window_s = c.get_double("start.course_window_s");
  o.walk_start.max_hold_s = c.get_double("start.max_hold_s");
  if (o.walk_start.max_hold_s < o.walk_start.start_window_s + o.walk_start.course_window_s) {
    throw ConfigError("start.max_hold_s: must be at least start.window_s + start.course_window_s");
  }
}

}  // namespace

fusion::EngineOptions engine_options(const Config& c) {
  fusion::EngineOptions o;
  if (!c.get_string("scenario").empty()) {
    scenario_options(c, o);
  } else {
    o.filter = c.get_string("filter.tuning") == "handheld" ? handheld_keys(c) : filter_keys(c);
    start_keys(c, o);
  }
  o.reorder_window_s = c.get_double("fusion.reorder_window_s");
  o.dead_reckoning_after_s = c.get_double("fusion.dead_reckoning_after_s");
  o.max_wearers = static_cast<std::size_t>(c.get_int("fusion.max_wearers"));
  o.standby_capacity = static_cast<std::size_t>(c.get_int("fusion.standby_capacity"));
  o.checkpoints = !c.get_string("fusion.instance_id").empty();
  o.checkpoint_every_steps = static_cast<std::uint64_t>(c.get_int("fusion.checkpoint_every_steps"));
  const std::vector<std::string> errors = fusion::validate(o);
  if (!errors.empty()) throw ConfigError("filter options: " + errors.front());
  return o;
}

ShareOptions share_options(const Config& c) {
  ShareOptions o;
  o.instance_id = c.get_string("fusion.instance_id");
  o.heartbeat_period_s = c.get_double("fusion.heartbeat_period_s");
  o.member_timeout_s = c.get_double("fusion.member_timeout_s");
  if (o.instance_id.size() > 64) throw ConfigError("fusion.instance_id: longer than 64 characters");
  if (o.member_timeout_s < 3.0 * o.heartbeat_period_s) {
    throw ConfigError("fusion.member_timeout_s: must be at least 3 heartbeat periods (fusion.heartbeat_period_s)");
  }
  return o;
}

}  // namespace wns::fusion_service
