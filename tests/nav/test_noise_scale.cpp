// noise_scale.hpp (N1)-(N2): the factor on a measurement kind's nominal variance, learned from innovations.
#include <wns/nav/noise_scale.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace wns::nav {
namespace {

// Samples of a filter whose true noise is alpha_true R0: nu ~ N(0, h P h' + alpha_true R0), with h P h' up
// to twice the noise and R0 from 0.5 to 2 (the elevation weighting).
void add_samples(NoiseScale& s, double alpha_true, int count, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01;
  for (int k = 0; k < count; ++k) {
    const double r0 = 0.5 + 1.5 * u01(rng);
    const double hph = 2.0 * alpha_true * r0 * u01(rng);
    s.add(std::sqrt(hph + alpha_true * r0) * n01(rng), hph, r0);
  }
}

NoiseScale with_window(int window) {
  NoiseScaleOptions o;
  o.window = window;
  return NoiseScale(o);
}

void settle(NoiseScale& s) {
  for (int k = 0; k < 20; ++k) s.refresh();
}

// (N1) against the chi-square density integrated numerically (Simpson on u = t^2, where the 1-dof density
// f(u) du = 2 phi(t) dt has no singularity).
TEST(NoiseScale, TheCappedChiSquareMeanIsTheIntegralOfItsDensity) {
  for (double c : {1.5, 4.0, 10.827566, 30.0}) {
    const int n = 20000;
    const double t_end = std::sqrt(c);
    const double h = t_end / n;
    double integral = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double t = i * h;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      integral += w * t * t * 2.0 * std::exp(-0.5 * t * t) / std::sqrt(2.0 * M_PI);
    }
    integral *= h / 3.0;
    const double tail = std::erfc(t_end / std::sqrt(2.0));  // P(u > c)
    EXPECT_NEAR(capped_chi2_1dof_mean(c), integral + c * tail, 1e-9) << "c " << c;
  }
  EXPECT_NEAR(capped_chi2_1dof_mean(1e3), 1.0, 1e-12);
}

TEST(NoiseScale, RecoversTheTrueFactorFromInnovations) {
  for (double alpha_true : {0.04, 1.0, 6.0}) {
    NoiseScale s = with_window(2000);
    std::mt19937_64 rng(7);
    add_samples(s, alpha_true, 2000, rng);
    settle(s);
    // The estimate's relative sigma is about sqrt(2 / 2000) = 3%.
    EXPECT_NEAR(s.scale() / alpha_true, 1.0, 0.10) << "alpha " << alpha_true;
    EXPECT_FALSE(s.at_limit());
  }
}

TEST(NoiseScale, KeepsTheNominalUntilItHasEnoughSamples) {
  NoiseScaleOptions o;
  o.min_samples = 20;
  NoiseScale s(o);
  for (int k = 0; k < 19; ++k) s.add(10.0, 0.0, 1.0);
  s.refresh();
  EXPECT_EQ(s.scale(), 1.0);
  s.add(10.0, 0.0, 1.0);
  s.refresh();
  EXPECT_GT(s.scale(), 5.0);
}

TEST(NoiseScale, FollowsTheLastWindowOfSamples) {
  NoiseScale s = with_window(500);
  std::mt19937_64 rng(11);
  add_samples(s, 0.25, 500, rng);
  settle(s);
  EXPECT_NEAR(s.scale(), 0.25, 0.04);
  add_samples(s, 4.0, 500, rng);
  settle(s);
  EXPECT_NEAR(s.scale(), 4.0, 0.6);
  EXPECT_EQ(s.samples(), 500);
}

// A fault's u is capped at c: with h P h' = 0 (equal weights), 2% of samples 1000 sigma off leave
// alpha = 0.98 E / (E - 0.02 c) = 1.25 (E = E[min(u, c)]), where an uncapped mean would take it to 2e4.
TEST(NoiseScale, AFaultMovesTheFactorByABoundedAmount) {
  NoiseScale s = with_window(2000);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  for (int k = 0; k < 2000; ++k) s.add(k % 50 == 0 ? 1000.0 : n01(rng), 0.0, 1.0);
  settle(s);
  EXPECT_GT(s.scale(), 1.1);
  EXPECT_LT(s.scale(), 1.4);
}

// Samples whose innovation is mostly the state's uncertainty (h P h' = 100 R0), here with that uncertainty
// understated threefold, weigh about 1/100 each: alpha stays near the truth the others give.
TEST(NoiseScale, SamplesDominatedByTheStateWeighLittle) {
  NoiseScale s = with_window(2000);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  add_samples(s, 1.0, 1000, rng);
  for (int k = 0; k < 1000; ++k) s.add(std::sqrt(300.0) * n01(rng), 100.0, 1.0);
  settle(s);
  EXPECT_NEAR(s.scale(), 1.0, 0.15);
}

TEST(NoiseScale, StopsAtItsFloor) {
  NoiseScaleOptions o;
  o.min_scale = 1.0;
  NoiseScale s(o);
  std::mt19937_64 rng(9);
  add_samples(s, 0.25, 300, rng);
  settle(s);
  EXPECT_EQ(s.scale(), 1.0);
  EXPECT_TRUE(s.at_limit());
}

TEST(NoiseScale, ValidateNamesTheField) {
  NoiseScaleOptions o;
  EXPECT_EQ(validate(o), "");
  o.min_samples = o.window + 1;
  EXPECT_NE(validate(o).find("min_samples"), std::string::npos);
  o = NoiseScaleOptions{};
  o.cap = 0.5;
  EXPECT_NE(validate(o).find("cap"), std::string::npos);
  o = NoiseScaleOptions{};
  o.max_scale = o.min_scale;
  EXPECT_NE(validate(o).find("max_scale"), std::string::npos);
  o = NoiseScaleOptions{};
  o.window = 0;
  EXPECT_NE(validate(o).find("window"), std::string::npos);
}

}  // namespace
}  // namespace wns::nav
