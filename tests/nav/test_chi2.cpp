#include "wns/nav/chi2.hpp"

#include <gtest/gtest.h>

#include <cmath>

using wns::nav::chi2_1dof_threshold;
using wns::nav::chi2_2dof_threshold;
using wns::nav::chi2_quantile;
using wns::nav::normal_quantile;

// Reference values: Abramowitz & Stegun Table 26.1 / 26.8 (normal), and the
// chi-square table of NIST/SEMATECH e-Handbook 1.3.6.7.4.
TEST(NormalQuantile, MatchesTabulatedValues) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-9);
  EXPECT_NEAR(normal_quantile(0.9995), 3.290526731491926, 1e-9);
  EXPECT_NEAR(normal_quantile(0.01), -2.326347874040841, 1e-9);
}

TEST(ChiSquareGate, OneDegreeOfFreedomThresholdsMatchTheTable) {
  EXPECT_NEAR(chi2_1dof_threshold(0.05), 3.841, 1e-3);
  EXPECT_NEAR(chi2_1dof_threshold(0.001), 10.828, 1e-3);
}

TEST(ChiSquareGate, TwoDegreesOfFreedomThresholdsMatchTheTable) {
  EXPECT_NEAR(chi2_2dof_threshold(0.05), 5.991, 1e-3);
  EXPECT_NEAR(chi2_2dof_threshold(0.001), 13.816, 1e-3);
}

// Chi-square quantiles at 0.999 (tables): 10.828 (1), 13.816 (2), 20.515 (5), 29.588 (10).
TEST(ChiSquare, QuantilesOfAnyDegreesOfFreedomMatchTheTables) {
  EXPECT_NEAR(chi2_quantile(1, 0.999), 10.828, 0.001);
  EXPECT_NEAR(chi2_quantile(2, 0.999), 13.816, 0.001);
  EXPECT_NEAR(chi2_quantile(5, 0.999), 20.515, 0.25);
  EXPECT_NEAR(chi2_quantile(10, 0.999), 29.588, 0.25);
}
