#include "wns/nav/filter.hpp"
#include "wns/nav/range_model.hpp"

#include "eigen_test.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wns::nav;

namespace {

const LocalFrame kFrame({37.6195 * kDegToRad, 127.0586 * kDegToRad, 50.0});

Vec3 sky(double az_deg, double el_deg) {
  return kFrame.origin_ecef_m() + 2.2e7 * direction_ecef(kFrame.origin(), az_deg * kDegToRad, el_deg * kDegToRad);
}

// An epoch of exact pseudoranges from the user at D with clock bias cb.
GnssEpoch exact_epoch(double t, const Vec2& d, double cb, int n_sats) {
  const double az[] = {30, 110, 200, 290, 160, 340};
  const double el[] = {70, 40, 55, 35, 20, 15};
  GnssEpoch e;
  e.t_s = t;
  for (int i = 0; i < n_sats; ++i) {
    SatelliteMeasurement s;
    s.prn = i + 1;
    s.r_sat_ecef_m = sky(az[i], el[i]);
    s.pseudorange_m = range_geometry(s.r_sat_ecef_m, kFrame.ecef_from_moved(d)).range_m + cb;
    e.satellites.push_back(s);
  }
  return e;
}

StepEvent step(std::uint64_t index, double t, double heading_increment = 0.0) {
  StepEvent s;
  s.index = index;
  s.t_s = t;
  s.frequency_hz = 2.0;
  s.duration_s = 0.5;
  s.length_m = 0.7;
  s.heading_increment_rad = heading_increment;
  return s;
}

FilterOptions options() {
  FilterOptions o;
  o.noise.heading_psd_rad2_per_s = 1e-6;
  o.noise.step_length_white_sigma_m = 0.03;
  o.noise.clock_bias_psd_m2_per_s = 0.009;
  o.noise.clock_drift_psd_m2_per_s3 = 0.0355;
  return o;
}

bool symmetric_positive_definite(const Mat9& p) {
  return (p - p.transpose()).cwiseAbs().maxCoeff() < 1e-9 * p.cwiseAbs().maxCoeff() &&
         Eigen::SelfAdjointEigenSolver<Mat9>(p).eigenvalues().minCoeff() > 0.0;
}

}  // namespace

TEST(FilterOptions, DefaultsValidateAndEachBadValueIsNamed) {
  EXPECT_TRUE(validate(options()).empty());
  FilterOptions o = options();
  o.pseudorange_sigma_m = -1.0;
  o.gate_alpha = 1.5;
  const auto errors = validate(o);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("pseudorange_sigma_m"), std::string::npos);
  EXPECT_NE(errors[1].find("gate_alpha"), std::string::npos);
}

TEST(Filter, OneSatelliteUpdatesTheClockAndLeavesTheFilterConsistent) {
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(options(), kFrame, start);
  const UpdateReport r = f.on_epoch(exact_epoch(1000.0, Vec2::Zero(), 25000.0, 1));
  EXPECT_EQ(r.used, 1);
  EXPECT_NEAR(f.nominal().clock_bias_m, 25000.0, 1.0);
  EXPECT_TRUE(symmetric_positive_definite(f.covariance()));
}

TEST(Filter, GateRejectsAFaultySatelliteAndCountsIt) {
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(options(), kFrame, start);
  f.on_epoch(exact_epoch(1000.0, Vec2::Zero(), 100.0, 6));
  f.on_step(step(1, 1000.5));
  GnssEpoch e = exact_epoch(1001.0, Vec2(0.7, 0.0), 100.0, 6);
  e.satellites[2].pseudorange_m += 80.0;
  const UpdateReport r = f.on_epoch(e);
  EXPECT_EQ(r.used, 5);
  EXPECT_EQ(r.rejected, 1);
  ASSERT_EQ(r.rejected_prns.size(), 1u);
  EXPECT_EQ(r.rejected_prns[0], 3);
}

TEST(Filter, PseudorangesCorrectAHeadingErrorOnAWalkWithTurns) {
  FilterStart start;
  start.t_s = 1000.0;
  start.heading_rad = 10.0 * kDegToRad;  // the truth walks north, then east, then north
  WnsGpsFilter f(options(), kFrame, start);
  Vec2 truth = Vec2::Zero();
  double truth_heading = 0.0;
  double t = 1000.0;
  f.on_epoch(exact_epoch(t, truth, 0.0, 6));
  for (int k = 1; k <= 120; ++k) {
    t += 0.5;
    const double turn = k == 41 ? kPi / 2 : (k == 81 ? -kPi / 2 : 0.0);
    truth_heading += turn;
    truth += 0.7 * Vec2(std::cos(truth_heading), std::sin(truth_heading));
    f.on_step(step(static_cast<std::uint64_t>(k), t, turn));
    if (k % 2 == 0) f.on_epoch(exact_epoch(t, truth, 0.0, 6));
  }
  EXPECT_LT(std::abs(f.nominal().heading_rad - truth_heading) * kRadToDeg, 1.0);  // from 10 deg
  EXPECT_LT((f.nominal().d_ne_m - truth).norm(), 0.2);
  EXPECT_TRUE(symmetric_positive_definite(f.covariance()));
}

TEST(Filter, InterpolatingTimingHoldsAnEpochUntilTheStepThatContainsIt) {
  FilterOptions o = options();
  o.epoch_timing = EpochTiming::kInterpolateNextStep;
  o.discretization = Discretization::kExactStep;
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(o, kFrame, start);
  f.on_step(step(1, 1000.5));
  const UpdateReport held = f.on_epoch(exact_epoch(1000.8, Vec2(1.12, 0.0), 0.0, 6));
  EXPECT_TRUE(held.held);
  const StepReport s = f.on_step(step(2, 1001.0));
  ASSERT_EQ(s.updates.size(), 1u);
  EXPECT_EQ(s.updates[0].used, 6);
  EXPECT_NEAR(s.updates[0].t_s, 1000.8, 1e-12);
}

TEST(Filter, AStepThatGoesBackInTimeIsRejectedWithAWarning) {
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(options(), kFrame, start);
  f.on_step(step(1, 1000.5));
  const StepReport r = f.on_step(step(2, 1000.2));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("step 2"), std::string::npos);
  EXPECT_DOUBLE_EQ(f.nominal().t_s, 1000.5);
}

TEST(Filter, PositionFixUpdatePullsTowardTheFix) {
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(options(), kFrame, start);
  const UpdateReport r = f.on_position_fix(1000.0, Vec2(0.3, -0.2), Mat2::Identity() * 0.01, 1e-3);
  EXPECT_EQ(r.used, 2);
  EXPECT_NEAR(f.nominal().d_ne_m.x(), 0.3 * 0.25 / 0.26, 1e-6);
  EXPECT_TRUE(symmetric_positive_definite(f.covariance()));
}

TEST(Filter, TheProtectionLevelIsTheRayleighBoundOnTheMajorAxis) {
  // sigma_major = 2 m: HPL = sqrt(-2 ln 1e-4) * 2 = 8.585 m, whatever the minor axis.
  Mat2 c;
  c << 4.0, 0.0, 0.0, 1.0;
  EXPECT_NEAR(protection_level_m(c, 1e-4), std::sqrt(-2.0 * std::log(1e-4)) * 2.0, 1e-12);
  // Rotated by 30 deg: the same eigenvalues.
  const double a = 30.0 * kDegToRad;
  Mat2 r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  EXPECT_NEAR(protection_level_m(r * c * r.transpose(), 1e-4), protection_level_m(c, 1e-4), 1e-9);
}

TEST(Filter, TheStepsStatedHeadingSigmaIsTheHeadingProcessNoise) {
  FilterOptions o = options();
  o.discretization = Discretization::kExactStep;
  WnsGpsFilter stated(o, kFrame, FilterStart{});
  WnsGpsFilter own(o, kFrame, FilterStart{});
  StepEvent s = step(1, 0.5);
  own.on_step(s);
  s.heading_increment_sigma_rad = 0.01;
  stated.on_step(s);
  // The configured psd gives 1e-6 rad^2/s * 0.5 s; the step states (0.01 rad)^2.
  EXPECT_NEAR(stated.covariance()(kPsi, kPsi) - own.covariance()(kPsi, kPsi), 1e-4 - 0.5e-6, 1e-12);
}

TEST(Filter, APersistingStepLengthErrorDecaysWithItsCorrelationTime) {
  FilterOptions o = options();
  o.discretization = Discretization::kExactStep;
  o.noise.step_length_bias_sigma_m = 0.05;
  o.noise.step_length_correlation_s = 10.0;
  o.init_step_length_sigma_m = 0.05;
  WnsGpsFilter f(o, kFrame, FilterStart{});
  // In steady state the variance stays at sigma^2: dl_k = a dl_{k-1} + w, var(w) = sigma^2 (1 - a^2).
  for (int k = 1; k <= 40; ++k) f.on_step(step(static_cast<std::uint64_t>(k), 0.5 * k));
  EXPECT_NEAR(f.covariance()(kL, kL), 0.05 * 0.05, 1e-9);
}

TEST(Filter, GalileoGetsItsOwnClockStateThatTakesUpItsOffset) {
  FilterOptions o = options();
  o.init_clock_bias_sigma_m = 10.0;
  WnsGpsFilter f(o, kFrame, FilterStart{});
  // Six GPS satellites at clock 0 and three Galileo ones whose clock is 40 m later.
  for (int k = 0; k < 5; ++k) {
    GnssEpoch e = exact_epoch(0.0, Vec2::Zero(), 0.0, 6);
    GnssEpoch gal = exact_epoch(0.0, Vec2::Zero(), 40.0, 3);
    for (SatelliteMeasurement& s : gal.satellites) {
      s.system = 'E';
      e.satellites.push_back(s);
    }
    const UpdateReport r = f.on_epoch(e);
    EXPECT_EQ(r.rejected, 0) << k;
  }
  const FilterSnapshot snap = f.snapshot();
  ASSERT_EQ(snap.multipath_keys.size(), 1u);
  EXPECT_EQ(snap.multipath_keys[0], inter_system_bias_key('E'));
  EXPECT_NEAR(snap.multipath_m(0), 40.0, 0.5);  // augmented states are estimates added to the predicted range
  EXPECT_NEAR(f.nominal().clock_bias_m, 0.0, 0.5);
  EXPECT_LT(f.nominal().d_ne_m.norm(), 0.5);
}

TEST(Filter, RobustWeightingInflatesTheVarianceOfAnOutlyingRangeInsteadOfTakingItWhole) {
  FilterOptions o = options();
  o.init_clock_bias_sigma_m = 1.0;
  o.robust_weighting = true;
  WnsGpsFilter robust(o, kFrame, FilterStart{});
  o.robust_weighting = false;
  WnsGpsFilter plain(o, kFrame, FilterStart{});
  GnssEpoch e = exact_epoch(0.0, Vec2::Zero(), 0.0, 6);
  e.satellites[5].pseudorange_m += 5.0;  // about 3 sigma of its innovation: inside the gate
  const UpdateReport rr = robust.on_epoch(e);
  const UpdateReport rp = plain.on_epoch(e);
  EXPECT_EQ(rr.rejected, 0);
  EXPECT_EQ(rr.downweighted, 1);
  EXPECT_EQ(rp.downweighted, 0);
  EXPECT_LT(robust.nominal().d_ne_m.norm(), plain.nominal().d_ne_m.norm());
  EXPECT_GT(robust.covariance()(kDn, kDn) + robust.covariance()(kDe, kDe),
            plain.covariance()(kDn, kDn) + plain.covariance()(kDe, kDe));
}

namespace {

constexpr double kOneMillisecond_m = 299792.458;

// Two epochs 1 s apart, one step between: the second epoch's clock stepped by `jump_m`,
// or with `only_satellite` >= 0, that one satellite's pseudorange alone moved by it.
UpdateReport epoch_after_a_clock_step(WnsGpsFilter& f, double jump_m, int only_satellite = -1) {
  f.on_epoch(exact_epoch(1000.0, Vec2::Zero(), 100.0, 6));
  f.on_step(step(1, 1000.5));
  GnssEpoch e = exact_epoch(1001.0, Vec2(0.7, 0.0), only_satellite < 0 ? 100.0 + jump_m : 100.0, 6);
  if (only_satellite >= 0) e.satellites[static_cast<std::size_t>(only_satellite)].pseudorange_m += jump_m;
  return f.on_epoch(e);
}

}  // namespace

TEST(Filter, AReceiverClockStepIsTakenIntoTheClockBiasAndItsEpochIsUsed) {
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(options(), kFrame, start);
  const UpdateReport r = epoch_after_a_clock_step(f, kOneMillisecond_m);
  EXPECT_TRUE(r.clock_jump);
  EXPECT_NEAR(r.clock_jump_m, kOneMillisecond_m, 1.0);
  EXPECT_EQ(r.used, 6);
  EXPECT_EQ(r.rejected, 0);
  EXPECT_NEAR(f.nominal().clock_bias_m, 100.0 + kOneMillisecond_m, 0.5);
  EXPECT_LT((f.nominal().d_ne_m - Vec2(0.7, 0.0)).norm(), 0.3);
  // The next epoch, on the stepped clock, finds it where it is.
  f.on_step(step(2, 1001.5));
  const UpdateReport next = f.on_epoch(exact_epoch(1002.0, Vec2(1.4, 0.0), 100.0 + kOneMillisecond_m, 6));
  EXPECT_FALSE(next.clock_jump);
  EXPECT_EQ(next.used, 6);
  EXPECT_TRUE(symmetric_positive_definite(f.covariance()));
}

TEST(Filter, WithoutClockStepAbsorptionTheSteppedEpochIsRejectedWhole) {
  FilterOptions o = options();
  o.absorb_clock_jumps = false;
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(o, kFrame, start);
  const UpdateReport r = epoch_after_a_clock_step(f, kOneMillisecond_m);
  EXPECT_FALSE(r.clock_jump);
  EXPECT_EQ(r.used, 0);
  EXPECT_EQ(r.rejected, 6);
}

TEST(Filter, ASingleFaultySatelliteIsNotTakenForAClockStep) {
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(options(), kFrame, start);
  const UpdateReport r = epoch_after_a_clock_step(f, kOneMillisecond_m, 2);
  EXPECT_FALSE(r.clock_jump);
  EXPECT_EQ(r.used, 5);
  EXPECT_NEAR(f.nominal().clock_bias_m, 100.0, 1.0);
}

TEST(Filter, ForTheSmootherAClockStepIsANodeOfItsOwnAndTheClockBeforeItStaysPut) {
  FilterStart start;
  start.t_s = 1000.0;
  WnsGpsFilter f(options(), kFrame, start);
  MemorySmootherStore store;
  f.record_for_smoothing(&store);
  // Ten steps of 0.7 m north, an epoch a second; the clock steps by 1 ms at t = 1003.
  f.on_epoch(exact_epoch(1000.0, Vec2::Zero(), 100.0, 6));
  for (int k = 1; k <= 10; ++k) {
    const double t = 1000.0 + 0.5 * k;
    f.on_step(step(static_cast<std::uint64_t>(k), t));
    if (k % 2 == 0) {
      const double cb = t >= 1003.0 ? 100.0 + kOneMillisecond_m : 100.0;
      f.on_epoch(exact_epoch(t, Vec2(0.7 * k, 0.0), cb, 6));
    }
  }
  ASSERT_EQ(store.size(), 11u);  // ten steps and the clock step
  const SmoothedWalk walk = smooth_walk(store, f.node());
  ASSERT_TRUE(walk.ok) << walk.error;
  ASSERT_EQ(walk.nominal.size(), 12u);
  for (const WnsNominal& x : walk.nominal) {
    const double cb = x.t_s >= 1003.0 ? 100.0 + kOneMillisecond_m : 100.0;
    // The node before the step, at t = 1003 too, holds the clock before it.
    const bool before_step = &x == &walk.nominal[6];
    EXPECT_NEAR(x.clock_bias_m, before_step ? 100.0 : cb, 1.0) << x.t_s;
  }
}
