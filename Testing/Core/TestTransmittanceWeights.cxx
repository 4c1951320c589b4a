// Eq. 3, Sec. 5 (normalised prefix sums) and Sec. 6.1 (the constant-growth model).
#include "ScatteringPhysics.h"
#include "TransmittanceWeights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pss;

TEST(TransmittanceWeights, WeightsSumToTheClosedForm)
{
  for (double sigma : { 0.0, 1e-12, 1e-6, 0.1, 1.0, 37.0, 1e4 })
  {
    for (double delta : { 1e-6, 0.01, 1.0 })
    {
      for (int n : { 1, 10, 1000 })
      {
        double sum = 0.0;
        for (int i = 0; i < n; ++i)
        {
          sum += TransmittanceWeight(i, delta, sigma);
        }
        const double closed = TransmittanceWeightSum(n, delta, sigma);
        EXPECT_NEAR(sum, closed, 1e-12 + 1e-11 * closed)
          << "sigma " << sigma << " delta " << delta << " n " << n;
        EXPECT_TRUE(std::isfinite(sum));
      }
    }
  }
}

TEST(TransmittanceWeights, SmallOpticalDepthKeepsPrecision)
{
  // 1 - exp(-x) computed naively loses all digits at x = 1e-12; expm1 keeps them.
  EXPECT_NEAR(TransmittanceWeight(0, 1e-6, 1e-6) / 1e-12, 1.0, 1e-9);
  EXPECT_NEAR(OneMinusExp(1e-15) / 1e-15, 1.0, 1e-12);
}

TEST(TransmittanceWeights, AnalyticWeightIntegral)
{
  // Sec. 5: sum_i T(i, Delta) = sigma_t Integral_0^(s Delta) exp(-sigma_t t) dt.
  for (double sigma : { 1e-3, 0.5, 20.0 })
  {
    EXPECT_NEAR(sigma * TransmittanceIntegral(sigma, 3.0), TransmittanceWeightSum(30, 0.1, sigma),
      1e-12);
  }
  // sigma_t -> 0: the integral tends to s, continuously.
  EXPECT_DOUBLE_EQ(TransmittanceIntegral(0.0, 2.5), 2.5);
  EXPECT_NEAR(TransmittanceIntegral(1e-9, 2.5), 2.5, 1e-8);
  EXPECT_NEAR(TransmittanceIntegral(1e-7, 2.5), 2.5 * (1 - 0.5 * 2.5e-7), 1e-12);
  EXPECT_NEAR(TransmittanceIntegral(1e4, 2.5), 1e-4, 1e-16);
}

TEST(TransmittanceWeights, RunningNormalisedSumIsTheWeightedAverage)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double sigma : { 1e-3, 0.7, 12.0 })
  {
    const int n = 200;
    const double delta = 0.05;
    std::vector<double> b(n);
    for (auto& v : b)
    {
      v = u(rng);
    }
    double running = 0.0, weighted = 0.0, weights = 0.0;
    for (int i = 0; i < n; ++i)
    {
      running += (b[i] - running) * NormalisedTexelShare(0.0, i * delta, (i + 1) * delta, sigma);
      weighted += b[i] * TransmittanceWeight(i, delta, sigma);
      weights += TransmittanceWeight(i, delta, sigma);
      ASSERT_NEAR(running, weighted / weights, 1e-12) << "sigma " << sigma << " texel " << i;
    }
  }
}

TEST(TransmittanceWeights, NormalisedSumLimits)
{
  // sigma_t = 0: a plain average, no 0/0.
  double avg = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    avg += (double(i) - avg) * NormalisedTexelShare(0.0, i, i + 1, 0.0);
  }
  EXPECT_DOUBLE_EQ(avg, 1.5);
  EXPECT_NEAR(NormalisedTexelShare(0.0, 3.0, 4.0, 1e-14), 0.25, 1e-12);
  // Huge optical depth: the first texel holds all the weight; later texels none.
  EXPECT_DOUBLE_EQ(NormalisedTexelShare(0.0, 0.0, 1.0, 1e4), 1.0);
  EXPECT_EQ(NormalisedTexelShare(0.0, 1.0, 2.0, 1e4), 0.0);
  // Relative to a region start: the same shares as a row starting there.
  EXPECT_NEAR(NormalisedTexelShare(5.0, 6.0, 7.0, 0.3), NormalisedTexelShare(0.0, 1.0, 2.0, 0.3),
    1e-15);
  EXPECT_DOUBLE_EQ(NormalisedTexelShare(2.0, 2.0, 2.0, 1.0), 1.0); // empty segment
}

TEST(TransmittanceWeights, GrowthModelWithUnitFactorIsEquationThree)
{
  for (int i : { 0, 1, 5, 40 })
  {
    EXPECT_NEAR(GrowthModelWeight(i, 0.1, 1.0, 0.8), TransmittanceWeight(i, 0.1, 0.8), 1e-15);
  }
  const auto t = GrowthModelTexelBoundaries(4, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(t[4], 15.0); // 1 + 2 + 4 + 8
  EXPECT_DOUBLE_EQ(GrowthFactorFromTexelCentres(0.5, 2.0, 5.0), 2.0);
  // The growth model's weights also sum to the closed form over its own boundaries.
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    sum += GrowthModelWeight(i, 1.0, 2.0, 0.1);
  }
  EXPECT_NEAR(sum, OneMinusExp(0.1 * 15.0), 1e-14);
}

TEST(ScatteringPhysics, HenyeyGreensteinIsNormalisedAndReducesToIsotropic)
{
  constexpr double Pi = 3.14159265358979323846;
  for (double g : { -0.7, -0.2, 0.0, 0.3, 0.9 })
  {
    // Integral over the sphere: 2 pi Integral_-1^1 f(mu) dmu (midpoint rule in mu).
    const int n = 200000;
    double integral = 0.0;
    for (int i = 0; i < n; ++i)
    {
      integral += HenyeyGreensteinPhase(g, -1.0 + (i + 0.5) * 2.0 / n);
    }
    integral *= 2.0 * Pi * 2.0 / n;
    EXPECT_NEAR(integral, 1.0, 1e-4) << "g = " << g;
  }
  EXPECT_NEAR(HenyeyGreensteinPhase(0.0, 0.3), IsotropicPhase(), 1e-15);
  // g > 0 is brightest when the camera looks into the light (cos = 1 by our convention).
  EXPECT_GT(HenyeyGreensteinPhase(0.5, 1.0), HenyeyGreensteinPhase(0.5, -1.0));
  EXPECT_TRUE(std::isfinite(HenyeyGreensteinPhase(1.0, 1.0))); // g clamped below 1
}

TEST(ScatteringPhysics, UnshadowedClosedForm)
{
  EXPECT_NEAR(UnshadowedScatteredFraction(0.8, 0.5, 2.0), 0.8 * (1 - std::exp(-1.0)), 1e-15);
  EXPECT_EQ(UnshadowedScatteredFraction(0.8, 0.0, 2.0), 0.0);
  EXPECT_NEAR(UnshadowedScatteredFraction(1.0, 1e4, 2.0), 1.0, 1e-15);
  EXPECT_NEAR(SegmentScatteringWeight(0.5, 1.0, 3.0), std::exp(-0.5) - std::exp(-1.5), 1e-15);
}
