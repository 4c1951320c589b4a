// Appendix A and Sec. 4.2: the Fourier basis, the ray coefficients, ringing suppression.
#include "FourierBasis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace pss;

namespace
{
constexpr double Pi = 3.14159265358979323846;

double Reconstruct(double z, double zi, int m, bool lanczos = false)
{
  std::vector<double> a, b;
  FourierRayCoefficients(z, m, a, lanczos);
  FourierBasis(zi, m, b);
  return ReconstructVisibility(a, b.data());
}

// Mean absolute error of the reconstructed step over z in [0, 1] for blocker depths zi,
// excluding nothing (the jump included): the L1 norm converges as log(M) / M.
double StepL1Error(int m)
{
  double error = 0.0;
  int count = 0;
  for (double zi : { 0.2, 0.5, 0.8 })
  {
    for (int i = 0; i < 2000; ++i)
    {
      const double z = (i + 0.5) / 2000.0;
      const double exact = z < zi ? 1.0 : 0.0;
      error += std::abs(Reconstruct(z, zi, m) - exact);
      ++count;
    }
  }
  return error / count;
}
}

TEST(FourierBasis, SupportedCoefficientCounts)
{
  for (int m : { 8, 16, 32, 64 })
  {
    EXPECT_TRUE(IsSupportedCoefficientCount(m));
    std::vector<double> b;
    FourierBasis(0.3, m, b);
    EXPECT_EQ(b.size(), size_t(2 * m)); // M frequencies, a sine and a cosine each (Sec. 5)
  }
  for (int m : { 0, 4, 12, 128 })
  {
    EXPECT_FALSE(IsSupportedCoefficientCount(m));
  }
}

TEST(FourierBasis, FrequenciesAndValuesFollowAppendixA)
{
  EXPECT_DOUBLE_EQ(FourierFrequency(1), Pi);
  EXPECT_DOUBLE_EQ(FourierFrequency(3), 5 * Pi);
  std::vector<double> b, a;
  FourierBasis(0.3, 8, b);
  FourierRayCoefficients(0.7, 8, a);
  for (int k = 1; k <= 8; ++k)
  {
    const double c = Pi * (2 * k - 1);
    EXPECT_DOUBLE_EQ(b[2 * (k - 1)], std::sin(c * 0.3));
    EXPECT_DOUBLE_EQ(b[2 * (k - 1) + 1], std::cos(c * 0.3));
    EXPECT_DOUBLE_EQ(a[2 * (k - 1)], 2 * std::cos(c * 0.7) / c);
    EXPECT_DOUBLE_EQ(a[2 * (k - 1) + 1], -2 * std::sin(c * 0.7) / c);
  }
}

TEST(FourierBasis, DotProductIsTheSquareWaveSeries)
{
  // a . B = sum_k 2 sin(c_k (z_i - z)) / c_k: the series of a square wave of period 2.
  for (double z : { 0.1, 0.45, 0.9 })
  {
    for (double zi : { 0.05, 0.5, 0.95 })
    {
      double series = 0.5;
      for (int k = 1; k <= 16; ++k)
      {
        const double c = FourierFrequency(k);
        series += 2.0 * std::sin(c * (zi - z)) / c;
      }
      EXPECT_NEAR(Reconstruct(z, zi, 16), series, 1e-12);
    }
  }
}

TEST(FourierBasis, StepReconstructionConvergesAsMGrows)
{
  double previous = 1.0;
  for (int m : { 8, 16, 32, 64 })
  {
    const double error = StepL1Error(m);
    std::printf("M = %2d: mean |V_M - step| = %.5f\n", m, error);
    // Doubling M must cut the L1 error by at least 35% (log(2M)/2M over log(M)/M is <= 0.67).
    EXPECT_LT(error, 0.65 * previous) << "M = " << m;
    previous = error;
  }
  EXPECT_LT(previous, 0.01); // M = 64
}

TEST(FourierBasis, PointwiseErrorAwayFromTheJumpFallsLikeOneOverM)
{
  // 0.1 away from the jump the truncated series is within about 1/(pi^2 M 0.1) of the step.
  for (int m : { 8, 16, 32, 64 })
  {
    double worst = 0.0;
    for (int i = 0; i <= 100; ++i)
    {
      const double z = i / 100.0;
      const double zi = 0.5;
      if (std::abs(z - zi) < 0.1)
      {
        continue;
      }
      worst = std::max(worst, std::abs(Reconstruct(z, zi, m) - (z < zi ? 1.0 : 0.0)));
    }
    EXPECT_LT(worst, 1.0 / (Pi * Pi * m * 0.1) + 1e-9) << "M = " << m;
  }
}

TEST(FourierBasis, RingingSuppressionScalesAndClamps)
{
  // Sec. 4.2: 1.04 (V - 0.5) + 0.52 = 1.04 V, then a [0, 1] clamp.
  for (double v : { 0.05, 0.25, 0.5, 0.75, 0.9 })
  {
    EXPECT_NEAR(SuppressRinging(v), 1.04 * v, 1e-12);
  }
  EXPECT_DOUBLE_EQ(SuppressRinging(-0.08), 0.0);  // undershoot of a shadowed ray removed
  EXPECT_DOUBLE_EQ(SuppressRinging(0.97), 1.0);   // lit rays slightly below 1 pushed to 1
  EXPECT_DOUBLE_EQ(SuppressRinging(1.09), 1.0);
  // Without the switch only the clamp acts.
  EXPECT_DOUBLE_EQ(ClampVisibility(0.97, false), 0.97);
  EXPECT_DOUBLE_EQ(ClampVisibility(1.09, false), 1.0);
  EXPECT_DOUBLE_EQ(ClampVisibility(-0.08, false), 0.0);
  EXPECT_DOUBLE_EQ(ClampVisibility(0.5, true), 0.52); // the bias of docs/accuracy.md
}

TEST(FourierBasis, RingingSuppressionRemovesOvershootOfLitRays)
{
  // A lit ray just in front of a blocker overshoots 1 (Gibbs); suppression clamps it to 1 and
  // lifts a nearly-lit ray that undershoots: measured on the reconstructed step at M = 8.
  const int m = 8;
  double maxPlain = 0.0, maxSuppressed = 0.0;
  for (int i = 0; i < 100; ++i)
  {
    const double z = 0.2 + 0.3 * i / 100.0; // in front of the blocker at 0.5: exact V = 1
    maxPlain = std::max(maxPlain, std::abs(ClampVisibility(Reconstruct(z, 0.5, m), false) - 1.0));
    maxSuppressed =
      std::max(maxSuppressed, std::abs(ClampVisibility(Reconstruct(z, 0.5, m), true) - 1.0));
  }
  std::printf("lit side, M = 8: max error clamp only %.4f, with suppression %.4f\n", maxPlain,
    maxSuppressed);
  EXPECT_LT(maxSuppressed, maxPlain);
}

TEST(FourierBasis, LanczosFactorsRemoveTheGibbsRipple)
{
  // The plain series overshoots the step by about 9% at every M (Gibbs) and ripples by 2.5%
  // beyond 2/M of it; Lanczos' factors bring the overshoot near 1% and the ripple beyond 2/M
  // near 0.2%, for a ramp about twice as wide.
  constexpr double Pi = 3.14159265358979323846;
  for (int m : { 8, 16, 32, 64 })
  {
    EXPECT_DOUBLE_EQ(LanczosSigma(1, m), std::sin(Pi / (2 * m + 1)) / (Pi / (2 * m + 1)));
    double plainPeak = 0.0, smoothedPeak = 0.0, plain = 0.0, smoothed = 0.0;
    for (int i = 0; i <= 4000; ++i)
    {
      const double z = 0.05 + 0.9 * i / 4000.0;
      const double exact = z < 0.5 ? 1.0 : 0.0;
      const double vPlain = Reconstruct(z, 0.5, m), vSmoothed = Reconstruct(z, 0.5, m, true);
      plainPeak = std::max(plainPeak, vPlain - 1.0);
      smoothedPeak = std::max(smoothedPeak, vSmoothed - 1.0);
      if (std::abs(z - 0.5) >= 2.0 / m)
      {
        plain = std::max(plain, std::abs(vPlain - exact));
        smoothed = std::max(smoothed, std::abs(vSmoothed - exact));
      }
    }
    std::printf("M = %d: overshoot plain %.4f, Lanczos %.4f; ripple beyond 2/M plain %.4f, "
                "Lanczos %.4f\n", m, plainPeak, smoothedPeak, plain, smoothed);
    EXPECT_GT(plainPeak, 0.08) << m;
    EXPECT_LT(smoothedPeak, 0.015) << m;
    EXPECT_GT(plain, 0.02) << m;
    EXPECT_LT(smoothed, 0.0025) << m;
  }
}

TEST(FourierBasis, DepthOffsetLightsTheStretchInFrontOfABlocker)
{
  // Without the offset a ray point at the blocker's own depth reconstructs to 0.5 (the ramp
  // is centred on z_i): the surface a ray ends on darkens the ray's last stretch. The offset
  // moves the ramp behind the blocker by offset / M.
  for (int m : { 8, 16, 64 })
  {
    const double zi = 0.6;
    EXPECT_NEAR(Reconstruct(zi, zi, m, true), 0.5, 1e-9);
    EXPECT_DOUBLE_EQ(OffsetRayDepth(zi, m, 0.375), zi - 0.375 / m);
    const double lit = Reconstruct(OffsetRayDepth(zi, m, 0.375), zi, m, true);
    EXPECT_GT(lit, 0.75) << m;
    // Far behind the blocker the ray stays dark: the offset shifts the ramp only.
    EXPECT_LT(Reconstruct(OffsetRayDepth(zi + 4.0 / m, m, 0.375), zi, m, true), 0.02) << m;
  }
}
