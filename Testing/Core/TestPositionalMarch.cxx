// The march towards a positional light (PositionalMarch.h): equi-angular segments converge to
// the exact in-scattering where uniform ones miss a light near the ray, the march covers only
// a spot's cone, shadows cut it, and it stays finite where the ray meets the light.
#include "PositionalMarch.h"

#include "ScatteringPhysics.h"
#include "TestLights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace
{
const auto Everywhere = [](const glm::dvec3&) { return true; };

/// Uniform segments over [0, s], the light at their midpoints, each the view's exact weight.
double UniformMarch(const pss::SceneLight& light, const glm::dvec3& origin, const glm::dvec3& omega,
  double s, double sigmaT, double g, int steps)
{
  double sum = 0.0;
  const double dt = s / steps;
  for (int j = 0; j < steps; ++j)
  {
    const glm::dvec3 x = origin + (j + 0.5) * dt * omega;
    sum += std::exp(-sigmaT * j * dt) * pss::OneMinusExp(sigmaT * dt) *
      pss::HenyeyGreensteinPhase(g, glm::dot(light.TravelDirectionAt(x), -omega)) *
      light.FalloffAt(x) * std::exp(-sigmaT * light.DistanceTo(x));
  }
  return sum;
}
}

TEST(PositionalMarch, ConvergesWhereUniformStepsMissTheLight)
{
  // An inverse-square point light 0.01 from a ray 20 long: the falloff's peak is 0.014 wide,
  // a third of a uniform segment at 512 steps.
  const pss::SceneLight light = PointLight({ 7.0, 0.01, 0.0 }, { 1e-4, 0.0, 1.0 });
  const glm::dvec3 o(0.0), omega(1.0, 0.0, 0.0);
  const double s = 20.0, sigma = 0.05, g = 0.3;
  const double exact = pss::UnshadowedInScattering(light, o, omega, s, sigma, g).x;
  for (int steps : { 16, 64, 512 })
  {
    const double marched = pss::MarchedInScattering(light, o, omega, s, sigma, g, steps, Everywhere).x;
    std::printf("%d steps: equi-angular %.2e, uniform %.2e off\n", steps, marched / exact - 1.0,
      UniformMarch(light, o, omega, s, sigma, g, steps) / exact - 1.0);
    // Measured 4.3e-4, 2.3e-4, 3.5e-5 (the exp's fast change in u near the ray's ends, where
    // the light is far, slows the midpoint rule's convergence there).
    EXPECT_NEAR(marched / exact, 1.0, steps >= 512 ? 1e-4 : steps >= 64 ? 5e-4 : 1e-3) << steps << " steps";
  }
  // The scene has the peak the feature is for: uniform segments are far off even at 512
  // (18%, and 50% at 64).
  EXPECT_GT(std::abs(UniformMarch(light, o, omega, s, sigma, g, 512) / exact - 1.0), 0.1);
}

TEST(PositionalMarch, ConvergesWhereThePeakIsBehindTheRay)
{
  // The ray's line passes 0.001 from the light, 10 behind its origin: the peak (0.01 wide) is
  // outside the interval, whose ends' angles about it would both be within 1e-3 of pi / 2.
  const pss::SceneLight light = PointLight({ -10.0, 0.001, 0.0 }, { 1e-4, 0.0, 1.0 });
  const glm::dvec3 o(0.0), omega(1.0, 0.0, 0.0);
  const double exact = pss::UnshadowedInScattering(light, o, omega, 20.0, 0.05, 0.3).x;
  ASSERT_GT(exact, 0.0);
  for (int steps : { 16, 64 })
  {
    EXPECT_NEAR(pss::MarchedInScattering(light, o, omega, 20.0, 0.05, 0.3, steps, Everywhere).x / exact,
      1.0, 1e-3) << steps << " steps";
  }
}

TEST(PositionalMarch, UniformWithoutAnInverseSquareTerm)
{
  // VTK's default attenuation (1, 0, 0): no peak, so the segments are uniform and the march
  // is what uniform steps give, to the midpoint rule's (sigma_t dt)^2 / 24 on the view's exp.
  const pss::SceneLight light = PointLight({ 3.0, 0.5, 0.0 }, { 1.0, 0.0, 0.0 });
  const glm::dvec3 o(0.0), omega(1.0, 0.0, 0.0);
  const double marched = pss::MarchedInScattering(light, o, omega, 10.0, 0.2, 0.0, 64, Everywhere).x;
  EXPECT_NEAR(marched / UniformMarch(light, o, omega, 10.0, 0.2, 0.0, 64), 1.0, 1e-4);
  EXPECT_NEAR(marched / pss::UnshadowedInScattering(light, o, omega, 10.0, 0.2, 0.0).x, 1.0, 1e-3);
}

TEST(PositionalMarch, MarchesOnlyInsideTheSpotsCone)
{
  // A 20-degree spot pointing down across a ray: the cone's hard edges are where the steps
  // begin and end, not inside a segment.
  pss::SceneLight light = PointLight({ 5.0, 2.0, 0.0 }, { 0.0, 0.0, 1.0 });
  light.Type = pss::LightType::Spot;
  light.Direction = { 0.0, -1.0, 0.0 };
  light.ConeAngle = 20.0;
  light.Exponent = 2.0;
  const glm::dvec3 o(0.0), omega(1.0, 0.0, 0.0);
  const double exact = pss::UnshadowedInScattering(light, o, omega, 10.0, 0.1, 0.0).x;
  ASSERT_GT(exact, 0.0);
  EXPECT_NEAR(pss::MarchedInScattering(light, o, omega, 10.0, 0.1, 0.0, 16, Everywhere).x / exact,
    1.0, 1e-3);
  EXPECT_GT(std::abs(UniformMarch(light, o, omega, 10.0, 0.1, 0.0, 16) / exact - 1.0), 0.01);
  // A ray that misses the cone sees nothing.
  EXPECT_EQ(pss::MarchedInScattering(light, { 0.0, 5.0, 0.0 }, omega, 10.0, 0.1, 0.0, 16, Everywhere).x,
    0.0);
}

TEST(PositionalMarch, ShadowsCutTheRay)
{
  // Lit up to x = 6 only: the march equals the exact integral over [0, 6].
  const pss::SceneLight light = PointLight({ 4.0, 0.3, 0.0 }, { 0.2, 0.0, 1.0 });
  const glm::dvec3 o(0.0), omega(1.0, 0.0, 0.0);
  const auto before6 = [](const glm::dvec3& x) { return x.x < 6.0; };
  const double marched = pss::MarchedInScattering(light, o, omega, 10.0, 0.3, 0.2, 2048, before6).x;
  EXPECT_NEAR(marched / pss::UnshadowedInScattering(light, o, omega, 6.0, 0.3, 0.2).x, 1.0, 2e-3);
}

TEST(PositionalMarch, FiniteWhereTheRayMeetsTheLight)
{
  // c0 = 0 and the light on the ray: the integral diverges; the march stays finite.
  const pss::SceneLight light = PointLight({ 2.0, 0.0, 0.0 }, { 0.0, 0.0, 1.0 });
  for (int steps : { 1, 2, 3, 255 })
  {
    const glm::dvec3 l =
      pss::MarchedInScattering(light, glm::dvec3(0.0), { 1.0, 0.0, 0.0 }, 4.0, 0.1, 0.0, steps, Everywhere);
    EXPECT_TRUE(std::isfinite(l.x) && l.x >= 0.0) << steps << " steps";
  }
  pss::SceneLight directional;
  EXPECT_EQ(pss::MarchedInScattering(directional, glm::dvec3(0.0), { 1, 0, 0 }, 4.0, 0.1, 0.0, 8, Everywhere).x, 0.0);
  EXPECT_EQ(pss::MarchedInScattering(light, glm::dvec3(0.0), { 1, 0, 0 }, 4.0, 0.1, 0.0, 0, Everywhere).x, 0.0);
  EXPECT_EQ(pss::MarchedInScattering(light, glm::dvec3(0.0), { 1, 0, 0 }, 0.0, 0.1, 0.0, 8, Everywhere).x, 0.0);
}
