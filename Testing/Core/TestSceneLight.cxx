// The core's light model (SceneLight.h): VTK's falloff, the cone, and the exact unshadowed
// in-scattering against closed forms.
#include "SceneLight.h"

#include "ScatteringPhysics.h"
#include "TestLights.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;
}

TEST(SceneLight, FalloffIsVtksSurfaceShading)
{
  pss::SceneLight spot = PointLight({ 0, 0, 0 }, { 0.5, 0.25, 0.125 });
  spot.Type = pss::LightType::Spot;
  spot.Direction = { 0, 0, 1 };
  spot.ConeAngle = 30.0;
  spot.Exponent = 2.0;
  const glm::dvec3 x(0.0, std::sin(0.3), std::cos(0.3)); // 0.3 rad = 17.2 deg off the axis
  const double d = 2.0;
  EXPECT_NEAR(spot.FalloffAt(d * x), std::pow(std::cos(0.3), 2.0) / (0.5 + 0.25 * d + 0.125 * d * d), 1e-14);
  EXPECT_EQ(spot.FalloffAt({ 0.0, 1.0, 1.0 }), 0.0) << "45 degrees is outside a 30-degree cone";
  EXPECT_EQ(spot.FalloffAt({ 0.0, 0.0, -1.0 }), 0.0) << "behind the spot";
  const pss::SceneLight point = PointLight({ 1, 2, 3 }, { 0, 0, 1 });
  EXPECT_NEAR(point.FalloffAt({ 1, 2, 5 }), 0.25, 1e-15) << "inverse square";
  EXPECT_NEAR(glm::length(point.TravelDirectionAt({ 4, 6, 3 }) - glm::dvec3(0.6, 0.8, 0.0)), 0.0, 1e-15);
  pss::SceneLight sun;
  EXPECT_EQ(sun.FalloffAt({ 7, 8, 9 }), 1.0);
  EXPECT_EQ(sun.DistanceTo({ 7, 8, 9 }), 0.0);
}

TEST(SceneLight, DirectionalMatchesTheClosedForm)
{
  pss::SceneLight sun;
  sun.Direction = glm::normalize(glm::dvec3(0.3, -0.8, -0.5));
  sun.Irradiance = { 1.0, 0.5, 0.25 };
  const glm::dvec3 omega = glm::normalize(glm::dvec3(0.1, 0.2, -1.0));
  const glm::dvec3 got = pss::UnshadowedInScattering(sun, { 0, 0, 0 }, omega, 7.0, 0.3, 0.4);
  const double expected = pss::HenyeyGreensteinPhase(0.4, glm::dot(sun.Direction, -omega)) *
    pss::OneMinusExp(0.3 * 7.0);
  EXPECT_NEAR(got.x, expected, 1e-15);
  EXPECT_NEAR(got.z, 0.25 * expected, 1e-15);
}

TEST(SceneLight, InverseSquarePointLightMatchesTheClosedForm)
{
  // A ray passing a point light at distance h, closest at t0, in a thin medium: the
  // integrand is sigma_t / (4 pi (h^2 + (t - t0)^2)) (isotropic, exp -> 1), whose integral
  // is sigma_t (atan((s - t0) / h) + atan(t0 / h)) / (4 pi h).
  const double h = 0.5, t0 = 3.0, s = 10.0, sigma = 1e-9;
  const pss::SceneLight light = PointLight({ t0, h, 0.0 }, { 0, 0, 1 });
  const double got = pss::UnshadowedInScattering(light, { 0, 0, 0 }, { 1, 0, 0 }, s, sigma, 0.0).x;
  const double expected = sigma * (std::atan((s - t0) / h) + std::atan(t0 / h)) / (4.0 * Pi * h);
  EXPECT_NEAR(got / expected, 1.0, 1e-7);
}

TEST(SceneLight, AttenuationOnTheWayFromTheLightMatchesTheClosedForm)
{
  // A ray starting at the light, no distance falloff: d = t, and the integral of
  // sigma_t f exp(-2 sigma_t t) is f (1 - exp(-2 sigma_t s)) / 2.
  const pss::SceneLight light = PointLight({ 0, 0, 0 }, { 1, 0, 0 });
  const double sigma = 0.7, s = 3.0, g = 0.5;
  const glm::dvec3 omega(0, 0, 1);
  const double got = pss::UnshadowedInScattering(light, { 0, 0, 0 }, omega, s, sigma, g).x;
  // The light travels along omega, towards the camera is -omega: cos = -1.
  const double expected = pss::HenyeyGreensteinPhase(g, -1.0) * 0.5 * pss::OneMinusExp(2.0 * sigma * s);
  EXPECT_NEAR(got / expected, 1.0, 1e-9);
}

TEST(SceneLight, SpotConeIntervals)
{
  pss::SceneLight spot = PointLight({ 0, 0, 0 }, { 1, 0, 0 });
  spot.Type = pss::LightType::Spot;
  spot.Direction = { 0, 0, 1 };
  spot.ConeAngle = 45.0;
  spot.Exponent = 0.0;
  // A ray along x at z = 2 crosses the 45-degree cone at x = -2 and x = 2.
  const auto inside = spot.InsideIntervals({ -5, 0, 2 }, { 1, 0, 0 }, 10.0);
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_NEAR(inside[0].x, 3.0, 1e-12);
  EXPECT_NEAR(inside[0].y, 7.0, 1e-12);
  // A ray that never enters the cone (behind the spot) scatters nothing.
  EXPECT_TRUE(spot.InsideIntervals({ -5, 0, -2 }, { 1, 0, 0 }, 10.0).empty());
  EXPECT_EQ(pss::UnshadowedInScattering(spot, { -5, 0, -2 }, { 1, 0, 0 }, 10.0, 0.3, 0.0).x, 0.0);
  // Inside the cone, exponent 0: the point light's integrand on [3, 7] only.
  const pss::SceneLight point = PointLight({ 0, 0, 0 }, { 1, 0, 0 });
  const double inSpot = pss::UnshadowedInScattering(spot, { -5, 0, 2 }, { 1, 0, 0 }, 10.0, 0.3, 0.2).x;
  const double pointPart = pss::UnshadowedInScattering(point, { -2, 0, 2 }, { 1, 0, 0 }, 4.0, 0.3, 0.2).x *
    std::exp(-0.3 * 3.0); // the first 3 units' transmittance
  EXPECT_NEAR(inSpot / pointPart, 1.0, 1e-8);
}

TEST(SceneLight, FiniteAtTheExtremes)
{
  const pss::SceneLight light = PointLight({ 0, 0, 0 }, { 0, 0, 1 });
  // The ray through the light itself (1/d^2 unbounded at one point), and huge optical depths.
  for (const double sigma : { 1e-9, 1.0, 1e4 })
  {
    const double v = pss::UnshadowedInScattering(light, { -1, 0, 0 }, { 1, 0, 0 }, 2.0, sigma, 0.9).x;
    EXPECT_TRUE(std::isfinite(v)) << sigma;
    EXPECT_GE(v, 0.0);
  }
}

namespace
{
/// A Width x Height pattern whose texel (i, j) is (i, j, 1) / 8.
pss::LightPattern Ramp(int width, int height)
{
  pss::LightPattern p;
  p.Width = width;
  p.Height = height;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      p.Rgb.insert(p.Rgb.end(), { i / 8.0f, j / 8.0f, 1.0f / 8.0f });
    }
  }
  return p;
}
}

TEST(LightPattern, SamplesAsOpenGLsLinearFilter)
{
  const pss::LightPattern p = Ramp(4, 2);
  // Texel centres at (i + 0.5) / 4: exact there, linear between.
  EXPECT_NEAR(p.Sample({ 0.375, 0.25 }, false).x, 1.0 / 8.0, 1e-12);
  EXPECT_NEAR(p.Sample({ 0.5, 0.25 }, false).x, 1.5 / 8.0, 1e-12);
  EXPECT_NEAR(p.Sample({ 0.5, 0.5 }, false).y, 0.5 / 8.0, 1e-12);
  // The edge: the border texel continues outside (GL_CLAMP_TO_EDGE); a repeat blends across.
  EXPECT_NEAR(p.Sample({ 0.0, 0.25 }, false).x, 0.0, 1e-12);
  EXPECT_NEAR(p.Sample({ 7.0, 0.25 }, false).x, 3.0 / 8.0, 1e-12);
  EXPECT_NEAR(p.Sample({ -1e30, 0.25 }, false).x, 0.0, 1e-12);
  EXPECT_NEAR(p.Sample({ 0.0, 0.25 }, true).x, 1.5 / 8.0, 1e-12) << "between texel 3 and texel 0";
  EXPECT_NEAR(p.Sample({ 1.375, 0.25 }, true).x, 1.0 / 8.0, 1e-12);
  EXPECT_NEAR(p.Mean().x, 1.5 / 8.0, 1e-7);
  EXPECT_NEAR(p.Mean().y, 0.5 / 8.0, 1e-7);
  EXPECT_NEAR(p.Max(), 3.0 / 8.0, 1e-7);
  EXPECT_FALSE(p.IsGrey());
  pss::LightPattern grey;
  grey.Width = 2;
  grey.Height = 1;
  grey.Rgb = { 0.25f, 0.25f, 0.25f, 1.0f, 1.0f, 1.0f };
  EXPECT_TRUE(grey.IsGrey());
}

TEST(LightPattern, SpotProjectsItsImageOverTheCone)
{
  pss::SceneLight spot = PointLight({ 1, 2, 3 }, { 1, 0, 0 });
  spot.Type = pss::LightType::Spot;
  spot.Direction = { 0, 0, -1 };
  spot.ConeAngle = 30.0;
  spot.Pattern = std::make_shared<pss::LightPattern>(Ramp(4, 2));
  glm::dvec3 right, up;
  spot.PatternFrame(right, up);
  EXPECT_NEAR(glm::length(up - glm::dvec3(0, 1, 0)), 0.0, 1e-15) << "world +Y as up";
  EXPECT_NEAR(glm::length(right - glm::dvec3(1, 0, 0)), 0.0, 1e-15) << "looking down -Z, +X is right";
  glm::dvec2 uv = spot.PatternCoordinates(spot.Position + 5.0 * spot.Direction);
  EXPECT_NEAR(glm::length(uv - glm::dvec2(0.5)), 0.0, 1e-15) << "the axis is the image's centre";
  // This image is twice as wide as high: the cone's diameter spans its height, its edge up
  // reaches the image's top, at any distance; to the right it reaches halfway to the side.
  const double t = std::tan(30.0 * Pi / 180.0);
  for (const double d : { 0.5, 3.0, 40.0 })
  {
    uv = spot.PatternCoordinates(spot.Position + d * (spot.Direction + t * up));
    EXPECT_NEAR(uv.x, 0.5, 1e-12);
    EXPECT_NEAR(uv.y, 1.0, 1e-12);
    uv = spot.PatternCoordinates(spot.Position + d * (spot.Direction + t * right));
    EXPECT_NEAR(uv.x, 0.75, 1e-12);
  }
  // Behind the spot: far out on the side the point lies, so that the edge continues.
  uv = spot.PatternCoordinates(spot.Position - spot.Direction + 0.1 * right);
  EXPECT_GT(uv.x, 1e3);
  EXPECT_NEAR(glm::length(spot.PatternAt(spot.Position - spot.Direction + 0.1 * right) -
                spot.Pattern->Sample({ 1.0, 0.5 }, false)), 0.0, 1e-12);
  // A spot along Y takes +Z as up.
  spot.Direction = { 0, -1, 0 };
  spot.PatternFrame(right, up);
  EXPECT_NEAR(glm::length(up - glm::dvec3(0, 0, 1)), 0.0, 1e-15);
  EXPECT_NEAR(glm::dot(right, spot.Direction), 0.0, 1e-15);
  // A point light has no pattern.
  spot.Type = pss::LightType::Point;
  EXPECT_FALSE(spot.HasPattern());
  EXPECT_EQ(spot.PatternAt({ 9, 9, 9 }), glm::dvec3(1.0));
}

TEST(LightPattern, DirectionalTilesAlongItsLightRays)
{
  pss::SceneLight sun;
  sun.Direction = glm::normalize(glm::dvec3(0.3, -0.8, -0.5));
  sun.Pattern = std::make_shared<pss::LightPattern>(Ramp(4, 2));
  sun.PatternCenter = { 1, 1, 1 };
  sun.PatternWidth = 2.0;
  glm::dvec3 right, up;
  sun.PatternFrame(right, up);
  glm::dvec2 uv = sun.PatternCoordinates(sun.PatternCenter + 7.0 * sun.Direction);
  EXPECT_NEAR(glm::length(uv - glm::dvec2(0.5)), 0.0, 1e-14) << "constant along a light ray";
  uv = sun.PatternCoordinates(sun.PatternCenter + 0.5 * right + 0.25 * up);
  EXPECT_NEAR(uv.x, 0.75, 1e-14);
  EXPECT_NEAR(uv.y, 0.75, 1e-14) << "a height of half the width";
  EXPECT_NEAR(glm::length(sun.PatternAt(sun.PatternCenter + 2.0 * right) -
                sun.PatternAt(sun.PatternCenter)), 0.0, 1e-12) << "repeats every width";
}

TEST(LightPattern, WeightsTheExactInScatteringPerChannel)
{
  // A uniform pattern scales each channel; a ray in the dark half of a two-texel pattern gets
  // no light, one in the lit half all of it.
  pss::SceneLight spot = PointLight({ 0, 0, 0 }, { 0.2, 0.0, 0.1 });
  spot.Type = pss::LightType::Spot;
  spot.Direction = { 0, 0, -1 };
  spot.ConeAngle = 40.0;
  const glm::dvec3 origin(0.3, 0.2, 2.0);
  const glm::dvec3 omega = glm::normalize(glm::dvec3(-0.1, -0.05, -1.0));
  const glm::dvec3 plain = pss::UnshadowedInScattering(spot, origin, omega, 9.0, 0.2, 0.3, 1e-10);
  pss::LightPattern uniform;
  uniform.Width = uniform.Height = 1;
  uniform.Rgb = { 1.0f, 0.5f, 0.25f };
  spot.Pattern = std::make_shared<pss::LightPattern>(uniform);
  const glm::dvec3 tinted = pss::UnshadowedInScattering(spot, origin, omega, 9.0, 0.2, 0.3, 1e-10);
  EXPECT_GT(plain.x, 1e-3);
  EXPECT_NEAR(tinted.x, plain.x, 1e-8 * plain.x);
  EXPECT_NEAR(tinted.y, 0.5 * plain.x, 1e-8 * plain.x);
  EXPECT_NEAR(tinted.z, 0.25 * plain.x, 1e-8 * plain.x);

  pss::SceneLight sun;
  sun.Direction = { 0, 0, -1 };
  sun.PatternWidth = 2.0;
  pss::LightPattern halves;
  halves.Width = 64;
  halves.Height = 64;
  for (int j = 0; j < 64; ++j)
  {
    for (int i = 0; i < 64; ++i)
    {
      const float lit = i < 32 ? 0.0f : 1.0f;
      halves.Rgb.insert(halves.Rgb.end(), { lit, lit, lit });
    }
  }
  sun.Pattern = std::make_shared<pss::LightPattern>(halves);
  const glm::dvec3 down = glm::normalize(glm::dvec3(0.0, 0.2, -1.0)); // keeps its x
  EXPECT_NEAR(pss::UnshadowedInScattering(sun, { -0.5, 0, 0 }, down, 5.0, 0.2, 0.0).x, 0.0, 1e-12);
  EXPECT_NEAR(pss::UnshadowedInScattering(sun, { 0.5, 0, 0 }, down, 5.0, 0.2, 0.0).x,
    pss::OneMinusExp(1.0) * pss::HenyeyGreensteinPhase(0.0, glm::dot(sun.Direction, -down)), 1e-9);
}
