// The rectification around a positional light (PositionalRectification.h, Sec. 6.2): columns
// along every view ray from the eye outwards with the law-of-sines distances, depth constant
// along view rays and ordered along light rays from the light, rows those of a directional
// light along (E - P) / |E - P|, and the directional light as its limit.
#include "AnalyticScene.h"
#include "PositionalRectification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace
{
pss::CameraFrustum Camera()
{
  return pss::CameraFrustum::LookAt({ 0, 4, 11 }, { 0, 1, 0 }, { 0, 1, 0 }, 40.0, 16.0 / 9.0, 0.5, 30.0);
}

glm::dvec3 RandomPointInView(const pss::CameraFrustum& camera, std::mt19937& rng, double& t, glm::dvec3& omega)
{
  std::uniform_real_distribution<double> u(0.02, 0.98);
  omega = camera.PixelDirection(u(rng) * 160.0, u(rng) * 90.0, 160, 90);
  t = 0.5 + 25.0 * u(rng);
  return camera.Eye + t * omega;
}
}

TEST(PositionalRectification, ColumnsFollowTheLawOfSinesAlongEveryViewRay)
{
  const pss::CameraFrustum camera = Camera();
  for (const glm::dvec3& light : { glm::dvec3(0.5, 4.5, 0.5), glm::dvec3(0.0, 1.0, 14.0), glm::dvec3(-3, 2, 5) })
  {
    const pss::PositionalRectification rect(camera, light);
    ASSERT_TRUE(rect.IsValid());
    std::mt19937 rng(7);
    for (int i = 0; i < 200; ++i)
    {
      double t;
      glm::dvec3 omega;
      const glm::dvec3 x = RandomPointInView(camera, rng, t, omega);
      const int columns = 512;
      const pss::RectifiedCoordinates c = rect.ToRectified(x);
      ASSERT_GE(c.Column, 0.0);
      ASSERT_LE(c.Column, 1.0 + 1e-12);
      const double back = rect.TexelDistanceOf(rect.TexelDistanceForm(omega, columns), c.Column * columns);
      EXPECT_NEAR(back / t, 1.0, 1e-8) << "the column's distance along the ray";
      const pss::RectifiedCoordinates near = rect.ToRectified(camera.Eye + 0.5 * t * omega);
      EXPECT_NEAR(near.Depth, c.Depth, 1e-12) << "depth constant along the view ray";
      EXPECT_NEAR(near.Row, c.Row, 1e-12) << "row constant along the view ray";
      EXPECT_LT(near.Column, c.Column) << "columns run outwards";
    }
    const std::vector<double> t = rect.RayTexelBoundaries(rect.ReferenceRay(0.5), 64);
    EXPECT_EQ(t[0], 0.0);
    for (size_t i = 1; i < t.size(); ++i)
    {
      // Columns beyond the ray's asymptote (beta >= theta) are never reached: 1e30.
      EXPECT_TRUE(t[i] > t[i - 1] || t[i] == 1e30) << i;
    }
    EXPECT_LT(t[1], 1e30);
  }
}

TEST(PositionalRectification, DepthOrdersEachLightRayFromTheLight)
{
  const pss::CameraFrustum camera = Camera();
  const glm::dvec3 light(0.5, 4.5, 0.5);
  const pss::PositionalRectification rect(camera, light);
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i)
  {
    double t;
    glm::dvec3 omega;
    const glm::dvec3 x = RandomPointInView(camera, rng, t, omega);
    const glm::dvec3 dir = glm::normalize(x - light);
    const double u = glm::length(x - light);
    const pss::RectifiedCoordinates c = rect.ToRectified(x);
    for (const double k : { 0.3, 0.7, 1.5 })
    {
      // Another point of the same light ray: same column and row, depth ordered by distance.
      const pss::RectifiedCoordinates o = rect.ToRectified(light + k * u * dir);
      EXPECT_NEAR(o.Column, c.Column, 1e-9);
      EXPECT_NEAR(std::remainder(o.Row - c.Row, 1.0), 0.0, 1e-9);
      EXPECT_EQ(o.Depth < c.Depth, k < 1.0) << "nearer the light, nearer depth 0";
    }
  }
}

TEST(PositionalRectification, RowsAreADirectionalLightsAlongTheAxis)
{
  const pss::CameraFrustum camera = Camera();
  const glm::dvec3 light(-3, 2, 5);
  const pss::PositionalRectification rect(camera, light);
  const pss::ReprojectionRectification slices(camera, glm::normalize(camera.Eye - light));
  std::mt19937 rng(3);
  for (int i = 0; i < 100; ++i)
  {
    double t;
    glm::dvec3 omega;
    const glm::dvec3 x = RandomPointInView(camera, rng, t, omega);
    EXPECT_NEAR(rect.ToRectified(x).Row, slices.ToRectified(x).Row, 1e-12);
    EXPECT_NEAR(rect.ToRectified(x).Depth, slices.ToRectified(x).Depth, 1e-12);
  }
  EXPECT_EQ(rect.SliceCount(160, 90), slices.SliceCount(160, 90));
}

TEST(PositionalRectification, AFarLightIsTheDirectionalOne)
{
  // A light 1e6 away: beta ~ r / D, so columns are uniform in the distance r from the axis.
  const pss::CameraFrustum camera = Camera();
  const glm::dvec3 travel = glm::normalize(glm::dvec3(-0.3, -0.85, -0.43));
  const double far = 1e6;
  const pss::PositionalRectification rect(camera, camera.Eye - far * travel);
  const pss::ReprojectionRectification directional(camera, travel);
  const glm::dvec3 omega = directional.ReferenceRay(0.4);
  const std::vector<double> a = rect.RayTexelBoundaries(omega, 32);
  const glm::dvec4 form = directional.TexelDistanceForm(omega, 32);
  // Columns per unit r differ (BetaMax D against RMax); the steps along the ray are uniform.
  for (int i = 1; i <= 8; ++i)
  {
    EXPECT_NEAR(a[i] / a[1], double(i), 1e-4 * i);
  }
  EXPECT_GT(pss::Rectification::TexelDistance(form, 1), 0.0);
}

TEST(PositionalRectification, TheMethodConvergesToTheExactShadows)
{
  // The whole method with a light above the spheres: the rectified map from the geometry (light
  // rays traced from the light), the prefilter with the angular distances, the evaluation;
  // against the exact transmittance-weighted visibility (shadow rays to the light).
  const pss::test::AnalyticScene scene = pss::test::AnalyticScene::SpheresOverPlane();
  const pss::CameraFrustum camera = pss::test::SpheresCamera();
  const glm::dvec3 light(0.5, 4.5, 0.5);
  const pss::PositionalRectification rect(camera, light);
  const double sigma = 0.1;
  std::mt19937 rng(5);
  std::vector<glm::dvec3> directions;
  std::vector<double> exact;
  for (int i = 0; i < 300; ++i)
  {
    const glm::dvec3 d = pss::test::RandomViewDirection(camera, rng);
    pss::OracleRay ray;
    pss::test::MakeOracleRay(scene, rect, 64, 64, d, ray);
    directions.push_back(d);
    exact.push_back(pss::test::ExactPositionalScatteredFraction(scene, camera.Eye, d, ray.HitDistance, light, sigma, 4000));
  }
  double previous = 1.0;
  for (const int m : { 8, 32 })
  {
    const pss::test::PipelineError e = pss::test::RunPipeline(rect, m, 1024, 512, sigma, directions, exact);
    std::printf("M %d: the method %.4f, a march over the same map %.4f against the exact\n", m,
      e.VersusExact, e.MarchVersusExact);
    EXPECT_LT(e.MarchVersusExact, 0.01) << "the rectified map holds the shadows";
    EXPECT_LT(e.VersusExact, previous) << "more frequencies, less error";
    previous = e.VersusExact;
  }
  EXPECT_LT(previous, 0.03);
}
