// The composite's view of each rectification (Rectification::RayForm, the values of
// pssRectifiedRay.glsl's block): a view ray's row, depth and columns computed from the form
// as the shader computes them (pssRayInMap, in double precision here) equal the
// rectification's own ToRectified.
#include "LinearRectification.h"
#include "ParallelRectification.h"
#include "PositionalRectification.h"
#include "ReprojectionRectification.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pss;

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int W = 160, H = 90, Columns = 512;

CameraFrustum Camera()
{
  return CameraFrustum::LookAt({ 0, 4, 11 }, { 0, 1, 0 }, { 0, 1, 0 }, 40.0, 16.0 / 9.0, 0.5, 30.0);
}

// pssWrapAngle: to [-pi, pi).
double WrapAngle(double a)
{
  return a - 2.0 * Pi * std::floor((a + Pi) / (2.0 * Pi));
}

// pssRayInMap's row and depth of the slices' kinds (reprojection, positional) about @p axis.
RectifiedCoordinates SliceRowAndDepth(const RectifiedRayForm& f, const glm::dvec3& axis, const glm::dvec3& omega)
{
  RectifiedCoordinates c;
  const double theta = std::acos(std::clamp(glm::dot(omega, axis), -1.0, 1.0));
  const double phi = std::atan2(glm::dot(omega, f.FrameE2), glm::dot(omega, f.FrameE1));
  c.Row = (WrapAngle(phi - f.PhiMid) + 0.5 * f.PhiRange) / f.PhiRange;
  c.Depth = f.Margin + (1.0 - 2.0 * f.Margin) * (f.ThetaMax - theta) / f.ThetaSpan; // pssDepthOfTheta
  return c;
}

template <typename Check>
void ForPixels(Check check)
{
  for (double x : { 3.5, 40.0, 80.0, 121.0, 156.5 })
  {
    for (double y : { 2.5, 30.0, 45.0, 70.0, 87.5 })
    {
      check(x, y);
    }
  }
}
} // namespace

TEST(RectifiedRayForm, TheReprojectionsSlicesGiveRowDepthAndColumn)
{
  const CameraFrustum camera = Camera();
  const ReprojectionRectification rect(camera, { -0.3, -0.85, -0.43 });
  ASSERT_TRUE(rect.IsValid());
  const RectifiedRayForm f = rect.RayForm(Columns);
  EXPECT_LT(f.EpipoleAngle, Pi);
  EXPECT_DOUBLE_EQ(f.EpipoleAngle, rect.Bounds().MinAngleToLightAxis());
  EXPECT_DOUBLE_EQ(f.AngleToLightAxis, rect.Bounds().MinAngleToLightAxis());
  ForPixels([&](double x, double y) {
    const glm::dvec3 omega = camera.PixelDirection(x, y, W, H);
    const RectifiedCoordinates c = SliceRowAndDepth(f, rect.LightDirection(), omega);
    for (double t : { 1.0, 6.0, 20.0 })
    {
      const RectifiedCoordinates r = rect.ToRectified(camera.Eye + t * omega);
      EXPECT_NEAR(c.Row, r.Row, 1e-9);
      EXPECT_NEAR(c.Depth, r.Depth, 1e-9);
      // r = t sin(theta), uniform in r over [0, RMax].
      const double sinTheta = glm::length(glm::cross(omega, rect.LightDirection()));
      EXPECT_NEAR(t * sinTheta / f.RMax, r.Column, 1e-9);
    }
  });
}

TEST(RectifiedRayForm, ThePositionalSlicesAndAnglesGiveRowDepthAndColumn)
{
  const CameraFrustum camera = Camera();
  const glm::dvec3 light(0.5, 4.5, 0.5);
  const PositionalRectification rect(camera, light);
  ASSERT_TRUE(rect.IsValid());
  const RectifiedRayForm f = rect.RayForm(Columns);
  EXPECT_TRUE(std::isinf(f.EpipoleAngle)); // no disc
  EXPECT_TRUE(std::isinf(f.AngleToLightAxis));
  EXPECT_NEAR(f.LightDistance, glm::length(camera.Eye - light), 1e-12);
  ForPixels([&](double x, double y) {
    const glm::dvec3 omega = camera.PixelDirection(x, y, W, H);
    const RectifiedCoordinates c = SliceRowAndDepth(f, f.SliceAxis, omega);
    for (double t : { 1.0, 6.0, 20.0 })
    {
      const glm::dvec3 q = camera.Eye + t * omega - light;
      const RectifiedCoordinates r = rect.ToRectified(camera.Eye + t * omega);
      EXPECT_NEAR(c.Row, r.Row, 1e-9);
      EXPECT_NEAR(c.Depth, r.Depth, 1e-9);
      // pssPositionalColumn: the light ray's angle at the light, in columns.
      const double beta = std::acos(std::clamp(glm::dot(q, f.SliceAxis) / glm::length(q), -1.0, 1.0));
      EXPECT_NEAR(beta / f.BetaStep, r.Column * Columns, 1e-6);
    }
  });
}

TEST(RectifiedRayForm, TheLinearMatrixGivesRowDepthAndColumn)
{
  const CameraFrustum camera = Camera();
  const LinearRectification rect(camera, { 0.6, -0.3, -0.74 });
  ASSERT_TRUE(rect.IsValid());
  const RectifiedRayForm f = rect.RayForm(Columns);
  EXPECT_TRUE(std::isinf(f.EpipoleAngle));
  EXPECT_DOUBLE_EQ(f.AngleToLightAxis, rect.MinAngleToLightAxis());
  EXPECT_DOUBLE_EQ(f.Near, rect.NearDistance());
  EXPECT_DOUBLE_EQ(f.Far, rect.FarDistance());
  ForPixels([&](double x, double y) {
    const glm::dvec3 omega = camera.PixelDirection(x, y, W, H);
    const glm::dvec4 clip = f.EyeToClip * glm::dvec4(omega, 1.0);
    for (double t : { 1.0, 6.0, 20.0 })
    {
      const RectifiedCoordinates r = rect.ToRectified(camera.Eye + t * omega);
      EXPECT_NEAR(0.5 * (clip.y / clip.w + 1.0), r.Row, 1e-9);
      EXPECT_NEAR(0.5 * (clip.z / clip.w + 1.0), r.Depth, 1e-9);
      // The inverse of DepthAtColumn at w = t (omega . b), as pssRayInMap's hit.
      const double wb = clip.w;
      const double column = (f.Far - f.Far * f.Near / (t * wb)) / (f.Far - f.Near);
      EXPECT_NEAR(std::clamp(column, 0.0, 1.0), std::clamp(r.Column, 0.0, 1.0), 1e-9);
    }
  });
}

TEST(RectifiedRayForm, TheParallelMatrixAndTexelLengthGiveRowDepthAndColumn)
{
  CameraFrustum camera = Camera();
  camera.Parallel = true;
  camera.ParallelScale = 5.0;
  const ParallelRectification rect(camera, { -0.3, -0.85, -0.43 });
  ASSERT_TRUE(rect.IsValid());
  const RectifiedRayForm f = rect.RayForm(Columns);
  EXPECT_NEAR(f.TexelLength * Columns, rect.ColumnLength(), 1e-12);
  EXPECT_TRUE(std::isinf(f.EpipoleAngle) && std::isinf(f.AngleToLightAxis));
  ForPixels([&](double x, double y) {
    const glm::dvec3 origin = camera.PixelOrigin(x, y, W, H) - camera.Eye; // eye-relative
    const glm::dvec4 clip = f.EyeToClip * glm::dvec4(origin, 1.0);
    const double start = 0.5 * (clip.x + 1.0) * Columns;
    for (double t : { 0.0, 6.0, 20.0 })
    {
      const RectifiedCoordinates r = rect.ToRectified(camera.Eye + origin + t * camera.Forward);
      EXPECT_NEAR(0.5 * (clip.y + 1.0), r.Row, 1e-9);
      EXPECT_NEAR(0.5 * (clip.z + 1.0), r.Depth, 1e-9);
      EXPECT_NEAR(start + t / f.TexelLength, r.Column * Columns, 1e-6);
    }
  });
}
