// The GNSS gateway's inputs with the carrier phase (services/wns-gnss-gateway):
// the Longmont log read as a live receiver gives it (ubx.navigation=received)
// carries each epoch's phase differenced against the epoch before, the same
// differences as the whole-log replay that wns-fuse shares, and none with
// ubx.phase_differences=false.
#include "data_files.hpp"

#include "ubx_input.hpp"

#include "wns/service/config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

namespace wns::gnss_gateway {
namespace {

service::Config config(const std::string& navigation, bool phase) {
  service::Config c;
  add_ubx_keys(c);
  c.set("ubx.file=" + gnss::test::real_data("walk-longmont-2025/gnss_1730.ubx"));
  c.set("ubx.navigation=" + navigation);
  c.set(std::string("ubx.phase_differences=") + (phase ? "true" : "false"));
  return c;
}

using Key = std::tuple<long, char, int>;  ///< epoch time in ms, system, PRN

std::map<Key, double> deltas(const std::vector<UbxEpochs::Epoch>& epochs) {
  std::map<Key, double> out;
  for (const UbxEpochs::Epoch& e : epochs) {
    for (const nav::PhaseDifference& d : e.epoch.phase.satellites)
      out[{std::lround(e.epoch.t_s * 1000.0), d.system, d.prn}] = d.delta_m;
  }
  return out;
}

}  // namespace

TEST(GatewayPhase, TheLiveInputCarriesThePhaseAsTheWholeLogReplayDoes) {
  const std::vector<UbxEpochs::Epoch> live = load_ubx_file(config("received", true));
  const std::vector<UbxEpochs::Epoch> whole = load_ubx_file(config("whole-log", true));
  ASSERT_GT(live.size(), 400u);
  int with_phase = 0;
  for (std::size_t k = 1; k < live.size(); ++k) {
    const nav::PhaseDifferences& p = live[k].epoch.phase;
    if (p.satellites.empty()) continue;
    ++with_phase;
    EXPECT_LT(p.t_before_s, live[k].epoch.t_s);
    EXPECT_GE(p.t_before_s, live[k].epoch.t_s - 1.5) << "against the receiver's previous epoch";
    for (const nav::PhaseDifference& d : p.satellites) {
      EXPECT_TRUE(std::isfinite(d.delta_m));
      EXPECT_GT(d.r_sat_before_ecef_m.norm(), 2.0e7);
    }
  }
  EXPECT_GT(with_phase, 400);
  // The same RAWX phases, the same slip tests: where both paths difference a satellite, the same number.
  const std::map<Key, double> a = deltas(live);
  const std::map<Key, double> b = deltas(whole);
  int common = 0;
  for (const auto& [key, delta] : a) {
    const auto it = b.find(key);
    if (it == b.end()) continue;
    ++common;
    EXPECT_EQ(delta, it->second);
  }
  EXPECT_GT(common, 1500);
}

TEST(GatewayPhase, WithoutThePhaseTheEpochsCarryNone) {
  for (const char* navigation : {"received", "whole-log"}) {
    const std::vector<UbxEpochs::Epoch> epochs = load_ubx_file(config(navigation, false));
    ASSERT_FALSE(epochs.empty());
    for (const UbxEpochs::Epoch& e : epochs) EXPECT_TRUE(e.epoch.phase.satellites.empty()) << navigation;
  }
}

}  // namespace wns::gnss_gateway
