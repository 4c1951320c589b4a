// A density volume medium (DensityVolume.h): its density inside and beyond the grid's bounds,
// placed by its matrix, its optical depth along a ray against closed forms, and a segment's
// share of the scattering.
#include "DensityVolume.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace
{
/// A grid of @p n^3 points over [-1, 1]^3 (placed by @p worldToGrid), density @p rho(point).
template <typename F>
pss::DensityVolume Box(int n, F rho, double outside = 0.0, glm::dmat4 worldToGrid = glm::dmat4(1.0))
{
  pss::DensityVolume v;
  v.Grid.Dimensions = glm::ivec3(n);
  v.Grid.Spacing = glm::dvec3(2.0 / (n - 1));
  v.Grid.Origin = glm::dvec3(-1.0);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        v.Grid.Sigma.push_back(rho(v.Grid.Origin + glm::dvec3(i, j, k) * v.Grid.Spacing));
      }
    }
  }
  v.Outside = outside;
  v.WorldToGrid = worldToGrid;
  return v;
}
}

TEST(DensityVolume, InsideIsTrilinearAndBeyondIsTheOutsideDensity)
{
  const auto v = Box(5, [](const glm::dvec3& p) { return 1.0 + p.x + 2.0 * p.y; }, 0.25);
  EXPECT_NEAR(v.DensityAt(glm::dvec3(0.3, -0.2, 0.7)), 1.0 + 0.3 - 0.4, 1e-12); // linear: exact
  EXPECT_TRUE(v.Inside(glm::dvec3(1.0, 1.0, -1.0)));
  EXPECT_FALSE(v.Inside(glm::dvec3(1.01, 0.0, 0.0)));
  EXPECT_EQ(v.DensityAt(glm::dvec3(0.0, 1.5, 0.0)), 0.25);
}

TEST(DensityVolume, TheMatrixPlacesTheGrid)
{
  // The grid moved by +10 along x: world x = 10 is its centre.
  const auto v = Box(3, [](const glm::dvec3& p) { return 2.0 + p.x; }, 0.0,
    glm::translate(glm::dmat4(1.0), glm::dvec3(-10.0, 0.0, 0.0)));
  EXPECT_NEAR(v.DensityAt(glm::dvec3(10.5, 0.0, 0.0)), 2.5, 1e-12);
  EXPECT_EQ(v.DensityAt(glm::dvec3(0.0, 0.0, 0.0)), 0.0);
}

TEST(DensityVolume, TheOpticalDepthIsTheDensitysIntegral)
{
  // A constant box crossed diagonally from outside: the chord inside times rho, the rest
  // times the outside density.
  const auto v = Box(9, [](const glm::dvec3&) { return 3.0; }, 0.5);
  const glm::dvec3 origin(-3.0, 0.2, 0.1), omega(1.0, 0.0, 0.0);
  EXPECT_NEAR(v.DepthAlong(origin, omega, 0.0, 5.0), 3.0 * 2.0 + 0.5 * 3.0, 1e-12);
  double t0, t1;
  ASSERT_TRUE(v.Clip(origin, omega, 0.0, 5.0, t0, t1));
  EXPECT_NEAR(t0, 2.0, 1e-12);
  EXPECT_NEAR(t1, 4.0, 1e-12);
  // A miss: only the outside density.
  EXPECT_NEAR(v.DepthAlong(glm::dvec3(-3.0, 2.0, 0.0), omega, 0.0, 4.0), 2.0, 1e-12);
  // A linear density along the ray is exact under the midpoint rule.
  const auto ramp = Box(9, [](const glm::dvec3& p) { return 1.0 + p.x; });
  EXPECT_NEAR(ramp.DepthAlong(glm::dvec3(-1.0, 0.0, 0.0), omega, 0.0, 2.0), 2.0, 1e-12);
  // A quadratic one: the integral of its trilinear interpolant between points h = 0.25 apart,
  // which two midpoints a cell take exactly: the trapezoid rule's 2/3 + 2 h^2 2 / 12.
  const auto bowl = Box(9, [](const glm::dvec3& p) { return p.y * p.y; });
  const glm::dvec3 up(0.0, 1.0, 0.0);
  EXPECT_NEAR(bowl.DepthAlong(glm::dvec3(0.0, -1.0, 0.0), up, 0.0, 2.0), 2.0 / 3.0 + 0.25 * 0.25 / 3.0, 1e-12);
  EXPECT_EQ(bowl.DepthAlong(glm::dvec3(0.0), up, 1.0, 1.0), 0.0);
}

TEST(DensityVolume, TheStepsFollowTheCellsCrossed)
{
  EXPECT_EQ(pss::DensityVolume::DensitySteps(0.1), 1);
  EXPECT_EQ(pss::DensityVolume::DensitySteps(10.2), 21);
  EXPECT_EQ(pss::DensityVolume::DensitySteps(1e9), pss::MaxDensitySteps);
  EXPECT_EQ(pss::DensityVolume::DensitySteps(10.2, 4), 4);
}

TEST(DensityVolume, TheLightsMapMarchesTheDensityTimesSigma0)
{
  const auto v = Box(3, [](const glm::dvec3&) { return 2.0; });
  const pss::PlacedExtinction e = v.Extinction(0.1);
  EXPECT_NEAR(e.Grid.At(glm::dvec3(0.0)), 0.2, 1e-12);
}

TEST(DensityVolume, SegmentsSumToTheHomogeneousClosedForm)
{
  // Constant sigma_t and light: the segments' shares sum to 1 - exp(-sigma s) exactly.
  const double sigma = 0.7, s = 3.0, light = 0.4;
  double viewed = 1.0, sum = 0.0;
  for (int j = 0; j < 37; ++j)
  {
    sum += pss::HeterogeneousSegment(sigma * s / 37.0, light, viewed);
  }
  EXPECT_NEAR(sum, light * (1.0 - std::exp(-sigma * s)), 1e-14);
  EXPECT_NEAR(viewed, std::exp(-sigma * s), 1e-14);
}
