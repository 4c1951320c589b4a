// The ray-marched disc around the epipole and the anti-epipole (EpipoleDisc.h).
#include "EpipoleDisc.h"
#include "EpipolarGeometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
const double Degree = 3.14159265358979323846 / 180.0;
const glm::dvec3 Light = glm::normalize(glm::dvec3(0.3, -0.8, -0.4));

// A unit direction at @p degrees from the light's travel (sign -1: from the direction
// towards the light).
glm::dvec3 At(double sign, double degrees)
{
  const glm::dvec3 side = glm::normalize(glm::cross(Light, glm::dvec3(0.0, 0.0, 1.0)));
  return sign * (std::cos(degrees * Degree) * Light + std::sin(degrees * Degree) * side);
}

double Weight(double sign, double degrees, double radius)
{
  return pss::EpipoleMarchWeight(At(sign, degrees), Light, radius);
}
}

TEST(EpipoleDisc, MarchesTheWholeInnerDiscOnBothEndsOfTheAxis)
{
  const double radius = 4.0 * Degree;
  for (double sign : { 1.0, -1.0 })
  {
    EXPECT_EQ(Weight(sign, 0.0, radius), 1.0);
    EXPECT_EQ(Weight(sign, 2.9, radius), 1.0);
    EXPECT_EQ(Weight(sign, 4.01, radius), 0.0);
    EXPECT_EQ(Weight(sign, 60.0, radius), 0.0);
    // Linear in the angle over [3/4 r, r]: half at 7/8 r.
    EXPECT_NEAR(Weight(sign, 3.5, radius), 0.5, 1e-6);
  }
  EXPECT_EQ(Weight(1.0, 90.0, radius), 0.0); // perpendicular to the light
}

TEST(EpipoleDisc, BlendIsMonotoneAndContinuous)
{
  const double radius = 6.0 * Degree;
  double previous = 1.0;
  for (int i = 0; i <= 2000; ++i)
  {
    const double angle = 8.0 * Degree * i / 2000.0;
    const double w = Weight(1.0, angle / Degree, radius);
    EXPECT_LE(w, previous + 1e-12);
    EXPECT_LE(previous - w, 0.01); // no jump: a step of 0.004 deg changes it by at most 1%
    previous = w;
  }
  EXPECT_EQ(previous, 0.0);
}

TEST(EpipoleDisc, ZeroRadiusAndBadInputMarchNothing)
{
  EXPECT_EQ(Weight(1.0, 0.0, 0.0), 0.0);
  EXPECT_EQ(Weight(1.0, 0.0, -1.0), 0.0);
  EXPECT_EQ(Weight(1.0, 0.0, std::nan("")), 0.0);
  // Exact near the axis, where acos(dot) has no digits left in float: 0.01 degrees inside a
  // 0.02-degree disc's inner part (cos = 1 - 1.5e-8).
  EXPECT_EQ(Weight(1.0, 0.01, 0.02 * Degree), 1.0);
  EXPECT_NEAR(Weight(-1.0, 0.019, 0.02 * Degree), 0.2, 1e-6);
  EXPECT_FALSE(pss::EpipoleDiscOnScreen(0.0, 0.0));
}

TEST(EpipoleDisc, OnScreenExactlyWhenTheAxisComesWithinTheRadius)
{
  // A 40-degree camera looking down -z; the light travelling 30 degrees off -z (behind the
  // camera, its anti-epipole 30 degrees off the centre: outside the 20-degree half-height but
  // inside the half-width of 16:9), then 60 degrees off (outside the frustum).
  const pss::CameraFrustum camera = pss::CameraFrustum::LookAt(glm::dvec3(0.0),
    glm::dvec3(0.0, 0.0, -1.0), glm::dvec3(0.0, 1.0, 0.0), 40.0, 16.0 / 9.0, 0.1, 100.0);
  const double radius = 4.0 * Degree;
  for (double off : { 30.0, 60.0 })
  {
    const glm::dvec3 light(std::sin(off * Degree), 0.0, -std::cos(off * Degree));
    const pss::EpipolarFrame frame = pss::EpipolarFrame::Make(camera.Eye, light);
    const pss::ReprojectionBounds b = pss::ComputeReprojectionBounds(camera, frame);
    const bool inside = off < 35.0; // the half-width is atan(16/9 tan 20) = 32.9 degrees
    EXPECT_EQ(b.LightAlongView, inside) << off;
    EXPECT_EQ(pss::EpipoleDiscOnScreen(b.MinAngleToLightAxis(), radius), inside) << off;
  }
}
