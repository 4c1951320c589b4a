// The choices around the linear rectification (Sec. 6.1), measured on the whole method
// against the exact integral (spheres scene, M 16, 256^2, sigma_t 0.02, ringing suppression
// off): the light frustum's near plane, and the angle at which Auto switches to reprojection.
#include "AnalyticScene.h"
#include "LinearRectification.h"
#include "RectificationSelection.h"
#include "ReprojectionRectification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace pss;
using namespace pss::test;

namespace
{
const double Sigma = 0.02;

struct Pixels
{
  std::vector<glm::dvec3> Directions;
  std::vector<double> Exact;
};

Pixels ExactPixels(const CameraFrustum& cam, int w, int h)
{
  const AnalyticScene scene = AnalyticScene::SpheresOverPlane();
  Pixels p;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const glm::dvec3 d = cam.PixelDirection(x + 0.5, y + 0.5, w, h);
      const double s = std::min(scene.Intersect(cam.Eye, d), cam.Far / glm::dot(d, cam.Forward));
      p.Directions.push_back(d);
      p.Exact.push_back(ExactScatteredFraction(scene, cam.Eye, d, s, SpheresLight(), Sigma, 2000));
    }
  }
  return p;
}
}

TEST(RectificationChoice, TexelDistanceFormLandsOnTheColumnBoundaries)
{
  std::mt19937 rng(8);
  int checked = 0;
  for (int c = 0; c < 200; ++c)
  {
    const RandomConfiguration cfg = MakeRandomConfiguration(rng);
    const ReprojectionRectification reprojection(cfg.Camera, cfg.Light);
    const LinearRectification linear(cfg.Camera, cfg.Light, 0.1, 0.05);
    for (const Rectification* rect : { (const Rectification*)&reprojection, (const Rectification*)&linear })
    {
      if (!rect->IsValid())
      {
        continue;
      }
      const glm::dvec3 omega = RandomViewDirection(cfg.Camera, rng);
      const glm::dvec4 form = rect->TexelDistanceForm(omega, 64);
      for (int u : { 1, 2, 17, 64 })
      {
        const double t = Rectification::TexelDistance(form, u);
        if (t > 1e20)
        {
          continue; // along the light axis
        }
        ASSERT_NEAR(rect->ToRectified(cfg.Camera.Eye + t * omega).Column, u / 64.0, 1e-8);
        ++checked;
      }
      ASSERT_EQ(Rectification::TexelDistance(form, 0), 0.0); // boundary 0 is the eye
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(RectificationChoice, LightFrustumNearPlane)
{
  // The harmonic columns crowd next to the eye; a larger near plane moves them outwards. The
  // far texel's length along the reference ray (the "along-row resolution far from the
  // camera") and the whole method's error, for near plane = ratio * far plane.
  const CameraFrustum cam = SpheresCamera(1.0, 16.0 / 9.0);
  const Pixels pixels = ExactPixels(cam, 48, 27);
  const ReprojectionRectification reprojection(cam, SpheresLight());
  const double reference = RunPipeline(reprojection, 16, 256, 256, Sigma, pixels.Directions, pixels.Exact).VersusExact;
  std::printf("reprojection: error %.4f, far texel %.4f\n", reference,
    reprojection.DeltaOpt(0.5, 256));
  double atZero = 0.0, best = 1e9, bestRatio = 0.0;
  for (double ratio : { 0.0, 1.0 / 64, 1.0 / 32, 1.0 / 16, 1.0 / 8, 1.0 / 4 })
  {
    const LinearRectification linear(cam, SpheresLight(), 0.1, ratio);
    const std::vector<double> t = linear.RayTexelBoundaries(linear.ReferenceRay(0.5), 256);
    const double error = RunPipeline(linear, 16, 256, 256, Sigma, pixels.Directions, pixels.Exact).VersusExact;
    std::printf("linear near/far %.4f: near %.3f far %.2f, first texel %.4f, far texel %.4f, error %.4f\n",
      ratio, linear.NearDistance(), linear.FarDistance(), t[1], t[256] - t[255], error);
    if (ratio == 0.0)
    {
      atZero = error;
    }
    if (error < best)
    {
      best = error;
      bestRatio = ratio;
    }
  }
  std::printf("best near/far ratio %.4f: error %.4f (camera's near plane: %.4f)\n", bestRatio, best, atZero);
  // With nothing near the eye, a larger near plane helps (see LinearNearRatio for the scene
  // where it does not).
  EXPECT_LT(best, 0.9 * atZero);

  // Fitted to the scene: the nearest w at which the scene's box can shadow the view (the
  // spheres scene's box: the ground of +-15 and the spheres up to 3.2).
  const double box[6] = { -15, 15, 0, 3.2, -15, 15 };
  const LinearRectification fitted(cam, SpheresLight(), 0.1, 0.0, box);
  const LinearRectification plain(cam, SpheresLight(), 0.1, 0.0);
  const std::vector<double> t = fitted.RayTexelBoundaries(fitted.ReferenceRay(0.5), 256);
  const double fittedError = RunPipeline(fitted, 16, 256, 256, Sigma, pixels.Directions, pixels.Exact).VersusExact;
  std::printf("fitted to the scene's box: near %.3f (camera's %.3f), far texel %.4f, error %.4f\n",
    fitted.NearDistance(), plain.NearDistance(), t[256] - t[255], fittedError);
  EXPECT_GE(fitted.NearDistance(), plain.NearDistance());
  EXPECT_LE(fittedError, atZero * 1.001);
}

TEST(RectificationChoice, NearestShadowingDepthIsTheNearestPointTheBoxCanShadow)
{
  // A box entirely behind the camera along the light cannot shadow the view: nothing.
  const CameraFrustum cam = CameraFrustum::LookAt(
    { 0, 0, 0 }, { 0, 0, -1 }, { 0, 1, 0 }, 40.0, 1.0, 0.5, 20.0);
  const glm::dvec3 light(0, -1, 0); // straight down
  const glm::dvec3 b(0, 0, -1);     // the view direction, perpendicular to the light
  const double below[6] = { -50, 50, -100, -60, -50, 50 };
  EXPECT_FALSE(std::isfinite(LinearRectification::NearestShadowingDepth(cam, light, b, below)));
  // A slab above the camera shadows everything under it, from the near plane on.
  const double roof[6] = { -50, 50, 10, 11, -50, 50 };
  EXPECT_NEAR(LinearRectification::NearestShadowingDepth(cam, light, b, roof), 0.5, 1e-9);
  // A wall starting 5 units ahead: the nearest point it shadows is 5 units ahead.
  const double wall[6] = { -50, 50, -50, 50, -8, -5 };
  EXPECT_NEAR(LinearRectification::NearestShadowingDepth(cam, light, b, wall), 5.0, 1e-9);
}

TEST(RectificationChoice, SwitchingAngle)
{
  // Turn the camera towards the light axis, looking into the light and away from it: the
  // smallest angle between a view ray and the axis falls to a few degrees. Both
  // rectifications against the exact integral; Auto's choice must follow the criterion.
  const glm::dvec3 light = SpheresLight();
  const glm::dvec3 eye(0.0, 4.0, 11.0);
  const glm::dvec3 side = glm::normalize(glm::cross(light, glm::dvec3(1, 0, 0)));
  std::printf("view direction, min angle to the light axis: linear error, reprojection error\n");
  for (double sign : { -1.0, 1.0 }) // -1: looking into the light, +1: the light behind
  {
    for (double margin : { 30.0, 25.0, 20.0, 17.5, 15.0, 12.5, 10.0, 8.0, 6.0, 4.0, 3.0, 2.0, 1.0, 0.5 })
    {
      // Tilted in the plane of the view-up vector: the axis approaches the frustum's top
      // (or bottom) face, half the vertical view angle (20 deg) from the view direction.
      const double beta = (20.0 + margin) * M_PI / 180.0;
      const glm::dvec3 forward = std::cos(beta) * (sign * light) + std::sin(beta) * side;
      const CameraFrustum cam =
        CameraFrustum::LookAt(eye, eye + forward, side, 40.0, 16.0 / 9.0, 0.5, 30.0);
      const Pixels pixels = ExactPixels(cam, 32, 18);
      const LinearRectification linear(cam, light, 0.1, LinearNearRatio);
      const ReprojectionRectification reprojection(cam, light);
      const double angle = linear.MinAngleToLightAxis() * 180.0 / M_PI;
      const double re = RunPipeline(reprojection, 16, 256, 256, Sigma, pixels.Directions, pixels.Exact).VersusExact;
      const double le = RunPipeline(linear, 16, 256, 256, Sigma, pixels.Directions, pixels.Exact).VersusExact;
      const RectificationChoice autoChoice = SelectRectification(cam, light, RectificationMode::Auto);
      std::printf("  %s, %5.2f deg: linear %.4f, reprojection %.4f, auto: %s\n",
        sign < 0 ? "into the light" : "light behind  ", angle, le, re, autoChoice.Linear ? "linear" : "reprojection");
      EXPECT_TRUE(std::isfinite(re) && std::isfinite(le));
      const double threshold = sign > 0 ? LinearMinAngleAlongLight : LinearMinAngleAgainstLight;
      if (std::abs(angle - threshold * 180.0 / M_PI) > 0.01) // not exactly on the threshold
      {
        EXPECT_EQ(autoChoice.Linear, angle > threshold * 180.0 / M_PI) << angle;
      }
      // What Auto picks is never far worse than the better of the two.
      EXPECT_LT(autoChoice.Linear ? le : re, 1.5 * std::min(le, re) + 0.002) << angle;
    }
  }
}
