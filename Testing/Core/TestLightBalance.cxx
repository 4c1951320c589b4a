// The key and fill lights' balance (LightBalance.h): the peak irradiance of directional lights
// on a white diffuse surface, and the fill scale that keeps a key light and the fill within 1.
#include "LightBalance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
pss::DirectionalLight White(const glm::dvec3& direction, double intensity)
{
  return { direction, glm::dvec3(intensity) };
}

// The largest channel of the irradiance, by brute force over a latitude-longitude grid.
double BruteForcePeak(const std::vector<pss::DirectionalLight>& lights)
{
  double best = 0.0;
  for (int i = 0; i <= 720; ++i)
  {
    for (int j = 0; j < 1440; ++j)
    {
      const double theta = M_PI * i / 720.0, phi = 2.0 * M_PI * j / 1440.0;
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      glm::dvec3 sum(0.0);
      for (const auto& l : lights)
      {
        sum += l.Radiance * std::max(0.0, glm::dot(n, glm::normalize(l.Direction)));
      }
      best = std::max(best, std::max(sum.x, std::max(sum.y, sum.z)));
    }
  }
  return best;
}
}

TEST(LightBalance, OneLightPeaksAtItsIntensity)
{
  EXPECT_NEAR(pss::PeakIrradiance({ White({ 0.3, -2.0, 0.5 }, 0.75) }).x, 0.75, 1e-6);
  EXPECT_EQ(pss::PeakIrradiance({}), glm::dvec3(0.0));
}

TEST(LightBalance, TwoLightsAddAsVectorsWithinTheirCommonHemisphere)
{
  // Perpendicular lights a, b: the peak is |a l1 + b l2| = sqrt(a^2 + b^2), at their bisector.
  const auto peak = pss::PeakIrradiance({ White({ 1, 0, 0 }, 0.6), White({ 0, 1, 0 }, 0.8) });
  EXPECT_NEAR(peak.x, 1.0, 1e-6);
  // Opposite lights never light one surface together: the peak is the larger one.
  EXPECT_NEAR(pss::PeakIrradiance({ White({ 0, 0, 1 }, 0.6), White({ 0, 0, -1 }, 0.8) }).x, 0.8, 1e-6);
}

TEST(LightBalance, ChannelsPeakSeparately)
{
  const auto peak = pss::PeakIrradiance(
    { { { 1, 0, 0 }, { 1.0, 0.0, 0.5 } }, { { 0, 1, 0 }, { 0.0, 1.0, 0.5 } } });
  EXPECT_NEAR(peak.x, 1.0, 1e-6);
  EXPECT_NEAR(peak.y, 1.0, 1e-6);
  EXPECT_NEAR(peak.z, std::sqrt(0.5), 1e-6);
}

TEST(LightBalance, ParaViewsLightKitMatchesABruteForceSearch)
{
  // vtkLightKit's defaults: key 0.75 at (50, 10), fill 0.25 at (-75, -10), back 0.75/3.5 at
  // (0, +-110), the headlight 0.25 along the view.
  const double key = 0.75;
  const std::vector<pss::DirectionalLight> kit = { White(pss::DirectionFromAngles(50, 10), key),
    White(pss::DirectionFromAngles(-75, -10), key / 3.0),
    White(pss::DirectionFromAngles(0, 110), key / 3.5),
    White(pss::DirectionFromAngles(0, -110), key / 3.5), White({ 0, 0, 1 }, key / 3.0) };
  const double brute = BruteForcePeak(kit);
  EXPECT_NEAR(pss::PeakIrradiance(kit).x, brute, 1e-4 * brute);
  EXPECT_GT(brute, 0.9); // the kit alone nearly saturates a surface facing it
}

TEST(LightBalance, TheFillScaleKeepsEverySurfaceWithinOne)
{
  const std::vector<pss::DirectionalLight> fill = { White({ 0.2, 1, 0.3 }, 0.75),
    White({ -1, -0.2, 0.4 }, 0.25), White({ 0, 0, 1 }, 0.25) };
  const glm::dvec3 sun(0.3, -0.8, -0.5);
  for (double sunIntensity : { 0.0, 0.3, 0.7, 1.0, 2.0 })
  {
    const double scale =
      pss::FillLightScale(sunIntensity, pss::PeakIrradiance(fill).x);
    std::vector<pss::DirectionalLight> all = { White(-sun, sunIntensity) };
    for (const auto& l : fill)
    {
      all.push_back({ l.Direction, scale * l.Radiance });
    }
    EXPECT_LE(BruteForcePeak(all), std::max(1.0, sunIntensity) + 1e-9) << sunIntensity;
  }
  EXPECT_EQ(pss::FillLightScale(1.0, 0.9), 0.0);
  EXPECT_EQ(pss::FillLightScale(0.0, 0.5), 1.0); // never brighter than the user's kit
  EXPECT_NEAR(pss::FillLightScale(0.7, 1.2), 0.25, 1e-12);
  EXPECT_EQ(pss::FillLightScale(0.7, 0.0), 1.0);
}
