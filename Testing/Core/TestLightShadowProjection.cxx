// The standard shadow map of a directional light (LightShadowProjection.h): it encloses the
// camera frustum's blockers, its depth is linear in v, and it is tight where the scene is.
#include "AnalyticScene.h"
#include "LightShadowProjection.h"

#include <gtest/gtest.h>

#include <random>

using namespace pss;
using namespace pss::test;

namespace
{
glm::dvec3 Clip(const DirectionalShadowProjection& s, const glm::dvec3& x)
{
  const glm::dvec4 c = s.WorldToClip * glm::dvec4(x, 1.0);
  EXPECT_DOUBLE_EQ(c.w, 1.0); // orthographic
  return glm::dvec3(c);
}
}

TEST(LightShadowProjection, FrustumInsideWithoutSceneAndDepthLinearInV)
{
  std::mt19937 rng(5);
  for (int c = 0; c < 200; ++c)
  {
    const RandomConfiguration cfg = MakeRandomConfiguration(rng);
    const DirectionalShadowProjection s = MakeDirectionalShadowProjection(cfg.Camera, cfg.Light, nullptr);
    EXPECT_FALSE(s.HasBlockers);
    for (int r = 0; r < 20; ++r)
    {
      const glm::dvec3 omega = RandomViewDirection(cfg.Camera, rng);
      const double t = cfg.Camera.Far / glm::dot(omega, cfg.Camera.Forward) *
        std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      const glm::dvec3 x = cfg.Camera.Eye + t * omega;
      const glm::dvec3 p = Clip(s, x);
      ASSERT_LE(glm::abs(p.x), 1.0 + 1e-9);
      ASSERT_LE(glm::abs(p.y), 1.0 + 1e-9);
      ASSERT_LE(glm::abs(p.z), 1.0 + 1e-9);
      // Window depth back to v = (x - eye).L exactly: the rectification relies on it.
      const double v = glm::dot(x - cfg.Camera.Eye, s.Frame.Light);
      ASSERT_NEAR(s.DepthToV(0.5 * p.z + 0.5), v, 1e-9 * (s.VFar - s.VNear));
    }
  }
}

TEST(LightShadowProjection, TightAroundTheSceneAndReachesUpstreamBlockers)
{
  // Spheres scene: a wide ground plane, the light from above. The map must cover a blocker
  // high above the frustum (upstream), and shrink laterally to the scene where it is smaller.
  const CameraFrustum camera = SpheresCamera(1.0, 16.0 / 9.0);
  const glm::dvec3 light = glm::normalize(glm::dvec3(-0.3, -0.85, -0.43));
  const double bounds[6] = { -3, 3, 0, 50, -3, 3 }; // a tall thin tower
  const DirectionalShadowProjection s = MakeDirectionalShadowProjection(camera, light, bounds);
  const DirectionalShadowProjection loose = MakeDirectionalShadowProjection(camera, light, nullptr);
  ASSERT_TRUE(s.HasBlockers);
  EXPECT_LT(s.VNear, loose.VNear); // the tower's top is upstream of the whole frustum
  EXPECT_LT(s.UMax - s.UMin, loose.UMax - loose.UMin);
  EXPECT_LT(s.WMax - s.WMin, loose.WMax - loose.WMin);
  for (int i = 0; i < 8; ++i)
  {
    const glm::dvec3 corner{ bounds[(i & 1) ? 1 : 0], bounds[(i & 2) ? 3 : 2], bounds[(i & 4) ? 5 : 4] };
    EXPECT_GE(Clip(s, corner).z, -1.0 - 1e-9) << "corner " << i << " clipped at the near plane";
  }
  // A scene beside the frustum: nothing can shadow it.
  const double away[6] = { 500, 501, 0, 1, 500, 501 };
  EXPECT_FALSE(MakeDirectionalShadowProjection(camera, light, away).HasBlockers);
}

TEST(PositionalShadowFaces, EveryPointIsInsideItsCubeFace)
{
  pss::SceneLight point;
  point.Type = pss::LightType::Point;
  point.Position = { 1.0, 2.0, -0.5 };
  const pss::CameraFrustum camera = pss::CameraFrustum::LookAt(
    { 0, 4, 11 }, { 0, 1, 0 }, { 0, 1, 0 }, 40.0, 16.0 / 9.0, 0.5, 30.0);
  const double bounds[6] = { -15, 15, 0, 3, -15, 15 };
  const std::vector<pss::PositionalShadowFace> faces =
    pss::MakePositionalShadowFaces(point, camera, bounds);
  ASSERT_EQ(faces.size(), 6u);
  for (int i = 0; i < 1000; ++i)
  {
    // Points spread over the scene box (a fixed pseudo-random sequence).
    const glm::dvec3 x(-15.0 + 30.0 * std::fmod(i * 0.618034, 1.0), 3.0 * std::fmod(i * 0.414214, 1.0),
      -15.0 + 30.0 * std::fmod(i * 0.732051, 1.0));
    const int f = pss::CubeFaceOf(x - point.Position);
    const glm::dvec4 clip = faces[f].WorldToClip * glm::dvec4(x, 1.0);
    ASSERT_GT(clip.w, 0.0);
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    EXPECT_LE(std::abs(ndc.x), 1.0 + 1e-9);
    EXPECT_LE(std::abs(ndc.y), 1.0 + 1e-9);
    EXPECT_LE(std::abs(ndc.z), 1.0) << "within the depth range";
  }
  // A narrow spot pointing down reaches only the -y face and the four side faces' edges.
  pss::SceneLight spot = point;
  spot.Type = pss::LightType::Spot;
  spot.Direction = { 0, -1, 0 };
  spot.ConeAngle = 20.0;
  const auto spotFaces = pss::MakePositionalShadowFaces(spot, camera, bounds);
  ASSERT_EQ(spotFaces.size(), 1u);
  EXPECT_EQ(spotFaces[0].Face, 3);
}

TEST(LightShadowProjection, OneSizeRuleForEveryMethod)
{
  // Resampled into a rectified map: twice its larger side, within [512, the maximum].
  EXPECT_EQ(pss::StandardShadowMapSize(960, false), 1920);
  EXPECT_EQ(pss::StandardShadowMapSize(100, false), 512);
  EXPECT_EQ(pss::StandardShadowMapSize(4000, false), pss::MaximumStandardShadowMapSize);
  EXPECT_EQ(pss::StandardShadowMapSize(1100, true), pss::MaximumShadowFaceSize);
  EXPECT_EQ(pss::StandardShadowMapSize(400, true), 800);
  // The ray march, with no rectified map: half the maximum.
  EXPECT_EQ(pss::StandardShadowMapSize(0, false), 2048);
  EXPECT_EQ(pss::StandardShadowMapSize(0, true), 1024);
}
