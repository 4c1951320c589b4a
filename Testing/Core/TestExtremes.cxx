// Numerical stability at the extremes: sigma_t 0 and 1e4, scene scales 1e-6 and 1e6, the light
// within 0.1 degree of a view ray. Every function returns finite values.
#include "AnalyticScene.h"
#include "FourierBasis.h"
#include "LinearRectification.h"
#include "ReprojectionRectification.h"
#include "ScatteringOracle.h"
#include "ScatteringPhysics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pss;
using namespace pss::test;

namespace
{
constexpr double Degree = 3.14159265358979323846 / 180.0;

bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Runs every stage of the core on one configuration and checks each output is finite.
void ExpectFiniteEverywhere(const CameraFrustum& cam, const glm::dvec3& light, double scale)
{
  const AnalyticScene scene = AnalyticScene::SpheresOverPlane(scale);
  const ReprojectionRectification reprojection(cam, light);
  const LinearRectification linear(cam, light);
  ASSERT_TRUE(reprojection.IsValid());
  std::vector<const Rectification*> rects = { &reprojection };
  if (!linear.IsDegenerate(0.0))
  {
    rects.push_back(&linear);
  }
  const int columns = 64, rows = 32;
  for (const Rectification* rect : rects)
  {
    EXPECT_GE(rect->SliceCount(320, 180), 1);
    for (double row : { 0.0, 0.5, 1.0 })
    {
      ASSERT_TRUE(Finite(rect->ReferenceRay(row)));
      ASSERT_TRUE(std::isfinite(rect->DeltaOpt(row, columns)));
    }
    const RectifiedShadowMap map = RenderRectifiedShadowMap(scene, *rect, columns, rows);
    for (double sigma : { 0.0, 1.0 / scale, 1e4 })
    {
      const FilteredBasis basis = Prefilter(map,
        [&](int r) { return rect->RayTexelBoundaries(rect->ReferenceRay((r + 0.5) / rows), columns); },
        16, 2, sigma);
      for (float v : basis.Values)
      {
        ASSERT_TRUE(std::isfinite(v)) << "scale " << scale << " sigma " << sigma;
      }
      for (int y = 0; y < 9; ++y)
      {
        for (int x = 0; x < 16; ++x)
        {
          OracleRay ray;
          MakeOracleRay(scene, *rect, columns, rows, cam.PixelDirection(x + 0.5, y + 0.5, 16, 9), ray);
          const double f = EvaluateRay(basis, ray, sigma, true);
          const double g = MarchRay(map, ray, sigma);
          ASSERT_TRUE(std::isfinite(f) && std::isfinite(g)) << "scale " << scale << " sigma " << sigma;
          ASSERT_GE(f, 0.0);
          ASSERT_LE(f, 1.0 + 1e-12);
        }
      }
    }
  }
}
}

TEST(Extremes, SceneScales)
{
  for (double scale : { 1e-6, 1.0, 1e6 })
  {
    ExpectFiniteEverywhere(SpheresCamera(scale), SpheresLight(), scale);
  }
}

TEST(Extremes, LightWithinATenthOfADegreeOfAViewRay)
{
  const CameraFrustum cam = SpheresCamera();
  const glm::dvec3 centre = cam.Forward;
  // Light coming towards the camera 0.1 degree off its centre ray, and travelling along it.
  const glm::dvec3 tilt = glm::normalize(centre + std::tan(0.1 * Degree) * cam.Up);
  for (const glm::dvec3& light : { -tilt, tilt, -centre })
  {
    const LinearRectification linear(cam, light);
    EXPECT_TRUE(linear.IsDegenerate(1.0 * Degree)); // must switch to reprojection
    ExpectFiniteEverywhere(cam, light, 1.0);
  }
  // Just outside the view cone by 0.1 degree: the linear matrix exists but is degenerate.
  const double edge = 20.0 * Degree + 0.1 * Degree;
  const glm::dvec3 outside = -(std::cos(edge) * cam.Forward + std::sin(edge) * cam.Up);
  EXPECT_TRUE(LinearRectification(cam, outside).IsDegenerate(1.0 * Degree));
  ExpectFiniteEverywhere(cam, outside, 1.0);
}

TEST(Extremes, PhysicsFunctions)
{
  for (double sigma : { 0.0, 1e-300, 1e4, 1e300 })
  {
    for (double s : { 0.0, 1e-6, 1e6 })
    {
      EXPECT_TRUE(std::isfinite(TransmittanceIntegral(sigma, s)));
      EXPECT_TRUE(std::isfinite(UnshadowedScatteredFraction(1.0, sigma, s)));
      EXPECT_TRUE(std::isfinite(SegmentScatteringWeight(sigma, s, 2 * s)));
    }
  }
  std::vector<double> a, b;
  FourierRayCoefficients(1e6, 64, a);
  FourierBasis(-1e6, 64, b);
  EXPECT_TRUE(std::isfinite(ReconstructVisibility(a, b.data())));
}
