// Height fog (HeightFog.h): its extinction, its closed-form optical depths against quadrature,
// their limits and extremes, and the single-scattering fraction against closed forms.
#include "HeightFog.h"
#include "ScatteringPhysics.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace
{
pss::HeightFog Fog(double sigma0, double scaleHeight, double height0 = 0.0)
{
  pss::HeightFog fog;
  fog.Sigma0 = sigma0;
  fog.ScaleHeight = scaleHeight;
  fog.Height0 = height0;
  return fog;
}

/// Composite Simpson over [a, b] in n (even) intervals of the fog's sigma_t along the ray.
double SimpsonDepth(const pss::HeightFog& fog, const glm::dvec3& o, const glm::dvec3& w, double a,
  double b, int n)
{
  const double h = (b - a) / n;
  double sum = fog.ExtinctionAt(o + a * w) + fog.ExtinctionAt(o + b * w);
  for (int i = 1; i < n; ++i)
  {
    sum += (i % 2 ? 4.0 : 2.0) * fog.ExtinctionAt(o + (a + i * h) * w);
  }
  return sum * h / 3.0;
}
}

TEST(HeightFog, ExtinctionFallsByEPerScaleHeight)
{
  const pss::HeightFog fog = Fog(0.2, 3.0, 1.5);
  EXPECT_DOUBLE_EQ(fog.ExtinctionAt({ 7.0, 1.5, -2.0 }), 0.2);
  EXPECT_NEAR(fog.ExtinctionAt({ 0.0, 4.5, 0.0 }), 0.2 / std::exp(1.0), 1e-15);
  EXPECT_NEAR(fog.ExtinctionAt({ 0.0, -1.5, 0.0 }), 0.2 * std::exp(1.0), 1e-14);
  pss::HeightFog tilted = fog;
  tilted.Up = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
  EXPECT_NEAR(tilted.ExtinctionAt(tilted.Up * 4.5), 0.2 / std::exp(1.0), 1e-15);
}

TEST(HeightFog, OpticalDepthMatchesQuadratureAlongAnyRay)
{
  const pss::HeightFog fog = Fog(0.05, 2.0, 0.5);
  const glm::dvec3 origin(1.0, 3.0, -2.0);
  for (const glm::dvec3& d : { glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0),
         glm::dvec3(1, -0.3, 0.2), glm::dvec3(-0.4, 0.8, 1.0), glm::dvec3(0.3, 1e-9, 1.0) })
  {
    const glm::dvec3 w = glm::normalize(d);
    for (double b : { 1e-6, 0.5, 4.0, 20.0 })
    {
      const double exact = fog.OpticalDepth(origin, w, 0.25 * b, b);
      const double quadrature = SimpsonDepth(fog, origin, w, 0.25 * b, b, 4000);
      EXPECT_NEAR(exact, quadrature, 1e-10 * quadrature) << "direction " << w.x << " " << w.y
                                                           << " " << w.z << ", b " << b;
    }
  }
}

TEST(HeightFog, OpticalDepthIntegratesTheBoundedExtinction)
{
  // From 1 below h0 with H = 0.01 the exponent starts at 100, over the bound of 80: sigma_t is
  // constant up to 0.8 below h0, then falls (ExtinctionAt's clamp, integrated exactly).
  const pss::HeightFog fog = Fog(1e-30, 0.01);
  const glm::dvec3 origin(0.0, -1.0, 0.0), up(0.0, 1.0, 0.0);
  const double exact = fog.OpticalDepth(origin, up, 0.0, 1.0);
  const double bound = 1e-30 * std::exp(pss::HeightFog::MaximumExponent);
  EXPECT_NEAR(exact, bound * (0.2 + 0.01), 1e-12 * exact);
  EXPECT_NEAR(exact, SimpsonDepth(fog, origin, up, 0.0, 1.0, 200000), 1e-6 * exact);
  EXPECT_NEAR(fog.OpticalDepth(origin, { 1.0, 0.0, 0.0 }, 0.0, 3.0), 3.0 * bound, 1e-12 * bound)
    << "a level ray under the bound";
  // The light's depth from there integrates the same bounded extinction, to infinity.
  EXPECT_NEAR(fog.OpticalDepthTowardsLight(origin, up), bound * (0.2 + 0.01), 1e-12 * exact);
  const glm::dvec3 slant = glm::normalize(glm::dvec3(1.0, 2.0, 0.0));
  EXPECT_NEAR(fog.OpticalDepthTowardsLight(origin, slant), fog.OpticalDepth(origin, slant, 0.0, 10.0),
    1e-12 * exact);
}

TEST(HeightFog, OpticalDepthIsAdditiveAndTheSameBothWays)
{
  const pss::HeightFog fog = Fog(0.3, 0.7);
  const glm::dvec3 origin(0.0, 2.0, 0.0);
  const glm::dvec3 w = glm::normalize(glm::dvec3(1.0, -0.6, 0.0));
  const double whole = fog.OpticalDepth(origin, w, 0.0, 5.0);
  EXPECT_NEAR(fog.OpticalDepth(origin, w, 0.0, 1.7) + fog.OpticalDepth(origin, w, 1.7, 5.0), whole,
    1e-13 * whole);
  const glm::dvec3 end = origin + 5.0 * w;
  EXPECT_NEAR(fog.OpticalDepth(end, -w, 0.0, 5.0), whole, 1e-13 * whole);
}

TEST(HeightFog, AHorizontalRayAndAVeryTallFogAreHomogeneous)
{
  const pss::HeightFog fog = Fog(0.1, 2.0);
  const glm::dvec3 origin(0.0, 1.0, 0.0);
  EXPECT_NEAR(fog.OpticalDepth(origin, { 1.0, 0.0, 0.0 }, 0.0, 8.0), fog.ExtinctionAt(origin) * 8.0,
    1e-15);
  const pss::HeightFog tall = Fog(0.1, 1e12);
  EXPECT_NEAR(tall.OpticalDepth(origin, glm::normalize(glm::dvec3(1.0, 1.0, 0.0)), 0.0, 8.0), 0.8,
    1e-10);
}

TEST(HeightFog, TheLightsDepthIsTheRayToInfinity)
{
  const pss::HeightFog fog = Fog(0.08, 1.5, 0.3);
  const glm::dvec3 x(2.0, 1.0, -1.0);
  const glm::dvec3 towards = glm::normalize(glm::dvec3(0.4, 0.9, -0.2));
  // Beyond 200 scale heights along the ray the rest is below e^-80 of the whole.
  EXPECT_NEAR(fog.OpticalDepthTowardsLight(x, towards), fog.OpticalDepth(x, towards, 0.0, 1e3),
    1e-13);
  EXPECT_NEAR(fog.OpticalDepthTowardsLight(x, fog.Up), fog.ExtinctionAt(x) * 1.5, 1e-15);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fog.OpticalDepthTowardsLight(x, { 1.0, 0.0, 0.0 }), inf) << "from the horizon";
  EXPECT_EQ(fog.OpticalDepthTowardsLight(x, { 0.0, -1.0, 0.0 }), inf) << "from below";
  EXPECT_EQ(Fog(0.0, 1.5).OpticalDepthTowardsLight(x, { 0.0, -1.0, 0.0 }), 0.0) << "no fog";
}

TEST(HeightFog, ExtremesStayFiniteOrOpaqueNeverNaN)
{
  const glm::dvec3 down(0.0, -1.0, 0.0);
  for (double h : { 1e-9, 1e-3, 1.0, 1e9 })
  {
    for (double sigma0 : { 0.0, 1e-12, 1.0, 1e6 })
    {
      const pss::HeightFog fog = Fog(sigma0, h);
      for (const glm::dvec3& o : { glm::dvec3(0, 1e6, 0), glm::dvec3(0, -1e6, 0), glm::dvec3(0) })
      {
        const double tau = fog.OpticalDepth(o, down, 0.0, 1e3);
        EXPECT_FALSE(std::isnan(tau)) << "H " << h << ", sigma0 " << sigma0 << ", y " << o.y;
        EXPECT_GE(tau, 0.0);
        EXPECT_TRUE(std::isfinite(fog.ExtinctionAt(o)));
        const double fraction =
          pss::HeightFogScatteredFraction(fog, 1.0, o, down, 1e3, fog.Up, 16);
        EXPECT_TRUE(std::isfinite(fraction) && fraction >= 0.0 && fraction <= 1.0)
          << "H " << h << ", sigma0 " << sigma0 << ", y " << o.y << ": " << fraction;
      }
    }
  }
  EXPECT_EQ(Fog(1.0, 1.0).OpticalDepth(glm::dvec3(0), down, 2.0, 2.0), 0.0);
  EXPECT_EQ(Fog(1.0, 1.0).OpticalDepth(glm::dvec3(0), down, 3.0, 2.0), 0.0);
}

TEST(HeightFog, ScatteredFractionMatchesTheClosedFormsOfALevelRay)
{
  // A level ray under a light from straight above: sigma_t and the light's depth sigma_t H are
  // constant along it, so the fraction is albedo (1 - e^(-sigma_t s)) e^(-sigma_t H).
  const pss::HeightFog fog = Fog(0.15, 2.5, 0.0);
  const glm::dvec3 origin(0.0, 1.0, 0.0), level(0.0, 0.0, 1.0);
  const double sigma = fog.ExtinctionAt(origin), s = 12.0;
  const double expected = 0.8 * pss::OneMinusExp(sigma * s) * std::exp(-sigma * 2.5);
  EXPECT_NEAR(pss::HeightFogScatteredFraction(fog, 0.8, origin, level, s, fog.Up, 7), expected,
    1e-13 * expected)
    << "each segment's view integral is exact: so is the sum, at any number of steps";
  // A light from below the horizon reaches nothing; no fog scatters nothing.
  EXPECT_EQ(pss::HeightFogScatteredFraction(fog, 0.8, origin, level, s, -fog.Up, 64), 0.0);
  EXPECT_EQ(pss::HeightFogScatteredFraction(Fog(0.0, 2.5), 0.8, origin, level, s, fog.Up, 64), 0.0);
}

TEST(HeightFog, ScatteredFractionConvergesAlongASlantedRay)
{
  // The light's transmittance at each segment's middle: the error falls by about 4 when the
  // steps double.
  const pss::HeightFog fog = Fog(0.4, 1.0, 0.0);
  const glm::dvec3 origin(0.0, 3.0, 0.0);
  const glm::dvec3 w = glm::normalize(glm::dvec3(1.0, -0.5, 0.0));
  const glm::dvec3 light = glm::normalize(glm::dvec3(-0.3, 1.0, 0.2));
  const double reference = pss::HeightFogScatteredFraction(fog, 1.0, origin, w, 10.0, light, 1 << 16);
  const double coarse = std::abs(pss::HeightFogScatteredFraction(fog, 1.0, origin, w, 10.0, light, 64) - reference);
  const double fine = std::abs(pss::HeightFogScatteredFraction(fog, 1.0, origin, w, 10.0, light, 128) - reference);
  EXPECT_GT(reference, 0.01);
  EXPECT_LT(coarse, 1e-3 * reference);
  EXPECT_NEAR(coarse / fine, 4.0, 0.5);
}

TEST(HeightFog, TheDefaultScaleHeightIsAQuarterOfTheBoundsAlongUp)
{
  const double bounds[6] = { -1.0, 3.0, 10.0, 18.0, 0.0, 2.0 };
  EXPECT_DOUBLE_EQ(pss::DefaultScaleHeight(bounds, { 0.0, 1.0, 0.0 }, 100.0), 2.0);
  EXPECT_DOUBLE_EQ(pss::DefaultScaleHeight(bounds, { 1.0, 0.0, 0.0 }, 100.0), 1.0);
  // Along a diagonal the box's extent is its sides' projections summed.
  const glm::dvec3 diagonal = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
  EXPECT_NEAR(pss::DefaultScaleHeight(bounds, diagonal, 100.0), 0.25 * 12.0 / std::sqrt(2.0), 1e-12);
  // No bounds, or bounds flat along up: the fallback's quarter.
  EXPECT_DOUBLE_EQ(pss::DefaultScaleHeight(nullptr, { 0.0, 1.0, 0.0 }, 100.0), 25.0);
  const double flat[6] = { -1.0, 3.0, 5.0, 5.0, 0.0, 2.0 };
  EXPECT_DOUBLE_EQ(pss::DefaultScaleHeight(flat, { 0.0, 1.0, 0.0 }, 100.0), 25.0);
}

TEST(HeightFog, TheMarchsRecurrenceIsTheSegmentsClosedForm)
{
  // Below the bounded extinction the recurrence gives HeightFogSegment's shares; where the ray
  // reaches the bound, and for a light from below the horizon, it takes them as they are.
  const pss::HeightFog fog = Fog(0.3, 1.5, 0.5);
  const glm::dvec3 light = glm::normalize(glm::dvec3(0.2, 0.8, -0.3));
  for (const glm::dvec3& omega : { glm::normalize(glm::dvec3(1.0, -0.4, 0.2)),
         glm::normalize(glm::dvec3(0.3, 0.9, 0.0)), glm::dvec3(1.0, 0.0, 0.0) })
  {
    for (const glm::dvec3& towards : { light, -light })
    {
      for (double top : { 3.0, -200.0 }) // -200: deep under the fog's bound
      {
        const glm::dvec3 origin(0.0, top, 0.0);
        pss::HeightFogMarch march(fog, origin, omega, 12.0, 24, towards);
        double viewed = 1.0;
        for (int i = 0; i < 24; ++i)
        {
          const double expected =
            pss::HeightFogSegment(fog, origin, omega, i * 0.5, (i + 1) * 0.5, towards, viewed);
          const double got = march.Next();
          EXPECT_NEAR(got, expected, 1e-12 + 1e-10 * expected) << "segment " << i;
        }
      }
    }
  }
}
