#include "options.hpp"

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
  c.add_double("start.lat_deg", 0.0, -90.0, 90.0, "deg", "start point latitude (WGS-84); unset: the first fix");
  c.add_double("start.lon_deg", 0.0, -180.0, 180.0, "deg", "start point longitude");
  c.add_double("start.height_m", 0.0, -1000.0, 10000.0, "m", "start point ellipsoidal height");
  c.add_double("start.heading_deg", 0.0, -360.0, 360.0, "deg", "initial heading, from north toward east");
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
               "inputs are held until this much newer data arrived (0: at once; epochs up to one step late are "
               "still used exactly)");
  c.add_double("fusion.dead_reckoning_after_s", 3.0, 0.1, 3600.0, "s", "no applied epoch for this long: dead reckoning mode");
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

fusion::EngineOptions engine_options(const Config& c) {
  fusion::EngineOptions o;
  const std::string& variant = c.get_string("filter.variant");
  if (!c.get_string("scenario").empty()) {
    sim::Scenario s;
    try {
      s = sim::load_scenario(c.get_string("scenario"));
    } catch (const sim::ScenarioError& e) {
      throw ConfigError(std::string("scenario: ") + e.what());
    }
    const std::string name = variant == "paper" ? "tightly_coupled"
                             : variant == "exact" ? "tightly_coupled_exact"
                                                  : "tightly_coupled_multipath";
    for (const sim::FilterSetup& f : sim::default_filters(s)) {
      if (f.name == name) o.filter = f.options;
    }
    fusion::StartPoint start;
    start.position = nav::Geodetic{s.lat_deg * nav::kDegToRad, s.lon_deg * nav::kDegToRad, s.height_m};
    start.heading_rad = (s.legs.front().heading_deg + s.errors.initial_heading_error_deg) * nav::kDegToRad;
    o.start = start;
  } else {
    nav::FilterOptions& f = o.filter;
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
    if (c.is_set("start.lat_deg") || c.is_set("start.lon_deg")) {
      fusion::StartPoint start;
      start.position = nav::Geodetic{c.get_double("start.lat_deg") * nav::kDegToRad,
                                     c.get_double("start.lon_deg") * nav::kDegToRad, c.get_double("start.height_m")};
      start.heading_rad = c.get_double("start.heading_deg") * nav::kDegToRad;
      o.start = start;
    }
    o.unknown_start_heading_rad = c.get_double("start.heading_deg") * nav::kDegToRad;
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
