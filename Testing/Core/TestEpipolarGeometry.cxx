// Sec. 3.2: epipolar coordinates of a directional light, and the bounds that enclose the
// camera frustum (the reprojection bounds of Sec. 3.2 / 6.1).
#include "AnalyticScene.h"
#include "EpipolarGeometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pss;
using namespace pss::test;

namespace
{
constexpr double Pi = 3.14159265358979323846;
}

TEST(EpipolarGeometry, CoordinatesRoundTrip)
{
  const EpipolarFrame f = EpipolarFrame::Make(glm::dvec3(1, 2, 3), glm::dvec3(0.2, -1, 0.1));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 100; ++i)
  {
    const glm::dvec3 x(u(rng), u(rng), u(rng));
    const EpipolarPoint p = f.ToEpipolar(x);
    const glm::dvec3 back = f.FromEpipolar(p.Phi, p.R, p.V);
    EXPECT_NEAR(glm::length(back - x), 0.0, 1e-12);
    EXPECT_NEAR(p.Theta, AngleToLight(x - f.Origin, f.Light), 1e-12);
  }
}

TEST(EpipolarGeometry, ViewRaysKeepSliceAndAngle)
{
  // Along a view ray phi and theta are constant, r = t sin(theta), v = t cos(theta).
  const EpipolarFrame f = EpipolarFrame::Make(glm::dvec3(0), glm::dvec3(0.3, -0.8, 0.5));
  const glm::dvec3 omega = glm::normalize(glm::dvec3(0.4, 0.1, -1.0));
  const EpipolarPoint first = f.ToEpipolar(omega);
  for (double t : { 0.01, 1.0, 37.0, 1e4 })
  {
    const EpipolarPoint p = f.ToEpipolar(t * omega);
    EXPECT_NEAR(p.Phi, first.Phi, 1e-12);
    EXPECT_NEAR(p.Theta, first.Theta, 1e-12);
    EXPECT_NEAR(p.R, t * std::sin(first.Theta), 1e-12 * t);
    EXPECT_NEAR(p.V, t * std::cos(first.Theta), 1e-12 * t);
  }
}

TEST(EpipolarGeometry, ReprojectionBoundsEncloseAndTouchTheFrustum)
{
  std::mt19937 rng(2);
  int fullCircle = 0;
  for (int c = 0; c < 200; ++c)
  {
    const RandomConfiguration cfg = MakeRandomConfiguration(rng);
    const EpipolarFrame f = EpipolarFrame::Make(cfg.Camera.Eye, cfg.Light);
    const ReprojectionBounds b = ComputeReprojectionBounds(cfg.Camera, f);
    fullCircle += b.FullCircle();
    const double mid = 0.5 * (b.PhiMin + b.PhiMax);
    const double half = 0.5 * (b.PhiMax - b.PhiMin);
    double rSeen = 0.0, thetaLo = Pi, thetaHi = 0.0;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 2000; ++i)
    {
      // Points on the cone's boundary and inside, between the near and far planes.
      double x = u(rng), y = u(rng);
      if (i % 2)
      {
        (i % 4 == 1 ? x : y) = std::round(i % 8 < 4 ? 0.0 : 1.0);
      }
      const glm::dvec3 d = cfg.Camera.PixelDirection(x, y, 1, 1);
      const double depth = cfg.Camera.Near + u(rng) * (cfg.Camera.Far - cfg.Camera.Near);
      const glm::dvec3 p = cfg.Camera.Eye + d * (depth / glm::dot(d, cfg.Camera.Forward));
      const EpipolarPoint e = f.ToEpipolar(p);
      ASSERT_LE(std::abs(WrapAngle(e.Phi - mid)), half + 1e-9) << "configuration " << c;
      ASSERT_LE(e.R, b.RMax * (1 + 1e-12)) << "configuration " << c;
      ASSERT_GE(e.Theta, b.ThetaMin - 1e-9);
      ASSERT_LE(e.Theta, b.ThetaMax + 1e-9);
      rSeen = std::max(rSeen, e.R);
      thetaLo = std::min(thetaLo, e.Theta);
      thetaHi = std::max(thetaHi, e.Theta);
    }
    // Tight: r is reached at a far corner; theta's extremes (on the cone's boundary unless the
    // light axis is inside it) are reached by a dense walk around the image border.
    EXPECT_GT(rSeen, 0.9 * b.RMax);
    for (int i = 0; i < 4000; ++i)
    {
      const double s = (i % 1000) / 999.0;
      const double x[4] = { s, 1.0, 1.0 - s, 0.0 }, y[4] = { 0.0, s, 1.0, 1.0 - s };
      const double theta =
        AngleToLight(cfg.Camera.PixelDirection(x[i / 1000], y[i / 1000], 1, 1), f.Light);
      thetaLo = std::min(thetaLo, theta);
      thetaHi = std::max(thetaHi, theta);
    }
    if (!b.LightAlongView)
    {
      EXPECT_LT(thetaLo - b.ThetaMin, 1e-3) << "configuration " << c;
    }
    if (!b.LightAgainstView)
    {
      EXPECT_LT(b.ThetaMax - thetaHi, 1e-3) << "configuration " << c;
    }
  }
  EXPECT_GT(fullCircle, 0); // the random set includes lights in view and behind the camera
}

TEST(EpipolarGeometry, FullCircleWhenTheLightIsInView)
{
  const CameraFrustum cam = CameraFrustum::LookAt(
    glm::dvec3(0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), 40, 1.5, 0.1, 100);
  // Looking into the light: light travels towards +z, the camera looks along -z.
  ReprojectionBounds b = ComputeReprojectionBounds(cam, EpipolarFrame::Make(cam.Eye, { 0.1, 0, 1 }));
  EXPECT_TRUE(b.LightAgainstView);
  EXPECT_TRUE(b.FullCircle());
  EXPECT_DOUBLE_EQ(b.ThetaMax, Pi);
  EXPECT_NEAR(b.PhiMax - b.PhiMin, 2 * Pi, 1e-12);
  // Light from behind the camera.
  b = ComputeReprojectionBounds(cam, EpipolarFrame::Make(cam.Eye, { 0, 0.1, -1 }));
  EXPECT_TRUE(b.LightAlongView);
  EXPECT_DOUBLE_EQ(b.ThetaMin, 0.0);
  // Light from the side: a wedge of slices.
  b = ComputeReprojectionBounds(cam, EpipolarFrame::Make(cam.Eye, { 1, -0.2, 0 }));
  EXPECT_FALSE(b.FullCircle());
  EXPECT_LT(b.PhiMax - b.PhiMin, Pi);
  EXPECT_GT(b.MinAngleToLightAxis(), 0.5);
}

TEST(EpipolarGeometry, SliceLimitAnglesBracketTheSlice)
{
  std::mt19937 rng(3);
  for (int c = 0; c < 100; ++c)
  {
    const RandomConfiguration cfg = MakeRandomConfiguration(rng);
    const EpipolarFrame f = EpipolarFrame::Make(cfg.Camera.Eye, cfg.Light);
    for (int i = 0; i < 50; ++i)
    {
      const glm::dvec3 d = RandomViewDirection(cfg.Camera, rng);
      const EpipolarPoint e = f.ToEpipolar(cfg.Camera.Eye + d);
      double lo, hi;
      ASSERT_TRUE(SliceLimitAngles(cfg.Camera, f.Light, f.SliceDirection(e.Phi), lo, hi));
      EXPECT_GE(e.Theta, lo - 1e-9);
      EXPECT_LE(e.Theta, hi + 1e-9);
      // Tight: just inside each limit the ray is in the view cone, just outside it is not
      // (unless the limit is the light axis itself).
      const glm::dvec3 u = f.SliceDirection(e.Phi);
      const double eps = 1e-6 * (hi - lo);
      EXPECT_TRUE(cfg.Camera.ConeContains(SliceRayDirection(f.Light, u, lo + eps)));
      EXPECT_TRUE(cfg.Camera.ConeContains(SliceRayDirection(f.Light, u, hi - eps)));
      if (lo > 1e-5)
      {
        EXPECT_FALSE(cfg.Camera.ConeContains(SliceRayDirection(f.Light, u, lo - 1e-5)));
      }
      if (hi < Pi - 1e-5)
      {
        EXPECT_FALSE(cfg.Camera.ConeContains(SliceRayDirection(f.Light, u, hi + 1e-5)));
      }
    }
  }
}

TEST(CameraFrustum, OffAxisWindowCenterIsATileOfTheFullFrustum)
{
  // A 2x2 tiling of a 40-degree frustum (as vtkWindowToImageFilter renders it): the top-right
  // tile has window centre (1, 1) relative to its own half size and half the angle's tangent.
  const CameraFrustum full = CameraFrustum::LookAt(
    glm::dvec3(1.0, 2.0, 3.0), glm::dvec3(1.0, 2.0, -7.0), glm::dvec3(0.0, 1.0, 0.0), 40.0, 1.5, 0.5, 50.0);
  CameraFrustum tile = full;
  tile.ViewAngle = 2.0 * std::atan(0.5 * std::tan(20.0 * M_PI / 180.0)) * 180.0 / M_PI;
  tile.WindowCenter = glm::dvec2(1.0, 1.0);
  const auto fullCorners = full.CornerDirections();
  const auto tileCorners = tile.CornerDirections();
  // The tile's upper-right corner is the full frustum's, its lower-left the full centre.
  EXPECT_NEAR(glm::length(tileCorners[2] - fullCorners[2]), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(tileCorners[0] - full.Forward), 0.0, 1e-12);
  // Every pixel of the tile is in its cone and in the full one; the full centre's opposite
  // quadrant is not in the tile.
  for (double x : { 0.5, 50.0, 99.5 })
  {
    for (double y : { 0.5, 30.0, 59.5 })
    {
      const glm::dvec3 d = tile.PixelDirection(x, y, 100, 60);
      EXPECT_TRUE(tile.ConeContains(d)) << x << " " << y;
      EXPECT_TRUE(full.ConeContains(d)) << x << " " << y;
      // The same ray is pixel (100 + x, 60 + y) of the full 200 x 120 image.
      EXPECT_NEAR(glm::length(d - full.PixelDirection(100.0 + x, 60.0 + y, 200, 120)), 0.0, 1e-12);
    }
  }
  EXPECT_FALSE(tile.ConeContains(full.PixelDirection(20.0, 20.0, 200, 120)));
}
