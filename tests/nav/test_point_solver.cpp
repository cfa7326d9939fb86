// The uncombined point solver (point_solver.hpp) on synthetic epochs whose
// pseudoranges follow (S1) with the ionosphere of (S4): what the solver
// recovers tests every column of its design against the measurement model.
#include <wns/nav/point_solver.hpp>
#include <wns/nav/range_model.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace wns::nav {
namespace {

constexpr double kL2_hz = 1227.60e6;
constexpr double kL5_hz = 1176.45e6;

struct Truth {
  Vec3 r_ecef_m = ecef_from_geodetic(Geodetic{35.0 * kDegToRad, 137.0 * kDegToRad, 100.0});
  double clock_m = 1234.5;
  double l2_bias_m = -3.2;
  double l5_bias_m = 1.7;
  IonoVector q = IonoVector(0.3, 0.002, -0.001);
};

// Satellites at 20,200 km altitude spread over the sky seen from the truth.
std::vector<Vec3> sky(const Truth& t) {
  const Geodetic g = geodetic_from_ecef(t.r_ecef_m);
  const Eigen::Matrix3d ecef_from_ned = LocalFrame::ned_from_ecef_rotation(g).transpose();
  std::vector<Vec3> out;
  const double el_deg[] = {80, 55, 40, 30, 25, 20, 45, 60};
  for (int i = 0; i < 8; ++i) {
    const double az = (i * 47.0) * kDegToRad;
    const double el = el_deg[i] * kDegToRad;
    const Vec3 u_ned(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el));
    // Range along u to a sphere of radius 26,560 km.
    const Vec3 u = ecef_from_ned * u_ned;
    const double b = t.r_ecef_m.dot(u);
    const double range = -b + std::sqrt(b * b - t.r_ecef_m.squaredNorm() + 2.656e7 * 2.656e7);
    out.push_back(t.r_ecef_m + range * u);
  }
  return out;
}

// A model per satellite: K_i from elevation, g_i = [K_i, F d_N, F d_E] with made-up but fixed shapes.
PathModel model_of(std::size_t i, const LookAngle& look, std::size_t codes, double residual_sigma_m) {
  PathModel m;
  if (!look.located) {
    m.code_sigma_m.assign(codes, 10.0);
    return m;
  }
  const double f = 1.0 + 16.0 * std::pow(0.53 - look.elevation_rad / 3.14159265358979, 3.0);
  m.iono_ref_m = 3.0 * f;
  m.iono_shape = IonoVector(m.iono_ref_m, f * 800.0 * std::cos(look.azimuth_rad + 0.1 * i),
                            f * 800.0 * std::sin(look.azimuth_rad));
  m.iono_sigma_m = residual_sigma_m;
  m.common_sigma_m = 0.0;
  m.code_sigma_m.assign(codes, 0.3);
  return m;
}

// (S1) with (S4) and r_i = 0, no noise: the pseudoranges the solver should invert exactly.
std::vector<PointSatellite> epoch(const Truth& t, int bands) {
  std::vector<PointSatellite> out;
  const Geodetic g = geodetic_from_ecef(t.r_ecef_m);
  const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(g);
  int prn = 1;
  for (const Vec3& r_sat : sky(t)) {
    PointSatellite s;
    s.prn = prn++;
    s.r_sat_ecef_m = r_sat;
    const RangeGeometry rg = range_geometry(r_sat, t.r_ecef_m);
    const Vec3 u = ned * (r_sat - t.r_ecef_m).normalized();
    LookAngle look{true, -std::asin(u.z()), std::atan2(u.y(), u.x())};
    const PathModel m = model_of(out.size(), look, 1, 0.0);
    const double iono_m = m.iono_ref_m + m.iono_shape.dot(t.q);
    const double freqs[] = {kIonoReference_hz, kL2_hz, kL5_hz};
    const double biases[] = {0.0, t.l2_bias_m, t.l5_bias_m};
    for (int j = 0; j < bands; ++j) {
      const double k = std::pow(kIonoReference_hz / freqs[j], 2.0);
      PointCode c;
      c.frequency_hz = freqs[j];
      c.sat_clock_m = 10.0 * s.prn;
      c.band = j;
      c.band_rank = j;
      c.pseudorange_m = predicted_pseudorange_m(rg, t.clock_m + biases[j], c.sat_clock_m, k * iono_m);
      s.codes.push_back(c);
    }
    out.push_back(s);
  }
  return out;
}

PointSolution solve(const std::vector<PointSatellite>& sats, const IonoVector& q_sigma, double residual_sigma_m) {
  PointSolverOptions o;
  o.iono_parameter_sigma = q_sigma;
  const PathModelFn fn = [&](std::size_t i, const Geodetic&, const LookAngle& look) {
    return model_of(i, look, sats[i].codes.size(), residual_sigma_m);
  };
  return solve_point(sats, fn, Vec3::Zero(), o);
}

}  // namespace

TEST(PointSolver, ThreeBandsRecoverPositionClockBandBiasesAndTheIonosphereParameters) {
  const Truth t;
  // A wide prior on q: noise-free (S1) rows then determine every unknown exactly, which holds only when
  // the design's position, clock, band-bias and q columns are the derivatives of the model that made them.
  const PointSolution p = solve(epoch(t, 3), IonoVector::Constant(1e6), 0.01);
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_LT((p.r_ecef_m - t.r_ecef_m).norm(), 1e-3);
  EXPECT_NEAR(p.clock_bias_m(0), t.clock_m, 1e-3);
  ASSERT_EQ(p.band_biases.size(), 2u);
  EXPECT_NEAR(p.band_biases[0].bias_m, t.l2_bias_m, 1e-3);
  EXPECT_NEAR(p.band_biases[1].bias_m, t.l5_bias_m, 1e-3);
  for (int m = 0; m < kMaxIonoParameters; ++m) EXPECT_NEAR(p.iono_parameter(m), t.q(m), 1e-6 + 1e-4 * std::abs(t.q(m)));
  EXPECT_LT(p.chi2, 1e-6);
  // I_i = I_model + g^T q recovered per satellite.
  for (const PointSatelliteResult& s : p.satellites) EXPECT_TRUE(s.used);
}

TEST(PointSolver, ATightPriorHoldsTheIonosphereParametersAtZeroAndLeavesTheMisfitInTheResiduals) {
  const Truth t;
  const PointSolution wide = solve(epoch(t, 2), IonoVector::Constant(1e6), 0.01);
  const PointSolution tight = solve(epoch(t, 2), IonoVector::Constant(1e-9), 0.01);
  ASSERT_TRUE(wide.ok && tight.ok);
  EXPECT_LT(tight.iono_parameter.norm(), 1e-6);
  EXPECT_GT(tight.chi2, 100.0 * wide.chi2 + 1.0);
}

TEST(PointSolver, WithoutIonosphereParametersTheLayoutHasNone) {
  const Truth t;
  const PointSolution p = solve(epoch(t, 2), IonoVector::Zero(), 1.0);
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.iono_parameter_sigma.norm(), 0.0);
  EXPECT_EQ(p.iono_parameter.norm(), 0.0);
}

TEST(PointSolver, ANegativeIonosphereParameterSigmaIsRejectedByName) {
  PointSolverOptions o;
  o.iono_parameter_sigma(1) = -1.0;
  EXPECT_NE(validate(o).find("iono_parameter_sigma"), std::string::npos);
}

}  // namespace wns::nav
