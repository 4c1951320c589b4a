// The parallel camera's rectification (ParallelRectification.h): slices are parallel planes,
// view rays keep their row and depth, light rays their row and column, columns are uniform.
#include "ParallelRectification.h"
#include "RectificationSelection.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pss;

namespace
{
CameraFrustum ParallelCamera(glm::dvec2 windowCenter = glm::dvec2(0.0))
{
  CameraFrustum c = CameraFrustum::LookAt(
    glm::dvec3(1.0, 6.0, 12.0), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(0.0, 1.0, 0.0), 30.0, 16.0 / 9.0, 0.5, 40.0);
  c.Parallel = true;
  c.ParallelScale = 5.0;
  c.WindowCenter = windowCenter;
  return c;
}
}

TEST(ParallelRectification, RaysAndLightRaysMapToRowsColumnsAndDepths)
{
  for (const glm::dvec3& light : { glm::dvec3(-0.3, -0.85, -0.43), glm::dvec3(0.6, -0.3, 0.74),
         glm::dvec3(0.0, -1.0, 0.05) })
  {
    for (const glm::dvec2& centre : { glm::dvec2(0.0), glm::dvec2(1.0, -1.0) })
    {
      const CameraFrustum camera = ParallelCamera(centre);
      const ParallelRectification rect(camera, light);
      ASSERT_TRUE(rect.IsValid());
      const glm::dvec3 L = glm::normalize(light);
      const int w = 160, h = 90, columns = 512;
      const double delta = rect.TexelDistanceForm(camera.Forward, columns).y;
      EXPECT_NEAR(delta * columns, rect.ColumnLength(), 1e-12);
      for (double x : { 0.5, 80.0, 159.5 })
      {
        for (double y : { 0.5, 45.0, 89.5 })
        {
          const glm::dvec3 o = camera.PixelOrigin(x, y, w, h);
          EXPECT_NEAR(glm::length(camera.PixelDirection(x, y, w, h) - camera.Forward), 0.0, 1e-15);
          const RectifiedCoordinates start = rect.ToRectified(o);
          for (double t : { 0.0, 7.0, camera.Far })
          {
            const RectifiedCoordinates c = rect.ToRectified(o + t * camera.Forward);
            EXPECT_NEAR(c.Row, start.Row, 1e-12);
            EXPECT_NEAR(c.Depth, start.Depth, 1e-12);
            // Uniform columns: t world units are t / Delta texels on every ray.
            EXPECT_NEAR((c.Column - start.Column) * columns, t / delta, 1e-9 * columns);
            EXPECT_GE(c.Column, -1e-12);
            EXPECT_LE(c.Column, 1.0 + 1e-12);
            EXPECT_GE(c.Row, -1e-12);
            EXPECT_LE(c.Row, 1.0 + 1e-12);
            EXPECT_GE(c.Depth, rect.DepthMargin() - 1e-12);
            EXPECT_LE(c.Depth, 1.0 - rect.DepthMargin() + 1e-12);
            // Along the light's travel: the same texel, the depth growing (0 towards the light).
            const RectifiedCoordinates d = rect.ToRectified(o + t * camera.Forward + 3.0 * L);
            EXPECT_NEAR(d.Row, c.Row, 1e-12);
            EXPECT_NEAR(d.Column, c.Column, 1e-12);
            EXPECT_GT(d.Depth, c.Depth);
          }
        }
      }
      // The render matrix is the mapping itself, affine.
      const glm::dvec3 p(2.0, 3.0, -4.0);
      const glm::dvec4 clip = *rect.RenderMatrix() * glm::dvec4(p, 1.0);
      EXPECT_DOUBLE_EQ(clip.w, 1.0);
      EXPECT_NEAR(0.5 * (clip.x + 1.0), rect.ToRectified(p).Column, 1e-12);
      // Every slice's reference ray is the view direction, its steps Delta_opt exact.
      EXPECT_EQ(rect.ReferenceRay(0.3), camera.Forward);
      EXPECT_GE(rect.SliceCount(w, h), 1);
    }
  }
}

TEST(ParallelRectification, DegenerateWhereTheViewRunsAlongTheLight)
{
  const CameraFrustum camera = ParallelCamera();
  EXPECT_FALSE(ParallelRectification(camera, camera.Forward).IsValid());
  EXPECT_FALSE(ParallelRectification(camera, -camera.Forward).IsValid());
  const glm::dvec3 tilted = glm::normalize(camera.Forward + 0.005 * camera.Up); // 0.29 deg
  EXPECT_FALSE(ParallelRectification(camera, tilted).IsValid());
  const glm::dvec3 further = glm::normalize(camera.Forward + 0.05 * camera.Up); // 2.9 deg
  EXPECT_TRUE(ParallelRectification(camera, further).IsValid());
  CameraFrustum perspective = camera;
  perspective.Parallel = false;
  EXPECT_FALSE(ParallelRectification(perspective, glm::dvec3(0.0, -1.0, 0.0)).IsValid());
}

TEST(ParallelRectification, SelectedForEveryParallelCamera)
{
  const CameraFrustum camera = ParallelCamera();
  for (RectificationMode mode : { RectificationMode::Auto, RectificationMode::Linear,
         RectificationMode::Reprojection })
  {
    const RectificationChoice choice = SelectRectification(camera, glm::dvec3(0.3, -0.9, 0.1), mode);
    ASSERT_TRUE(choice.Chosen);
    EXPECT_NE(dynamic_cast<const ParallelRectification*>(choice.Chosen.get()), nullptr);
    EXPECT_FALSE(choice.Linear);
  }
}

TEST(CameraFrustum, ParallelCornerPointsHoldEveryRay)
{
  const CameraFrustum camera = ParallelCamera(glm::dvec2(0.5, 0.0));
  const auto corners = camera.CornerPoints(0.0, camera.Far);
  EXPECT_NEAR(camera.LongestRay(), camera.Far, 1e-12);
  // The bottom-left near corner is the origin of the bottom-left pixel's ray, extended.
  const glm::dvec3 o = camera.PixelOrigin(0.0, 0.0, 100, 100);
  EXPECT_NEAR(glm::length(corners[0] - o), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(corners[4] - (o + camera.Far * camera.Forward)), 0.0, 1e-12);
  // Half-height ParallelScale: the left edge to the right edge is 2 aspect ParallelScale.
  EXPECT_NEAR(glm::length(corners[1] - corners[0]), 2.0 * camera.Aspect * camera.ParallelScale, 1e-12);
  // Perspective: the eye and the far corners.
  CameraFrustum perspective = camera;
  perspective.Parallel = false;
  const auto p = perspective.CornerPoints(0.0, perspective.Far);
  EXPECT_NEAR(glm::length(p[2] - perspective.Eye), 0.0, 1e-12);
  EXPECT_NEAR(perspective.LongestRay(), glm::length(p[6] - perspective.Eye), 1e-9);
}
