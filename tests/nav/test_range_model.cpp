#include "wns/nav/measurement_model.hpp"
#include "wns/nav/range_model.hpp"

#include "eigen_test.hpp"

#include <gtest/gtest.h>

using namespace wns::nav;

namespace {
const LocalFrame kFrame({37.6195 * kDegToRad, 127.0586 * kDegToRad, 50.0});

SatelliteMeasurement satellite(const Vec3& r) {
  SatelliteMeasurement s;
  s.prn = 7;
  s.r_sat_ecef_m = r;
  s.v_sat_ecef_mps = Vec3(1200.0, -2500.0, 900.0);
  return s;
}

// A GPS-like satellite 20,200 km above the start point, towards azimuth 110, elevation 40 deg.
Vec3 sky_point() {
  return kFrame.origin_ecef_m() + 2.3e7 * direction_ecef(kFrame.origin(), 110.0 * kDegToRad, 40.0 * kDegToRad);
}

WnsNominal nominal() {
  WnsNominal x;
  x.d_ne_m = Vec2(120.0, -35.0);
  x.v_ne_mps = Vec2(0.9, 1.1);
  x.heading_rad = 0.8;
  x.clock_bias_m = 1234.5;
  x.clock_drift_mps = 0.7;
  x.step_duration_s = 0.5;
  return x;
}

// The nominal a given error state x describes (nominal = truth + x).
WnsNominal perturbed(const WnsNominal& base, const Eigen::VectorXd& x) {
  WnsNominal n = base;
  n.d_ne_m += x.segment<2>(kDn);
  n.v_ne_mps += x.segment<2>(kVn);
  n.clock_bias_m += x(kCb);
  n.clock_drift_mps += x(kCd);
  return n;
}
}  // namespace

TEST(RangeModel, SagnacCorrectionMatchesTheFirstOrderFormula) {
  // IS-GPS-200 20.3.3.4.3.4 / RTKLIB geodist(): rho = |rs - rr| + we (xs yr - ys xr) / c.
  const Vec3 r_user = kFrame.origin_ecef_m();
  const Vec3 r_sat = sky_point();
  const RangeGeometry g = range_geometry(r_sat, r_user);
  const double first_order = (r_sat - r_user).norm() + kEarthRotation_radps *
                                                           (r_sat.x() * r_user.y() - r_sat.y() * r_user.x()) /
                                                           kSpeedOfLight_mps;
  EXPECT_NEAR(g.range_m, first_order, 1e-3);
  EXPECT_GT(std::abs(g.range_m - (r_sat - r_user).norm()), 1.0);  // the effect is tens of metres here
  EXPECT_NEAR(g.los_sat_to_user.norm(), 1.0, 1e-12);
}

TEST(RangeModel, ElevationOfASatelliteBuiltAtFortyDegreesIsForty) {
  EXPECT_NEAR(elevation_rad(sky_point(), kFrame.origin_ecef_m()) * kRadToDeg, 40.0, 1e-9);
}

TEST(MeasurementModel, PseudorangeRowMatchesNumericalDifferentiation) {
  const WnsNominal base = nominal();
  const SatelliteMeasurement sat = satellite(sky_point());
  for (double dt : {0.0, 0.37, -0.21}) {
    const auto rho = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      const EpochPoint p = epoch_point(kFrame, perturbed(base, x), dt, dt);
      return Eigen::VectorXd::Constant(1, pseudorange_measurement(p, sat).predicted);
    };
    const Eigen::MatrixXd numeric = wns::test::numerical_jacobian(rho, Eigen::VectorXd::Zero(kStateSize), 0.01);
    const LinearizedMeasurement m = pseudorange_measurement(epoch_point(kFrame, base, dt, dt), sat);
    EXPECT_MATRIX_NEAR(Eigen::MatrixXd(m.h), numeric, 1e-6);
  }
}

TEST(MeasurementModel, PseudorangeRateRowMatchesNumericalDifferentiation) {
  const WnsNominal base = nominal();
  const SatelliteMeasurement sat = satellite(sky_point());
  const auto rate = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    const WnsNominal n = perturbed(base, x);
    // Only the velocity and drift enter the rate row; the position is held.
    WnsNominal at_base_position = n;
    at_base_position.d_ne_m = base.d_ne_m;
    const EpochPoint p = epoch_point(kFrame, at_base_position, 0.0, 0.0);
    return Eigen::VectorXd::Constant(1, pseudorange_rate_measurement(p, at_base_position, sat).predicted);
  };
  const Eigen::MatrixXd numeric = wns::test::numerical_jacobian(rate, Eigen::VectorXd::Zero(kStateSize), 0.01);
  const LinearizedMeasurement m = pseudorange_rate_measurement(epoch_point(kFrame, base, 0.0, 0.0), base, sat);
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(m.h), numeric, 1e-7);
}

TEST(MeasurementModel, PhaseDifferenceRowMatchesNumericalDifferentiationInTheStateAndTheClone) {
  const WnsNominal base = nominal();
  PhaseDifference d;
  d.r_sat_ecef_m = sky_point();
  d.r_sat_before_ecef_m = sky_point() + Vec3(-1500.0, 2800.0, -700.0);  // a second earlier along its orbit
  d.sat_clock_m = 3.0;
  d.sat_clock_before_m = 2.5;
  const Vec2 clone(118.9, -36.2);
  for (double dt : {0.0, 0.37, -0.21}) {
    // Over the 9 states and the clone's two: (P1) of measurement_model.hpp.
    const auto dphi = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      const EpochPoint p = epoch_point(kFrame, perturbed(base, x.head(kStateSize)), dt, dt);
      return Eigen::VectorXd::Constant(1, phase_difference_measurement(kFrame, p, clone + x.tail<2>(), d).predicted);
    };
    const Eigen::MatrixXd numeric = wns::test::numerical_jacobian(dphi, Eigen::VectorXd::Zero(kStateSize + 2), 0.01);
    const PhaseDifferenceRow row = phase_difference_measurement(kFrame, epoch_point(kFrame, base, dt, dt), clone, d);
    Eigen::MatrixXd analytic(1, kStateSize + 2);
    analytic << row.h, row.h_clone;
    EXPECT_MATRIX_NEAR(analytic, numeric, 1e-6);
    EXPECT_EQ(row.h(kCb), 0.0) << "the receiver clock's change is differenced away, not estimated";
  }
  // The prediction: the two ranges and the satellite clock's change.
  const EpochPoint p = epoch_point(kFrame, base, 0.0, 0.0);
  const double expected = range_geometry(d.r_sat_ecef_m, p.r_ecef_m).range_m -
                          range_geometry(d.r_sat_before_ecef_m, kFrame.ecef_from_moved(clone)).range_m - 0.5;
  EXPECT_NEAR(phase_difference_measurement(kFrame, p, clone, d).predicted, expected, 1e-9);
}
