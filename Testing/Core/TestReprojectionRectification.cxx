// Sec. 3.2: the reprojection rectification, and Delta_opt from the bisectrix (Sec. 4.1).
#include "AnalyticScene.h"
#include "ReprojectionRectification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pss;
using namespace pss::test;

TEST(ReprojectionRectification, ViewRaysMapToOneRowAtConstantDepthLeftToRight)
{
  std::mt19937 rng(21);
  for (int c = 0; c < 300; ++c)
  {
    const RandomConfiguration cfg = MakeRandomConfiguration(rng);
    const ReprojectionRectification rect(cfg.Camera, cfg.Light);
    ASSERT_TRUE(rect.IsValid()) << "configuration " << c; // works for every configuration
    for (int r = 0; r < 10; ++r)
    {
      const glm::dvec3 omega = RandomViewDirection(cfg.Camera, rng);
      const double tFar = cfg.Camera.Far / glm::dot(omega, cfg.Camera.Forward);
      const RectifiedCoordinates first = rect.ToRectified(cfg.Camera.Eye + 1e-3 * tFar * omega);
      double previous = -1.0;
      for (int i = 1; i <= 16; ++i)
      {
        const RectifiedCoordinates p = rect.ToRectified(cfg.Camera.Eye + (i / 16.0) * tFar * omega);
        ASSERT_NEAR(p.Row, first.Row, 1e-9);
        ASSERT_NEAR(p.Depth, first.Depth, 1e-9);
        ASSERT_GT(p.Column, previous);
        previous = p.Column;
        ASSERT_GE(p.Row, -1e-9);
        ASSERT_LE(p.Row, 1 + 1e-9);
        ASSERT_LE(p.Column, 1 + 1e-9);
        ASSERT_GE(p.Depth, rect.DepthMargin() - 1e-9);
        ASSERT_LE(p.Depth, 1 - rect.DepthMargin() + 1e-9);
      }
    }
  }
}

TEST(ReprojectionRectification, DepthMappingRoundTripsAndFacesTheLight)
{
  const ReprojectionRectification rect(SpheresCamera(), SpheresLight(), 0.1);
  const auto& b = rect.Bounds();
  EXPECT_NEAR(rect.DepthOfTheta(b.ThetaMax), 0.1, 1e-12); // towards the light: small depth
  EXPECT_NEAR(rect.DepthOfTheta(b.ThetaMin), 0.9, 1e-12);
  EXPECT_NEAR(rect.ThetaOfDepth(rect.DepthOfTheta(1.234)), 1.234, 1e-12);
  EXPECT_EQ(Rectification::ClampBlockerDepth(-0.3), 0.0);
  EXPECT_EQ(Rectification::ClampBlockerDepth(1.7), 1.0);
}

TEST(ReprojectionRectification, DeltaOptIsTheBisectrixStep)
{
  // Within a slice a ray at angle theta steps Delta_r / sin(theta); the bisectrix's step lies
  // between the slice's extremes and its worst ratio to any ray of the slice is no worse than
  // that of either limit ray (Sec. 4.1: the reference ray that keeps c close to one).
  const ReprojectionRectification rect(SpheresCamera(), SpheresLight());
  const int columns = 512;
  for (double row : { 0.05, 0.3, 0.5, 0.8, 0.95 })
  {
    const glm::dvec3 u = rect.Frame().SliceDirection(rect.PhiOfRow(row));
    double lo, hi;
    ASSERT_TRUE(SliceLimitAngles(rect.Camera(), rect.LightDirection(), u, lo, hi));
    const double deltaR = rect.Bounds().RMax / columns;
    const double dLo = deltaR / std::sin(lo), dHi = deltaR / std::sin(hi);
    const double opt = rect.DeltaOpt(row, columns);
    EXPECT_NEAR(opt, deltaR / std::sin(0.5 * (lo + hi)), 1e-12 * opt);
    EXPECT_GE(opt, std::min(dLo, dHi) * (1 - 1e-12));
    EXPECT_LE(opt, std::max(dLo, dHi) * (1 + 1e-12));
    const double worstOpt = std::max(std::abs(std::log(dLo / opt)), std::abs(std::log(dHi / opt)));
    EXPECT_LE(worstOpt, std::abs(std::log(dLo / dHi)) + 1e-12);
  }
}
