// Min-max mipmap ray marching (Chen et al. 2011) over the rectified map (MinMaxHierarchy.h):
// the hierarchy as the GPU builds it, and its march equal to the brute force.
#include "MinMaxHierarchy.h"
#include "ScatteringOracle.h"
#include "TransmittanceWeights.h"

#include <gtest/gtest.h>

#include <random>

namespace
{
pss::OracleRay Ray(int columns, double delta, double hit, double depth, double start = 0.0)
{
  pss::OracleRay ray;
  ray.Row = 0.5;
  ray.HitColumn = hit;
  ray.Depth = depth;
  ray.StartColumn = start;
  ray.Boundaries = pss::UniformTexelBoundaries(columns, delta);
  const double origin = start * delta;
  for (double& b : ray.Boundaries)
  {
    b -= origin; // measured from the ray's start
  }
  ray.HitDistance = (hit - start) * delta;
  return ray;
}
}

TEST(MinMaxHierarchy, LayoutHoldsEveryLevel)
{
  EXPECT_EQ(pss::MinMaxLevelCount(1), 1);
  EXPECT_EQ(pss::MinMaxLevelCount(2), 2);
  EXPECT_EQ(pss::MinMaxLevelCount(1024), 11);
  EXPECT_EQ(pss::MinMaxLevelCount(1000), 11);
  EXPECT_EQ(pss::MinMaxLevelOffset(1000, 1), 1000);
  EXPECT_EQ(pss::MinMaxLevelOffset(1000, 2), 1500);
  EXPECT_EQ(pss::MinMaxRowWidth(1024), 2047);
  EXPECT_LT(pss::MinMaxRowWidth(1000), 2 * 1000 + 11);
}

TEST(MinMaxHierarchy, NodesAreTheMinimumAndMaximumOfTheirColumns)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<float> depth(0.0f, 1.0f);
  pss::RectifiedShadowMap map(37, 3);
  for (float& d : map.Depth)
  {
    d = depth(random);
  }
  const pss::MinMaxHierarchy tree = pss::BuildMinMaxHierarchy(map);
  for (int row = 0; row < map.Rows; ++row)
  {
    for (int level = 0; level < pss::MinMaxLevelCount(map.Columns); ++level)
    {
      for (int node = 0; node << level < map.Columns; ++node)
      {
        float lo = 2.0f, hi = -1.0f;
        for (int i = node << level; i < std::min((node + 1) << level, map.Columns); ++i)
        {
          lo = std::min(lo, map.At(i, row));
          hi = std::max(hi, map.At(i, row));
        }
        ASSERT_EQ(tree.At(node, level, row).x, lo);
        ASSERT_EQ(tree.At(node, level, row).y, hi);
      }
    }
  }
}

TEST(MinMaxHierarchy, MarchEqualsTheBruteForce)
{
  // Random blockers in runs (shadow edges), every ray depth, hit and start, thin and thick
  // media: the hierarchy's march against ScatteringOracle MarchRay.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int columns : { 1, 2, 7, 64, 300 })
  {
    pss::RectifiedShadowMap map(columns, 1);
    float value = 1.0f;
    for (int i = 0; i < columns; ++i)
    {
      if (unit(random) < 0.1)
      {
        value = unit(random) < 0.3 ? 1.0f : float(unit(random));
      }
      map.At(i, 0) = value;
    }
    const pss::MinMaxHierarchy tree = pss::BuildMinMaxHierarchy(map);
    for (int trial = 0; trial < 200; ++trial)
    {
      const double start = trial % 3 == 0 ? unit(random) * columns * 0.5 : 0.0;
      const double hit = start + unit(random) * (columns - start);
      const double z = unit(random);
      const double sigma = trial % 2 ? 0.01 : 2.0;
      const pss::OracleRay ray = Ray(columns, 0.37, hit, z, start);
      const pss::MinMaxMarch march = pss::MarchRayMinMax(tree, ray, sigma);
      ASSERT_NEAR(march.Fraction, pss::MarchRay(map, ray, sigma), 1e-12)
        << columns << " columns, hit " << hit << ", z " << z << ", start " << start;
      ASSERT_LE(march.Steps, 2 * columns + 2);
    }
  }
}

TEST(MinMaxHierarchy, StepsFollowTheEdgesNotTheColumns)
{
  // One blocker over columns [400, 500) of 1024: a ray below it (lit everywhere) takes one
  // step (the root); a ray in its shadow about two per level around each of its two edges.
  pss::RectifiedShadowMap map(1024, 1);
  for (int i = 400; i < 500; ++i)
  {
    map.At(i, 0) = 0.3f;
  }
  const pss::MinMaxHierarchy tree = pss::BuildMinMaxHierarchy(map);
  EXPECT_EQ(pss::MarchRayMinMax(tree, Ray(1024, 0.1, 1024.0, 0.2), 0.05).Steps, 1);
  const pss::MinMaxMarch shadowed = pss::MarchRayMinMax(tree, Ray(1024, 0.1, 1024.0, 0.5), 0.05);
  EXPECT_LE(shadowed.Steps, 4 * pss::MinMaxLevelCount(1024));
  std::printf("a ray crossing one shadow: %d steps over 1024 columns\n", shadowed.Steps);
  EXPECT_NEAR(shadowed.Fraction,
    pss::MarchRay(map, Ray(1024, 0.1, 1024.0, 0.5), 0.05), 1e-12);
}
