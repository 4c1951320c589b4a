// The in-scattering evaluated at one pixel per f x f block and upsampled with the depth
// buffer (DepthAwareUpsampling.h): the taps, their weights, the taps a silhouette
// drops, and the pixels that evaluate their own ray.
#include "DepthAwareUpsampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

TEST(DepthAwareUpsampling, SizesAndSamplesCoverTheViewport)
{
  EXPECT_EQ(pss::LowResolutionSize(1920, 2), 960);
  EXPECT_EQ(pss::LowResolutionSize(1081, 2), 541);
  EXPECT_EQ(pss::LowResolutionSize(7, 1), 7);
  EXPECT_EQ(pss::SamplePixel(0, 2, 1920), 1);
  EXPECT_EQ(pss::SamplePixel(959, 2, 1920), 1919);
  EXPECT_EQ(pss::SamplePixel(540, 2, 1081), 1080); // the last block's centre clamped inside
  EXPECT_EQ(pss::SamplePixel(3, 1, 7), 3);
  EXPECT_EQ(pss::SamplePixel(1, 3, 10), 4);
}

TEST(DepthAwareUpsampling, WeightsAreAPartitionOfUnity)
{
  for (int factor = 1; factor <= 4; ++factor)
  {
    for (int size : { 9, 10, 31 })
    {
      const int low = pss::LowResolutionSize(size, factor);
      for (int y = 0; y < size; ++y)
      {
        for (int x = 0; x < size; ++x)
        {
          const pss::UpsamplingTaps t = pss::UpsamplingTapsOf(x, y, factor, low, low);
          double sum = 0.0;
          for (int j = 0; j < 2; ++j)
          {
            for (int i = 0; i < 2; ++i)
            {
              EXPECT_GE(t.Weight(i, j), 0.0);
              EXPECT_LE(t.Weight(i, j), 1.0);
              EXPECT_GE(t.X[i], 0);
              EXPECT_LT(t.X[i], low);
              EXPECT_GE(t.Y[j], 0);
              EXPECT_LT(t.Y[j], low);
              sum += t.Weight(i, j);
            }
          }
          EXPECT_NEAR(sum, 1.0, 1e-12);
        }
      }
    }
  }
}

TEST(DepthAwareUpsampling, ASamplePixelTakesItsTexelAlone)
{
  for (int factor = 1; factor <= 4; ++factor)
  {
    const int size = 40, low = pss::LowResolutionSize(size, factor);
    for (int q = 0; q < low; ++q)
    {
      const int p = pss::SamplePixel(q, factor, size);
      if (p != q * factor + factor / 2)
      {
        continue; // clamped at the border
      }
      const pss::UpsamplingTaps t = pss::UpsamplingTapsOf(p, p, factor, low, low);
      EXPECT_EQ(t.X[0], q);
      EXPECT_EQ(t.Y[0], q);
      EXPECT_DOUBLE_EQ(t.Weight(0, 0), 1.0);
    }
  }
}

// Bilinear taps reproduce a linear function of the pixel (inside the texels' samples), so a
// smooth in-scattering loses only its curvature.
TEST(DepthAwareUpsampling, ALinearFunctionIsReproduced)
{
  const int factor = 2, width = 64, height = 36;
  const int lw = pss::LowResolutionSize(width, factor), lh = pss::LowResolutionSize(height, factor);
  auto f = [](double x, double y) { return 0.3 + 0.01 * x - 0.02 * y; };
  std::vector<double> low(size_t(lw) * lh);
  for (int q = 0; q < lh; ++q)
  {
    for (int p = 0; p < lw; ++p)
    {
      low[size_t(q) * lw + p] =
        f(pss::SamplePixel(p, factor, width), pss::SamplePixel(q, factor, height));
    }
  }
  for (int y = 1; y < height - 1; ++y)
  {
    for (int x = 1; x < width - 1; ++x)
    {
      const pss::UpsamplingTaps t = pss::UpsamplingTapsOf(x, y, factor, lw, lh);
      const double taps[4] = { low[size_t(t.Y[0]) * lw + t.X[0]], low[size_t(t.Y[0]) * lw + t.X[1]],
        low[size_t(t.Y[1]) * lw + t.X[0]], low[size_t(t.Y[1]) * lw + t.X[1]] };
      const double flat[4] = { 5.0, 5.0, 5.0, 5.0 };
      double w[4];
      ASSERT_TRUE(pss::DepthAwareWeights(t, 0.1, 5.0, flat, w));
      EXPECT_NEAR(pss::UpsampledValue(w, taps), f(x, y), 1e-12) << x << " " << y;
    }
  }
}

TEST(DepthAwareUpsampling, ASilhouetteKeepsTheTapsOnThePixelsSide)
{
  const int factor = 2, low = 8;
  const pss::UpsamplingTaps t = pss::UpsamplingTapsOf(4, 4, factor, low, low); // between samples
  ASSERT_DOUBLE_EQ(t.Fx, 0.5);
  ASSERT_DOUBLE_EQ(t.Fy, 0.5);
  const double sigma = 0.1;
  double w[4];
  const double flat[4] = { 10.0, 10.0, 10.0, 10.0 };
  ASSERT_TRUE(pss::DepthAwareWeights(t, sigma, 10.0, flat, w));
  for (double v : w)
  {
    EXPECT_DOUBLE_EQ(v, 0.25);
  }
  // A slope of 0.01 per tap: within the tolerance (optical depth 0.001 to the pixel).
  const double slope[4] = { 9.99, 10.0, 10.0, 10.01 };
  ASSERT_TRUE(pss::DepthAwareWeights(t, sigma, 10.0, slope, w));
  EXPECT_DOUBLE_EQ(w[3], 0.25);
  // A tree (s 10) before the ground (s 40), optical depth 3 between them: each side's pixel
  // blends its own side's taps only.
  const double edge[4] = { 10.0, 40.0, 10.0, 40.0 };
  const double values[4] = { 1.0, 7.0, 3.0, 9.0 };
  ASSERT_TRUE(pss::DepthAwareWeights(t, sigma, 10.0, edge, w));
  EXPECT_DOUBLE_EQ(w[0], 0.5);
  EXPECT_DOUBLE_EQ(w[1], 0.0);
  EXPECT_DOUBLE_EQ(pss::UpsampledValue(w, values), 2.0);
  ASSERT_TRUE(pss::DepthAwareWeights(t, sigma, 40.0, edge, w));
  EXPECT_DOUBLE_EQ(pss::UpsampledValue(w, values), 8.0);
  // The same jump in a medium 1000 times thinner changes the in-scattering by at most
  // 1 - exp(-0.003): every tap is kept.
  ASSERT_TRUE(pss::DepthAwareWeights(t, sigma * 1e-3, 10.0, edge, w));
  EXPECT_DOUBLE_EQ(w[1], 0.25);
  // Exactly at the tolerance, and just beyond it.
  const double at = pss::UpsamplingOpticalDepthTolerance / sigma;
  const double near[4] = { 10.0 + 0.999 * at, 50.0, 50.0, 50.0 };
  const double far[4] = { 10.0 + 1.001 * at, 50.0, 50.0, 50.0 };
  EXPECT_TRUE(pss::DepthAwareWeights(t, sigma, 10.0, near, w));
  EXPECT_FALSE(pss::DepthAwareWeights(t, sigma, 10.0, far, w));
}

TEST(DepthAwareUpsampling, AFeatureThinnerThanTheBlockEvaluatesItsOwnRay)
{
  const int factor = 2, low = 8;
  const pss::UpsamplingTaps t = pss::UpsamplingTapsOf(4, 5, factor, low, low); // between two
  ASSERT_DOUBLE_EQ(t.Fx, 0.5);
  ASSERT_DOUBLE_EQ(t.Fy, 0.0);
  // A trunk one pixel wide at s 10, the taps on either side on the ground at s 40.
  const double ground[4] = { 40.0, 40.0, 10.0, 10.0 }; // the row above has zero weight
  double w[4] = { 1.0, 1.0, 1.0, 1.0 };
  EXPECT_FALSE(pss::DepthAwareWeights(t, 0.1, 10.0, ground, w));
  for (double v : w)
  {
    EXPECT_EQ(v, 0.0);
  }
}

TEST(DepthAwareUpsampling, TapsOfZeroWeightDoNotCount)
{
  const int factor = 2, low = 8;
  const pss::UpsamplingTaps t = pss::UpsamplingTapsOf(5, 5, factor, low, low); // texel 2's sample
  ASSERT_DOUBLE_EQ(t.Weight(0, 0), 1.0);
  const double edge[4] = { 10.0, 40.0, 40.0, 40.0 };
  double w[4];
  ASSERT_TRUE(pss::DepthAwareWeights(t, 0.1, 10.0, edge, w));
  EXPECT_DOUBLE_EQ(pss::UpsampledValue(w, edge), 10.0);
}
