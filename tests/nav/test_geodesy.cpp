#include "wns/nav/geodesy.hpp"

#include "eigen_test.hpp"

#include <gtest/gtest.h>

using namespace wns::nav;

// WGS-84 defining constants and derived radii: NIMA TR8350.2 (3rd ed.), Tables 3.1 and 3.3.
constexpr double kA = 6378137.0;
constexpr double kB = 6356752.3142;
constexpr double kE2 = 6.69437999014e-3;

TEST(Geodesy, EquatorAndPoleLieOnTheAxesAtTheSemiAxes) {
  EXPECT_MATRIX_NEAR(ecef_from_geodetic({0.0, 0.0, 0.0}), Vec3(kA, 0, 0), 1e-6);
  EXPECT_MATRIX_NEAR(ecef_from_geodetic({0.0, 90.0 * kDegToRad, 100.0}), Vec3(0, kA + 100.0, 0), 1e-6);
  EXPECT_MATRIX_NEAR(ecef_from_geodetic({90.0 * kDegToRad, 0.0, 0.0}), Vec3(0, 0, kB), 1e-3);
}

TEST(Geodesy, RadiiOfCurvatureMatchTheClosedForms) {
  EXPECT_NEAR(meridian_radius_m(0.0), kA * (1.0 - kE2), 1e-3);  // 6335439.327
  EXPECT_NEAR(prime_vertical_radius_m(0.0), kA, 1e-6);
  EXPECT_NEAR(meridian_radius_m(90.0 * kDegToRad), kA * kA / kB, 1e-2);  // 6399593.626
  const double lat = 37.6195 * kDegToRad;
  const double w = std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
  EXPECT_NEAR(prime_vertical_radius_m(lat), kA / w, 1e-6);
  EXPECT_NEAR(meridian_radius_m(lat), kA * (1.0 - kE2) / (w * w * w), 1e-5);
}

TEST(Geodesy, ClosedFormEcefAgreesAtAMidLatitudePoint) {
  // Hofmann-Wellenhof et al., GNSS (2008), eq. 2.(x) closed form: X = (N + h) cos L cos l, ...
  const Geodetic g{37.6195 * kDegToRad, 127.0586 * kDegToRad, 50.0};
  const double n = kA / std::sqrt(1.0 - kE2 * std::sin(g.lat_rad) * std::sin(g.lat_rad));
  const Vec3 expected((n + g.height_m) * std::cos(g.lat_rad) * std::cos(g.lon_rad),
                      (n + g.height_m) * std::cos(g.lat_rad) * std::sin(g.lon_rad),
                      (n * (1.0 - kE2) + g.height_m) * std::sin(g.lat_rad));
  EXPECT_MATRIX_NEAR(ecef_from_geodetic(g), expected, 1e-6);
}

TEST(Geodesy, GeodeticEcefRoundTripIsExactToAMicrometre) {
  for (double lat : {-60.0, 0.0, 35.1, 89.0}) {
    const Geodetic g{lat * kDegToRad, -122.08 * kDegToRad, -28.0};
    const Geodetic back = geodetic_from_ecef(ecef_from_geodetic(g));
    EXPECT_NEAR(back.lat_rad, g.lat_rad, 1e-13);
    EXPECT_NEAR(back.lon_rad, g.lon_rad, 1e-13);
    EXPECT_NEAR(back.height_m, g.height_m, 1e-6);
  }
}

TEST(Geodesy, MovedDistanceIsTheArcLengthNearTheStartPoint) {
  const LocalFrame frame({37.6195 * kDegToRad, 127.0586 * kDegToRad, 50.0});
  // 100 m north then east: the ECEF displacement is 100 m along the local axes to first order.
  const Vec3 r0 = frame.origin_ecef_m();
  EXPECT_NEAR((frame.ecef_from_moved(Vec2(100.0, 0.0)) - r0).norm(), 100.0, 1e-3);
  EXPECT_NEAR((frame.ecef_from_moved(Vec2(0.0, 100.0)) - r0).norm(), 100.0, 1e-3);
  const Vec2 d(123.4, -56.7);
  EXPECT_MATRIX_NEAR(frame.moved_from_geodetic(frame.geodetic_from_moved(d)), d, 1e-9);
}

TEST(Geodesy, MovedDistanceJacobianMatchesNumericalDifferentiation) {
  const LocalFrame frame({37.6195 * kDegToRad, 127.0586 * kDegToRad, 50.0});
  for (const Vec2& d : {Vec2(0, 0), Vec2(250.0, -80.0), Vec2(-400.0, 300.0)}) {
    const auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return frame.ecef_from_moved(Vec2(x)); };
    const Eigen::MatrixXd numeric = wns::test::numerical_jacobian(f, d, 0.5);
    EXPECT_MATRIX_NEAR(frame.d_ecef_d_moved(d), numeric, 1e-7);
  }
}
