// Min-max mipmap ray marching (Chen et al. 2011) over the rectified map (MinMaxHierarchy.h):
// the hierarchy as the GPU builds it, and its march equal to the brute force.
#include "MinMaxHierarchy.h"
#include "ScatteringOracle.h"
#include "ScatteringPhysics.h"
#include "TransmittanceWeights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

TEST(MinMaxHierarchy, NodesAreTheMinimumAndMaximumOfTheirColumnsInBothRows)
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
    const int next = std::min(row + 1, map.Rows - 1); // the last row pairs with itself
    for (int i = 0; i < map.Columns; ++i)
    {
      ASSERT_EQ(tree.At(i, 0, row), glm::vec2(map.At(i, row), map.At(i, next)));
    }
    for (int level = 1; level < pss::MinMaxLevelCount(map.Columns); ++level)
    {
      for (int node = 0; node << level < map.Columns; ++node)
      {
        float lo = 2.0f, hi = -1.0f;
        for (int i = node << level; i < std::min((node + 1) << level, map.Columns); ++i)
        {
          lo = std::min({ lo, map.At(i, row), map.At(i, next) });
          hi = std::max({ hi, map.At(i, row), map.At(i, next) });
        }
        ASSERT_EQ(tree.At(node, level, row).x, lo);
        ASSERT_EQ(tree.At(node, level, row).y, hi);
      }
    }
  }
}

TEST(MinMaxHierarchy, MarchEqualsTheBruteForce)
{
  // Random blockers in runs (shadow edges) on 3 rows, every ray row, depth, hit and start,
  // thin and thick media: the hierarchy's march against the brute force between the rows.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int columns : { 1, 2, 7, 64, 300 })
  {
    pss::RectifiedShadowMap map(columns, 3);
    for (int row = 0; row < map.Rows; ++row)
    {
      float value = 1.0f;
      for (int i = 0; i < columns; ++i)
      {
        if (unit(random) < 0.1)
        {
          value = unit(random) < 0.3 ? 1.0f : float(unit(random));
        }
        map.At(i, row) = value;
      }
    }
    const pss::MinMaxHierarchy tree = pss::BuildMinMaxHierarchy(map);
    for (int trial = 0; trial < 300; ++trial)
    {
      const double start = trial % 3 == 0 ? unit(random) * columns * 0.5 : 0.0;
      const double hit = start + unit(random) * (columns - start);
      const double z = unit(random);
      const double sigma = trial % 2 ? 0.01 : 2.0;
      pss::OracleRay ray = Ray(columns, 0.37, hit, z, start);
      ray.Row = unit(random) * map.Rows;
      const pss::MinMaxMarch march = pss::MarchRayMinMax(tree, ray, sigma);
      ASSERT_NEAR(march.Fraction, pss::MarchRayBetweenRows(map, ray, sigma), 1e-12)
        << columns << " columns, row " << ray.Row << ", hit " << hit << ", z " << z
        << ", start " << start;
      ASSERT_LE(march.Steps, 2 * columns + 2);
      // At a row's centre, for a hit on a column boundary (no hit column), the oracle's MarchRay.
      pss::OracleRay centred = Ray(columns, 0.37, std::max(std::floor(hit), std::ceil(start)), z, start);
      centred.Row = std::floor(ray.Row) + 0.5;
      ASSERT_NEAR(pss::MarchRayMinMax(tree, centred, sigma).Fraction, pss::MarchRay(map, centred, sigma), 1e-12);
    }
  }
}

TEST(MinMaxHierarchy, RowsAroundARay)
{
  const pss::RowPair centre = pss::RowsAround(2.5, 4);
  EXPECT_EQ(centre.First, 2);
  EXPECT_EQ(centre.Weight, 0.0);
  const pss::RowPair between = pss::RowsAround(3.25, 4);
  EXPECT_EQ(between.First, 2);
  EXPECT_EQ(between.Second, 3);
  EXPECT_DOUBLE_EQ(between.Weight, 0.75);
  const pss::RowPair first = pss::RowsAround(0.1, 4); // before the first centre: row 0 alone
  EXPECT_EQ(first.First, 0);
  EXPECT_EQ(first.Weight, 0.0);
  const pss::RowPair last = pss::RowsAround(3.9, 4);
  EXPECT_EQ(last.First, 3);
  EXPECT_EQ(last.Second, 3);
  // Interpolated on a surface, the nearer row's across a silhouette (a branch beside the floor).
  EXPECT_NEAR(pss::BetweenRows(0.5f, 0.51f, 0.25f), 0.5025f, 1e-6f);
  EXPECT_EQ(pss::BetweenRows(0.2f, 0.9f, 0.3f), 0.2f);
  EXPECT_EQ(pss::BetweenRows(0.2f, 0.9f, 0.7f), 0.9f);
}

TEST(MinMaxHierarchy, TheReceiverDoesNotShadowItsOwnColumn)
{
  // In the hit's column a blocker within ReceiverDepthStep of the ray's depth is the
  // receiver: lit; one further before the ray's depth shadows it.
  EXPECT_TRUE(pss::HitColumnLit(0.5f, 0.499f));
  EXPECT_TRUE(pss::HitColumnLit(0.5f, 0.6f));
  EXPECT_FALSE(pss::HitColumnLit(0.5f, 0.49f));
}

TEST(MinMaxHierarchy, AGrazedPlaneCastsNoBandsBetweenRows)
{
  // A floor the light grazes: its depth rises slowly along a row (towards the view ray's hit,
  // where it meets the ray's depth) and changes across rows. A ray between two rows that ends
  // on the floor is lit all the way to its hit. Read from the nearest row, a ray past that
  // row's centre is shadowed before its hit over its distance from the centre times the change
  // across a row, divided by the slope along it (up to 20 of the 200 columns here); one before
  // the centre is lit: bands at the rows' spacing. The hit's own column, whose centre lies
  // beyond the hit, is the receiver's (HitColumnLit).
  const int columns = 256, rows = 8;
  const double hitColumn = 200.3, alongRow = 0.0005, acrossRows = 0.02; // < RowSilhouetteStep
  pss::RectifiedShadowMap map(columns, rows);
  for (int row = 0; row < rows; ++row)
  {
    for (int i = 0; i < columns; ++i)
    {
      // The plane: depth z(i, row) = z0 + alongRow (hitColumn - i) + acrossRows (row + 0.5 - 4)
      map.At(i, row) = float(0.5 + alongRow * (hitColumn - (i + 0.5)) + acrossRows * (row + 0.5 - 4.0));
    }
  }
  const pss::MinMaxHierarchy tree = pss::BuildMinMaxHierarchy(map);
  const double sigma = 0.01;
  for (double rowCoordinate : { 3.1, 3.4, 3.6, 3.9, 4.2 })
  {
    pss::OracleRay ray = Ray(columns, 0.1, hitColumn, 0.0, 0.0);
    ray.Row = rowCoordinate;
    ray.Depth = 0.5 + acrossRows * (rowCoordinate - 4.0) - 1e-6; // on the floor at the hit
    const double lit = pss::SegmentScatteringWeight(sigma, 0.0, ray.HitDistance);
    const double between = pss::MarchRayMinMax(tree, ray, sigma).Fraction;
    const double nearest = pss::MarchRay(map, ray, sigma);
    EXPECT_NEAR(between, lit, 1e-3 * lit) << "row " << rowCoordinate;
    std::printf("row %.1f: of the lit ray's light, between rows %.4f, from the nearest row %.4f\n",
      rowCoordinate, between / lit, nearest / lit);
    if (rowCoordinate - std::floor(rowCoordinate) > 0.7)
    {
      EXPECT_LT(nearest, 0.95 * lit) << "the nearest row shadows the floor's own haze";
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
