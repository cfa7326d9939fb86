// Truth and erroneous sensor data for one Monte Carlo run of a scenario,
// generated exactly as docs/scenario-format.md describes.
#pragma once

#include "wns/nav/geodesy.hpp"
#include "wns/nav/types.hpp"
#include "wns/sim/scenario.hpp"

#include <vector>

namespace wns::sim {

/// The true state at the end of one step.
struct TruthStep {
  double t_s = 0.0;  ///< true end of the step interval
  nav::Vec2 d_ne_m = nav::Vec2::Zero();
  double heading_rad = 0.0;
  double length_m = 0.0;
  double frequency_hz = 0.0;
  int leg = 0;
};

struct RunData {
  std::vector<TruthStep> truth;              ///< per step
  std::vector<nav::StepEvent> steps;         ///< what the WNS front end delivers, per step
  std::vector<double> clock_bias_at_step_m;  ///< true receiver clock at each delivered step time
  std::vector<double> clock_drift_at_step_mps;
  std::vector<nav::GnssEpoch> epochs;  ///< up to the last step
  std::vector<nav::Vec2> epoch_truth_d_ne_m;
  double gyro_bias_radps = 0.0;       ///< true, constant over the run
  double step_length_bias_m = 0.0;    ///< true, constant over the run
  double troposphere_zenith_m = 0.0;  ///< true residual
  double start_heading_rad = 0.0;     ///< the WNS's initial heading: truth plus the scenario's offset
  double true_start_heading_rad = 0.0;
};

/// The satellite positions of a scenario (fixed azimuth and elevation seen from P0, GPS orbit radius).
class SatelliteSky {
 public:
  SatelliteSky(const Scenario& s, const nav::LocalFrame& frame);
  nav::Vec3 position_ecef_m(const SatelliteSpec& sat, double t_s) const;
  double elevation_rad(const SatelliteSpec& sat, double t_s) const;

 private:
  const nav::LocalFrame& frame_;
  double t0_s_;
};

constexpr double kGpsOrbitRadius_m = 26560.0e3;

RunData generate_run(const Scenario& s, const nav::LocalFrame& frame, int run, std::uint64_t seed);

}  // namespace wns::sim
