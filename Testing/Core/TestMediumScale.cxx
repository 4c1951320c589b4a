// The medium stated relative to the scene and the look diagnostics (MediumScale.h).
#include "MediumScale.h"
#include "ScatteringPhysics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
void ScaledBox(double k, double out[6])
{
  const double unit[6] = { -1.0, 3.0, 0.0, 2.0, -0.5, 0.5 };
  for (int i = 0; i < 6; ++i)
  {
    out[i] = k * unit[i];
  }
}
}

TEST(MediumScale, OpticalDepthAcrossTheSceneIsTheSameAtEveryScale)
{
  const double tau = 0.3;
  for (double k : { 1e-6, 1e-3, 1.0, 235.0, 1e6 })
  {
    double box[6];
    ScaledBox(k, box);
    const glm::dvec3 eye = k * glm::dvec3(10.0, 1.0, 0.0);
    const double longest = pss::DistanceToFarthestCorner(eye, box);
    EXPECT_NEAR(longest, k * std::sqrt(121.0 + 1.0 + 0.25), 1e-12 * k);
    const double sigmaT = pss::ExtinctionFromOpticalDepth(tau, longest, 1.0);
    // The transmittance along the longest ray does not depend on the scene's unit.
    EXPECT_NEAR(pss::Transmittance(sigmaT, longest), std::exp(-tau), 1e-12) << "scale " << k;
    // And the scene and its scaled copy see the same optical depth at the same relative spot.
    EXPECT_NEAR(sigmaT * pss::DistanceToBox(eye, box), tau * 7.0 / std::sqrt(122.25), 1e-9);
  }
}

TEST(MediumScale, DegenerateScenesFallBackAndNeverGiveInf)
{
  const double point[6] = { 1, 1, 2, 2, 3, 3 };
  EXPECT_EQ(pss::DistanceToFarthestCorner(glm::dvec3(1.0, 2.0, 3.0), point), 0.0);
  EXPECT_DOUBLE_EQ(pss::ExtinctionFromOpticalDepth(0.5, 0.0, 10.0), 0.05);
  const double empty[6] = { 1, -1, 1, -1, 1, -1 }; // vtkMath::UninitializeBounds
  EXPECT_EQ(pss::DistanceToFarthestCorner(glm::dvec3(0.0), empty), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double bad[6] = { 0, nan, 0, 1, 0, 1 };
  EXPECT_EQ(pss::DistanceToFarthestCorner(glm::dvec3(0.0), bad), 0.0);
  EXPECT_EQ(pss::ExtinctionFromOpticalDepth(0.5, 0.0, 0.0), 0.0);
  EXPECT_EQ(pss::ExtinctionFromOpticalDepth(0.5, nan, nan), 0.0);
  EXPECT_EQ(pss::ExtinctionFromOpticalDepth(0.0, 2.0, 1.0), 0.0);
  EXPECT_EQ(pss::ExtinctionFromOpticalDepth(nan, 2.0, 1.0), 0.0);
  // A huge depth over a denormal length overflows to Inf: vacuum instead.
  EXPECT_EQ(pss::ExtinctionFromOpticalDepth(1e300, 1e-300, 1.0), 0.0);
}

TEST(MediumScale, BoxDistances)
{
  const double box[6] = { 0, 2, 0, 2, 0, 2 };
  EXPECT_EQ(pss::DistanceToBox(glm::dvec3(1.0), box), 0.0);
  EXPECT_DOUBLE_EQ(pss::DistanceToBox(glm::dvec3(5.0, 1.0, 1.0), box), 3.0);
  EXPECT_DOUBLE_EQ(pss::DistanceToBox(glm::dvec3(3.0, 3.0, 1.0), box), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(pss::DistanceToFarthestCorner(glm::dvec3(1.0), box), std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(pss::DistanceToFarthestCorner(glm::dvec3(-1.0, 0.0, 0.0), box), std::sqrt(9.0 + 8.0));
}

TEST(MediumScale, OpaqueOnlyWhenEverySurfaceIsFoggedOut)
{
  // A ParaView user's case: the Wavelet contour 200 units away, sigma_t 0.05 per unit.
  const double box[6] = { -10, 10, -10, 10, -10, 10 };
  pss::CameraFrustum camera = pss::CameraFrustum::LookAt(
    glm::dvec3(0.0, 0.0, 210.0), glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0), 30.0, 1.0, 1.0, 500.0);
  const double d = pss::NearestRayDistance(camera, box);
  EXPECT_DOUBLE_EQ(d, 200.0);
  EXPECT_TRUE(pss::IsMediumOpaque(0.05, d));   // e^-10
  EXPECT_FALSE(pss::IsMediumOpaque(0.005, d)); // e^-1
  // Inside the box a surface may be at any distance: never claimed opaque.
  camera.Eye = glm::dvec3(0.0);
  EXPECT_EQ(pss::NearestRayDistance(camera, box), 0.0);
  EXPECT_FALSE(pss::IsMediumOpaque(1e6, 0.0));
  // The threshold itself: transmittance just above and below 1e-3 at distance 200.
  const double critical = -std::log(pss::OpaqueTransmittance) / 200.0;
  EXPECT_FALSE(pss::IsMediumOpaque(0.999 * critical, 200.0));
  EXPECT_TRUE(pss::IsMediumOpaque(1.001 * critical, 200.0));
  // A parallel camera's rays start on its plane: the box 200 ahead of it, off to the side of
  // the eye, is still 200 along every ray (the eye's distance, 250, would overstate it).
  pss::CameraFrustum parallel = pss::CameraFrustum::LookAt(
    glm::dvec3(150.0, 0.0, 210.0), glm::dvec3(150.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0), 30.0, 1.0, 1.0, 500.0);
  parallel.Parallel = true;
  parallel.ParallelScale = 200.0;
  EXPECT_DOUBLE_EQ(pss::NearestRayDistance(parallel, box), 200.0);
}

TEST(MediumScale, PhaseMaximumBoundsEveryAngle)
{
  for (double g : { -0.99, -0.5, 0.0, 0.3, 0.9 })
  {
    const double top = pss::MaxHenyeyGreensteinPhase(g);
    for (int i = 0; i <= 100; ++i)
    {
      const double c = -1.0 + 0.02 * i;
      EXPECT_LE(pss::HenyeyGreensteinPhase(g, c), top * (1.0 + 1e-12)) << g << " " << c;
    }
    EXPECT_NEAR(top, pss::HenyeyGreensteinPhase(g, g >= 0.0 ? 1.0 : -1.0), 1e-12);
  }
  EXPECT_DOUBLE_EQ(pss::MaxHenyeyGreensteinPhase(0.0), pss::IsotropicPhase());
}

TEST(MediumScale, InScatteredBoundCoversTheClosedForm)
{
  // The unshadowed closed form (docs/physics.md) at any ray length and angle stays under
  // the bound, and the bound is reached by the brightest, longest ray.
  const double sigmaT = 0.02, scale = 3.0, g = 0.4, longest = 150.0;
  const double bound = pss::MaxInScatteredRadiance(scale, sigmaT, g, longest);
  for (double s : { 1.0, 50.0, 150.0 })
  {
    for (double c : { -1.0, 0.0, 1.0 })
    {
      const double value =
        scale * pss::HenyeyGreensteinPhase(g, c) * pss::UnshadowedScatteredFraction(1.0, sigmaT, s);
      EXPECT_LE(value, bound * (1.0 + 1e-12));
    }
  }
  EXPECT_NEAR(bound,
    scale * pss::HenyeyGreensteinPhase(g, 1.0) * pss::UnshadowedScatteredFraction(1.0, sigmaT, longest),
    1e-12);
  EXPECT_EQ(pss::MaxInScatteredRadiance(scale, 0.0, g, longest), 0.0);
}
