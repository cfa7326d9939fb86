// The carrier phase from epoch to epoch: the tracker's differences and each of
// its slip tests on hand-made epochs, and RXM-RAWX lock-time rules and
// Android ADR states as loss-of-lock indicators.
#include <wns/gnss/android_raw.hpp>
#include <wns/gnss/carrier_phase.hpp>
#include <wns/gnss/ubx.hpp>

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

namespace wns::gnss {
namespace {

const Ephemeris kEphemeris{};
// The next upload: a later toe and issue (the tracker tells ephemerides apart by content, not address).
const Ephemeris kNewEphemeris = [] {
  Ephemeris e;
  e.toe_sow_s = 7200.0;
  e.iode = 2.0;
  return e;
}();
// The same record copied elsewhere, as a store that grows moves its records.
const Ephemeris kEphemerisMoved{};

// Satellite prn with its L1 phase (m), Doppler (Hz) and LLI, and an L2 phase when l2 is not 0.
Candidate candidate(int prn, double phase_m, double doppler_hz, int lli = 0, double l2_m = 0.0) {
  Candidate c;
  c.prn = prn;
  c.band = Band::kGpsL1;
  c.frequency_hz = 1575.42e6;
  c.has_doppler = true;
  c.doppler_hz = doppler_hz;
  c.ephemeris = &kEphemeris;
  c.state.r_ecef_m = Eigen::Vector3d(2.0e7, 1.0e7 * prn, 5.0e6);
  c.sat_clock_m = 10.0 * prn;
  c.first.has_phase = true;
  c.first.phase_m = phase_m;
  c.first.phase_lli = lli;
  if (l2_m != 0.0) {
    SignalMeasurement l2;
    l2.band = Band::kGpsL2;
    l2.has_phase = true;
    l2.phase_m = l2_m;
    c.other_signals.push_back(l2);
  }
  return c;
}

constexpr double kLambda1 = 299792458.0 / 1575.42e6;

// Four satellites at second t: each range changes at -lambda D, plus a common clock step.
CandidateSet epoch_at(int t, double common_m = 0.0) {
  CandidateSet cs;
  cs.time = GpsTime{2200, 1000.0 + t};
  const double doppler[] = {1000.0, -2000.0, 500.0, 3000.0};
  for (int i = 0; i < 4; ++i) {
    const double phase = 2.0e7 - kLambda1 * doppler[i] * t + common_m;
    cs.satellites.push_back(candidate(i + 1, phase, doppler[i], 0, phase + 3.0 + 0.001 * t));
  }
  return cs;
}

TEST(PhaseTracker, ContinuousPhasesGiveTheirDifferencesWithTheSatelliteBefore) {
  PhaseTracker t;
  EXPECT_TRUE(t.update(epoch_at(0)).empty());
  const std::vector<PhaseStep> steps = t.update(epoch_at(1));
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(t.previous_time()->tow_s, 1000.0);
  EXPECT_NEAR(steps[1].delta_m, kLambda1 * 2000.0, 1e-6);
  EXPECT_EQ(steps[1].r_sat_before_ecef_m, epoch_at(0).satellites[1].state.r_ecef_m);
  EXPECT_EQ(steps[1].sat_clock_before_m, 20.0);
  EXPECT_EQ(t.counters().differences, 4);
}

TEST(PhaseTracker, AReceiverClockStepCommonToEverySignalIsNoSlip) {
  PhaseTracker t;
  t.update(epoch_at(0));
  EXPECT_EQ(t.update(epoch_at(1, 299792.458)).size(), 4u);  // a 1 ms step on every phase
  EXPECT_EQ(t.counters().doppler_slips, 0);
}

TEST(PhaseTracker, EachSlipTestCatchesItsSlipAndLeavesTheOthers) {
  struct Case {
    const char* name;
    std::function<void(CandidateSet&)> change;
    long PhaseTrackerCounters::*counter;
  };
  const std::vector<Case> cases = {
      {"LLI bit 0", [](CandidateSet& cs) { cs.satellites[2].first.phase_lli = 1; },
       &PhaseTrackerCounters::loss_of_lock},
      {"half cycle", [](CandidateSet& cs) { cs.satellites[2].first.phase_lli = 2; },
       &PhaseTrackerCounters::half_cycle_changed},
      {"10 cycles on L1 and L2",
       [](CandidateSet& cs) {
         cs.satellites[2].first.phase_m += 10 * kLambda1;
         cs.satellites[2].other_signals[0].phase_m += 10 * kLambda1;
       },
       &PhaseTrackerCounters::doppler_slips},
      {"1 cycle on L2", [](CandidateSet& cs) { cs.satellites[2].other_signals[0].phase_m += 0.2442; },
       &PhaseTrackerCounters::geometry_free_slips},
      {"new ephemeris", [](CandidateSet& cs) { cs.satellites[2].ephemeris = &kNewEphemeris; },
       &PhaseTrackerCounters::ephemeris_changed},
  };
  for (const Case& c : cases) {
    PhaseTracker t;
    t.update(epoch_at(0));
    CandidateSet cs = epoch_at(1);
    c.change(cs);
    const std::vector<PhaseStep> steps = t.update(cs);
    EXPECT_EQ(steps.size(), 3u) << c.name;
    for (const PhaseStep& s : steps) EXPECT_NE(s.candidate, 2u) << c.name;
    EXPECT_EQ(t.counters().*c.counter, 1) << c.name;
    EXPECT_EQ(t.counters().differences, 3) << c.name;
  }
}

TEST(PhaseTracker, TheSameEphemerisAtAnotherAddressIsTheSameEphemeris) {
  PhaseTracker t;
  t.update(epoch_at(0));
  CandidateSet cs = epoch_at(1);
  for (Candidate& c : cs.satellites) c.ephemeris = &kEphemerisMoved;
  EXPECT_EQ(t.update(cs).size(), 4u);
  EXPECT_EQ(t.counters().ephemeris_changed, 0);
}

TEST(PhaseTracker, AnIntervalBeyondTheLimitOrAMissingEpochGivesNoDifference) {
  PhaseTrackerOptions o;
  o.max_interval_s = 5.0;
  PhaseTracker t(o);
  t.update(epoch_at(0));
  EXPECT_TRUE(t.update(epoch_at(10)).empty());
  EXPECT_EQ(t.counters().interval_too_long, 4);
  CandidateSet without = epoch_at(11);
  without.satellites.erase(without.satellites.begin());
  t.update(without);
  EXPECT_EQ(t.update(epoch_at(12)).size(), 3u);  // satellite 1 was not in the epoch before
}

// Over 30 s the ionosphere-free combination has the smaller variance and is
// taken: the L1 and L2 phases' ionosphere change (an advance of I on L1,
// gamma I on L2) is gone from it; over 1 s the L1 difference is kept.
TEST(PhaseTracker, OverALongIntervalTheIonosphereFreeCombinationIsTaken) {
  constexpr double kGamma = (1575.42 / 1227.60) * (1575.42 / 1227.60);
  const auto with_iono = [](int t, double iono_m) {
    CandidateSet cs = epoch_at(t);
    for (Candidate& c : cs.satellites) {
      c.other_signals[0].frequency_hz = 1227.60e6;
      c.first.phase_m -= iono_m;
      c.other_signals[0].phase_m -= kGamma * iono_m;
    }
    return cs;
  };
  PhaseTracker t;
  t.update(with_iono(0, 0.0));
  const std::vector<PhaseStep> one = t.update(with_iono(1, 0.001));
  ASSERT_EQ(one.size(), 4u);
  EXPECT_FALSE(one[0].ionosphere_free);
  EXPECT_NEAR(one[0].delta_m, -kLambda1 * 1000.0 - 0.001, 1e-6);
  const std::vector<PhaseStep> thirty = t.update(with_iono(31, 0.03));
  ASSERT_EQ(thirty.size(), 4u);
  EXPECT_TRUE(thirty[0].ionosphere_free);
  EXPECT_NEAR(thirty[0].noise_factor, 2.978, 1e-3);
  // The geometry-free test saw (gamma - 1) 0.029 m of change, within 0.05 + 0.005 x 30 m; the combination
  // keeps the geometry, and epoch_at's L2 drift of 1 mm per second times -c2 = -1 / (gamma - 1).
  EXPECT_NEAR(thirty[0].delta_m, -kLambda1 * 1000.0 * 30.0 - 0.030 / (kGamma - 1.0), 1e-6);
}

TEST(PhaseTracker, BadOptionsAreNamed) {
  PhaseTrackerOptions o;
  o.doppler_floor_m = 0.0;
  EXPECT_NE(validate(o).find("doppler_floor_m"), std::string::npos);
  EXPECT_EQ(validate(PhaseTrackerOptions{}), "");
}

RawxMeasurement rawx_phase(double lock_s, bool half_valid, bool half_subtracted, int stdev = 2) {
  RawxMeasurement m;
  m.system = 'G';
  m.prn = 5;
  m.signal_id = 0;
  m.pseudorange_m = 2.2e7;
  m.carrier_phase_cycles = 1.1e8;
  m.lock_time_s = lock_s;
  m.carrier_phase_sigma_cycles = 0.004 * stdev;
  m.pseudorange_valid = true;
  m.carrier_phase_valid = true;
  m.half_cycle_valid = half_valid;
  m.half_cycle_subtracted = half_subtracted;
  return m;
}

const ObsValue* phase_of(const ObsEpoch& e) { return e.satellites.empty() ? nullptr : e.satellites[0].find("L1C"); }

TEST(RawxObservations, LockTimeAndHalfCycleRulesGiveTheLossOfLockIndicator) {
  RawxObservations obs;
  const auto next = [&](const RawxMeasurement& m) {
    RawxEpoch e;
    e.measurements.push_back(m);
    return obs.next(e);
  };
  ObsEpoch e = next(rawx_phase(2.0, true, false));
  ASSERT_NE(phase_of(e), nullptr);
  EXPECT_EQ(phase_of(e)->lli, 1);  // first seen: no lock before it
  EXPECT_DOUBLE_EQ(phase_of(e)->value, 1.1e8);
  EXPECT_EQ(phase_of(next(rawx_phase(3.0, true, false)))->lli, 0);
  EXPECT_EQ(phase_of(next(rawx_phase(0.5, true, false)))->lli, 1);     // the lock time fell
  EXPECT_EQ(phase_of(next(rawx_phase(1.5, true, true)))->lli, 1);      // half a cycle subtracted now
  EXPECT_EQ(phase_of(next(rawx_phase(2.5, false, true)))->lli, 2);     // half cycle not resolved
  EXPECT_EQ(phase_of(next(rawx_phase(3.5, true, true, 6))), nullptr);  // cpStdev above 5
  RawxMeasurement invalid = rawx_phase(4.5, true, true);
  invalid.carrier_phase_valid = false;
  e = next(invalid);
  EXPECT_EQ(phase_of(e), nullptr);
  EXPECT_NE(e.satellites[0].find("C1C"), nullptr);
}

// Line 13 of the 2016 demo log with its ADR state and metres set by the test.
constexpr const char* kLine =
    "Raw,72065126,72076939000000,,,-1151285108458178048,0.0,26.542398700257763,-0.634638974724185,5.860137316214145,"
    "188,2,0.0,15,422785326362991,13,31.6,-384.09503173828125,0.03420000150799751,STATE,ADR,0.0,,,,,0,,1";

ObsEpoch android_epoch(const std::string& state, const std::string& adr) {
  std::string line = kLine;
  line.replace(line.find("STATE"), 5, state);
  line.replace(line.find("ADR"), 3, adr);
  std::istringstream in(line + "\n");
  const AndroidLog log = parse_android_log(in, "test.txt");
  EXPECT_TRUE(log.errors.empty());
  return log.obs.epochs.at(0);
}

TEST(AndroidRaw, AccumulatedDeltaRangeIsThePhaseWithItsStateAsTheLossOfLockIndicator) {
  const ObsEpoch valid = android_epoch("1", "1234.5");
  ASSERT_NE(phase_of(valid), nullptr);
  EXPECT_NEAR(phase_of(valid)->value, 1234.5 / kLambda1, 1e-6);
  EXPECT_EQ(phase_of(valid)->lli, 0);
  EXPECT_EQ(phase_of(android_epoch("5", "1234.5"))->lli, 1);   // cycle slip
  EXPECT_EQ(phase_of(android_epoch("3", "1234.5"))->lli, 1);   // reset
  EXPECT_EQ(phase_of(android_epoch("17", "1234.5"))->lli, 2);  // half cycle reported, not resolved
  EXPECT_EQ(phase_of(android_epoch("25", "1234.5"))->lli, 0);  // and resolved
  EXPECT_EQ(phase_of(android_epoch("0", "1234.5")), nullptr);  // not valid
  std::istringstream in(std::string(kLine).replace(std::string(kLine).find("STATE"), 5, "x") + "\n");
  const AndroidLog bad = parse_android_log(in, "test.txt");
  ASSERT_EQ(bad.errors.size(), 1u);
  EXPECT_NE(bad.errors[0].message.find("AccumulatedDeltaRangeState"), std::string::npos);
}

}  // namespace
}  // namespace wns::gnss
