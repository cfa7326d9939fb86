// A checkpoint through its IDL message (wns::msg::FusionCheckpoint) and back
// is the same checkpoint, multipath states and the carrier phase's clone
// included; a message whose multipath sequences disagree is refused with the
// reason. A GNSS epoch's carrier phase differences through wns::msg::GnssEpoch
// and back are the same, and a bad one is refused naming the field.
#include "wns/dds/convert.hpp"
#include "wns/sim/runner.hpp"
#include "wns/sim/wearers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace wns;

TEST(CheckpointMessage, RoundTripIsExact) {
  sim::Scenario sc = sim::load_scenario(std::string(WNS_SCENARIO_DIR) + "/paper_b.json");
  sc.errors.carrier_phase_sigma_m = 0.003;  // the epochs carry their phase: the filter has a clone
  fusion::EngineOptions o;
  for (const sim::FilterSetup& f : sim::default_filters(sc)) {
    if (f.name == "tightly_coupled_multipath") o.filter = f.options;
  }
  o.start = fusion::StartPoint{nav::Geodetic{sc.lat_deg * nav::kDegToRad, sc.lon_deg * nav::kDegToRad, sc.height_m},
                               sc.legs[0].heading_deg * nav::kDegToRad};
  o.checkpoints = true;
  const sim::RunData d = sim::simulated_wearers(sc, 1, 0, sc.seed, "w")[0].data;
  fusion::Engine e(o);
  std::size_t j = 0;
  std::vector<fusion::Checkpoint> cps;
  for (std::size_t k = 0; k < 60; ++k) {
    for (; j < d.epochs.size() && d.epochs[j].t_s <= d.steps[k].t_s; ++j) e.add_epoch("w-000", d.epochs[j]);
    e.add_step("w-000", d.steps[k]);
    for (const fusion::Checkpoint& c : e.take_checkpoints()) cps.push_back(c);
  }
  ASSERT_EQ(cps.size(), 60u);
  const fusion::Checkpoint& c = cps.back();
  ASSERT_FALSE(c.filter.multipath_keys.empty());
  msg::FusionCheckpoint m;
  std::string problem;
  ASSERT_TRUE(dds::to_msg("fusion-1", 1170, c, m, &problem)) << problem;
  fusion::Checkpoint back;
  ASSERT_EQ(dds::from_msg(m, back), "");
  EXPECT_EQ(back.device_id, c.device_id);
  EXPECT_EQ(back.step_index, c.step_index);
  EXPECT_EQ(back.filter.covariance, c.filter.covariance);
  EXPECT_EQ(back.filter.multipath_keys, c.filter.multipath_keys);
  EXPECT_EQ(back.filter.multipath_m, c.filter.multipath_m);
  EXPECT_EQ(back.filter.multipath_cross, c.filter.multipath_cross);
  EXPECT_EQ(back.filter.multipath_cov, c.filter.multipath_cov);
  EXPECT_TRUE(std::find(c.filter.multipath_keys.begin(), c.filter.multipath_keys.end(), nav::kCloneNorthKey) !=
              c.filter.multipath_keys.end());
  EXPECT_TRUE(std::isfinite(c.filter.clone_t_s));
  EXPECT_EQ(back.filter.clone_t_s, c.filter.clone_t_s);
  EXPECT_EQ(std::isnan(back.filter.pending_clone_t_s), std::isnan(c.filter.pending_clone_t_s));
  if (!std::isnan(c.filter.pending_clone_t_s)) {
    EXPECT_EQ(back.filter.pending_clone_t_s, c.filter.pending_clone_t_s);
  }
  EXPECT_EQ(back.filter.pending_clone_lever_s, c.filter.pending_clone_lever_s);
  EXPECT_EQ(back.filter.nominal.d_ne_m, c.filter.nominal.d_ne_m);
  EXPECT_EQ(back.filter.nominal.heading_rad, c.filter.nominal.heading_rad);
  EXPECT_EQ(back.counters.steps, c.counters.steps);
  EXPECT_EQ(back.counters.measurements_used, c.counters.measurements_used);
  // Row major on the wire: element (0, 1) of the covariance is the second.
  EXPECT_EQ(m.covariance()[1], c.filter.covariance(0, 1));
  m.multipath_cov().pop_back();
  EXPECT_NE(dds::from_msg(m, back).find("multipath"), std::string::npos);
}

namespace {

nav::GnssEpoch epoch_with_phase() {
  sim::Scenario sc = sim::load_scenario(std::string(WNS_SCENARIO_DIR) + "/paper_b.json");
  sc.errors.carrier_phase_sigma_m = 0.003;
  const sim::RunData d = sim::simulated_wearers(sc, 1, 0, sc.seed, "w")[0].data;
  return d.epochs.at(5);
}

}  // namespace

TEST(GnssEpochMessage, ThePhaseDifferencesRoundTripExactly) {
  const nav::GnssEpoch e = epoch_with_phase();
  ASSERT_GE(e.phase.satellites.size(), 4u);
  nav::GnssEpoch back;
  ASSERT_EQ(dds::from_msg(dds::to_msg("w-000", 1170, 5, e), back), "");
  EXPECT_EQ(back.phase.t_before_s, e.phase.t_before_s);
  ASSERT_EQ(back.phase.satellites.size(), e.phase.satellites.size());
  for (std::size_t i = 0; i < e.phase.satellites.size(); ++i) {
    const nav::PhaseDifference& a = e.phase.satellites[i];
    const nav::PhaseDifference& b = back.phase.satellites[i];
    EXPECT_EQ(b.prn, a.prn);
    EXPECT_EQ(b.system, a.system);
    EXPECT_EQ(b.delta_m, a.delta_m);
    EXPECT_EQ(b.r_sat_ecef_m, a.r_sat_ecef_m);
    EXPECT_EQ(b.r_sat_before_ecef_m, a.r_sat_before_ecef_m);
    EXPECT_EQ(b.elevation_rad, a.elevation_rad);
    EXPECT_EQ(b.noise_factor, a.noise_factor);
  }
}

TEST(GnssEpochMessage, ABadPhaseDifferenceIsRefusedNamingIt) {
  const msg::GnssEpoch good = dds::to_msg("w-000", 1170, 5, epoch_with_phase());
  nav::GnssEpoch out;
  msg::GnssEpoch m = good;
  m.phase_differences()[1].delta_m(std::nan(""));
  EXPECT_EQ(dds::from_msg(m, out), "phase_differences[1] a non-finite phase, clock, delay or elevation");
  m = good;
  m.phase_differences()[0].sat_position_before_ecef_m({0.0, 0.0, 0.0});
  EXPECT_EQ(dds::from_msg(m, out),
            "phase_differences[0] sat_position_ecef_m or sat_position_before_ecef_m is not a satellite position");
  m = good;
  m.phase_t_before_s(m.t_s());
  EXPECT_EQ(dds::from_msg(m, out), "phase_t_before_s must be finite and before t_s");
  m = good;
  m.phase_differences()[2].noise_factor(0.0);
  EXPECT_EQ(dds::from_msg(m, out), "phase_differences[2] noise_factor must be finite and > 0");
}
