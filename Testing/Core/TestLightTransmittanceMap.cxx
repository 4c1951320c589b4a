// The volumes' light-space transmittance map (LightTransmittanceMap.h) against the oracle's
// march to the light (VolumeTransmittance.h): in front of, inside, beside and behind a volume,
// for a placed (moved, turned, scaled) volume, and its convergence with the map's texels; for a
// spot's or point light's map likewise, and a light among the volumes.
#include "LightTransmittanceMap.h"

#include "TestVolumes.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace
{
/// The Gaussian blob (TestVolumes.h) placed in the world.
pss::PlacedExtinction Blob(const glm::dmat4& worldToGrid = glm::dmat4(1.0))
{
  return { pss::test::GaussianBlob(), worldToGrid };
}

/// The oracle: the march from @p x towards the light, far past the grid (TransmittanceAlong in
/// the grid's frame; the extinction is per world unit, so a scaled volume's steps are the
/// world's: the midpoint rule at 0.005 world units).
double Oracle(const pss::PlacedExtinction& v, const glm::dvec3& x, const glm::dvec3& travel)
{
  const glm::dvec3 l = glm::normalize(travel);
  if (glm::determinant(glm::dmat3(v.WorldToGrid)) == 1.0)
  {
    const glm::dvec3 to = x - 40.0 * l;
    return pss::TransmittanceAlong(v.Grid, glm::dvec3(v.WorldToGrid * glm::dvec4(x, 1.0)),
      glm::dvec3(v.WorldToGrid * glm::dvec4(to, 1.0)), 16);
  }
  const double ds = 0.005;
  double depth = 0.0;
  for (int k = 0; k < 4000; ++k)
  {
    depth += v.Grid.At(glm::dvec3(v.WorldToGrid * glm::dvec4(x - (k + 0.5) * ds * l, 1.0))) * ds;
  }
  return std::exp(-depth);
}

struct Errors
{
  double Worst = 0.0, Mean = 0.0;
};

/// The map against the oracle at 2000 points of the box [-3, 3]^3 around the blob's world
/// place (through @p gridToWorld).
Errors Compare(const pss::LightTransmittanceMap& map, const pss::PlacedExtinction& v,
  const glm::dvec3& travel, const glm::dmat4& gridToWorld = glm::dmat4(1.0))
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  Errors e;
  const int n = 2000;
  for (int k = 0; k < n; ++k)
  {
    const glm::dvec3 g(coordinate(random), coordinate(random), coordinate(random));
    const glm::dvec3 x = glm::dvec3(gridToWorld * glm::dvec4(g, 1.0));
    const double error = std::abs(map.At(x) - Oracle(v, x, travel));
    e.Worst = std::max(e.Worst, error);
    e.Mean += error / n;
  }
  return e;
}
}

TEST(LightTransmittanceMap, AgreesWithTheMarchToTheLight)
{
  const glm::dvec3 travel(0.3, -1.0, 0.45);
  const pss::PlacedExtinction blob = Blob();
  const pss::LightTransmittanceMap map = pss::MakeDirectionalTransmittanceMap({ blob }, travel);
  ASSERT_FALSE(map.Empty());
  // About one texel per spacing across the blob's extent seen from the light, plus margins.
  EXPECT_GT(map.Size.x, 20);
  EXPECT_LE(map.Size.x, pss::MaxTransmittanceTexels);
  const Errors e = Compare(map, blob, travel);
  std::printf("transmittance map %dx%dx%d against the oracle: mean %.5f, worst %.5f\n",
    map.Size.x, map.Size.y, map.Size.z, e.Mean, e.Worst);
  // Trilinear in T over texels of the grid's spacing: measured mean 0.0019, worst 0.018 (T
  // from 1 to 0.005 across the blob).
  EXPECT_LT(e.Mean, 0.004);
  EXPECT_LT(e.Worst, 0.04);
}

TEST(LightTransmittanceMap, ConvergesWithItsTexels)
{
  const glm::dvec3 travel(-0.2, -1.0, -0.6);
  const pss::PlacedExtinction blob = Blob();
  double last = std::numeric_limits<double>::max();
  for (int texels : { 8, 16, 32 })
  {
    const Errors e =
      Compare(pss::MakeDirectionalTransmittanceMap({ blob }, travel, texels), blob, travel);
    std::printf("at most %d texels: mean error %.5f\n", texels, e.Mean);
    // Second order in the texel (32 is the map's own size here: one texel per spacing);
    // measured 0.0246, 0.0040, 0.0017.
    EXPECT_LT(e.Mean, 0.5 * last) << texels;
    last = e.Mean;
  }
}

TEST(LightTransmittanceMap, InFrontBesideAndBehind)
{
  const glm::dvec3 travel(0.0, -1.0, 0.0); // straight down
  const pss::PlacedExtinction blob = Blob();
  const pss::LightTransmittanceMap map = pss::MakeDirectionalTransmittanceMap({ blob }, travel);
  // Above the grid and beside it: the light arrives whole.
  EXPECT_DOUBLE_EQ(map.At({ 0.1, 2.5, -0.2 }), 1.0);
  EXPECT_DOUBLE_EQ(map.At({ 1e6, 2.5, 0.0 }), 1.0);
  EXPECT_DOUBLE_EQ(map.At({ 2.3, -5.0, 0.0 }), 1.0);
  // Below it the whole column's transmittance, the same at any depth.
  const double through = map.At({ 0.0, -2.5, 0.0 });
  EXPECT_NEAR(through, Oracle(blob, { 0.0, -2.5, 0.0 }, travel), 0.01);
  EXPECT_LT(through, 0.01);
  EXPECT_DOUBLE_EQ(map.At({ 0.0, -1e6, 0.0 }), through);
}

TEST(LightTransmittanceMap, FollowsTheVolumesPlacement)
{
  // The blob turned, scaled by 1.5 and moved: its world points through the inverse.
  const glm::dmat4 gridToWorld = glm::scale(
    glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(10.0, -4.0, 2.0)), 0.6,
      glm::dvec3(1.0, 2.0, 0.5)),
    glm::dvec3(1.5));
  const pss::PlacedExtinction blob = Blob(glm::inverse(gridToWorld));
  const glm::dvec3 travel(0.5, -1.0, 0.2);
  const pss::LightTransmittanceMap map = pss::MakeDirectionalTransmittanceMap({ blob }, travel);
  const Errors e = Compare(map, blob, travel, gridToWorld);
  EXPECT_LT(e.Mean, 0.004);
  EXPECT_LT(e.Worst, 0.04);
  // Two volumes multiply.
  pss::PlacedExtinction other = Blob(glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -3.0)));
  const pss::LightTransmittanceMap both =
    pss::MakeDirectionalTransmittanceMap({ Blob(), other }, travel);
  const glm::dvec3 x(0.2, -1.5, 2.6); // in the shadow of both, under the second
  EXPECT_NEAR(both.At(x), Oracle(Blob(), x, travel) * Oracle(other, x, travel), 0.02);
}

TEST(LightTransmittanceMap, TexelCentresAreTheTexturesCoordinates)
{
  const glm::dvec3 travel(0.3, -1.0, 0.45);
  const pss::LightTransmittanceMap map = pss::MakeDirectionalTransmittanceMap({ Blob() }, travel);
  // The map's range ends are the first and last texels' centres.
  const glm::dmat4 toMap = glm::inverse(map.WorldToMap);
  const glm::dvec3 n(map.Size);
  for (const glm::dvec3 r : { glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.0, 1.0, 0.5) })
  {
    const glm::dvec4 world = toMap * glm::dvec4(r, 1.0);
    const glm::dvec3 texture = glm::dvec3(map.WorldToTexture() * world);
    const glm::dvec3 expected = (r * (n - 1.0) + 0.5) / n;
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(texture[k], expected[k], 1e-12);
    }
  }
}

TEST(LightTransmittanceMap, NothingToHoldBackIsEmpty)
{
  const glm::dvec3 down(0.0, -1.0, 0.0);
  EXPECT_TRUE(pss::MakeDirectionalTransmittanceMap({}, down).Empty());
  pss::PlacedExtinction clear = Blob();
  std::fill(clear.Grid.Sigma.begin(), clear.Grid.Sigma.end(), 0.0);
  EXPECT_TRUE(pss::MakeDirectionalTransmittanceMap({ clear }, down).Empty());
  pss::PlacedExtinction broken = Blob();
  broken.Grid.Sigma.pop_back();
  EXPECT_TRUE(pss::MakeDirectionalTransmittanceMap({ broken }, down).Empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(pss::MakeDirectionalTransmittanceMap({ Blob() }, glm::dvec3(0.0)).Empty());
  EXPECT_TRUE(pss::MakeDirectionalTransmittanceMap({ Blob() }, glm::dvec3(nan, 1.0, 0.0)).Empty());
  pss::PlacedExtinction singular = Blob(glm::dmat4(0.0));
  EXPECT_TRUE(pss::MakeDirectionalTransmittanceMap({ singular }, down).Empty());
  EXPECT_EQ(pss::LightTransmittanceMap().At({ 0.0, 0.0, 0.0 }), 1.0);
}

namespace
{
/// The oracle for a spot or point light at @p light: the march from @p x to it.
double OracleToPoint(const pss::PlacedExtinction& v, const glm::dvec3& x, const glm::dvec3& light)
{
  const double length = glm::length(light - x);
  const int steps = std::max(1, int(std::ceil(length / 0.005)));
  const double ds = length / steps;
  double depth = 0.0;
  for (int k = 0; k < steps; ++k)
  {
    const glm::dvec3 p = x + (light - x) * ((k + 0.5) / steps);
    depth += v.Grid.At(glm::dvec3(v.WorldToGrid * glm::dvec4(p, 1.0))) * ds;
  }
  return std::exp(-depth);
}
}

TEST(LightTransmittanceMap, PositionalAgreesWithTheMarchToTheLight)
{
  const glm::dvec3 light(5.0, 6.0, 4.0);
  const pss::PlacedExtinction blob = Blob();
  bool among = true;
  const pss::LightTransmittanceMap map =
    pss::MakePositionalTransmittanceMap({ blob }, light, pss::MaxTransmittanceTexels, &among);
  ASSERT_FALSE(map.Empty());
  EXPECT_FALSE(among);
  EXPECT_TRUE(map.Positional);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  Errors e;
  const int n = 2000;
  for (int k = 0; k < n; ++k)
  {
    const glm::dvec3 x(coordinate(random), coordinate(random), coordinate(random));
    const double error = std::abs(map.At(x) - OracleToPoint(blob, x, light));
    e.Worst = std::max(e.Worst, error);
    e.Mean += error / n;
  }
  std::printf("positional map %dx%dx%d against the oracle: mean %.5f, worst %.5f\n", map.Size.x,
    map.Size.y, map.Size.z, e.Mean, e.Worst);
  EXPECT_LT(e.Mean, 0.004);
  EXPECT_LT(e.Worst, 0.04);
}

TEST(LightTransmittanceMap, PositionalInFrontBesideAndBehind)
{
  const glm::dvec3 light(0.0, 8.0, 0.0); // above the blob
  const pss::PlacedExtinction blob = Blob();
  const pss::LightTransmittanceMap map = pss::MakePositionalTransmittanceMap({ blob }, light);
  // Between the light and the grid, beside the grid's cone, behind the light: whole.
  EXPECT_DOUBLE_EQ(map.At({ 0.1, 3.0, -0.2 }), 1.0);
  EXPECT_DOUBLE_EQ(map.At({ 6.0, -1.0, 0.0 }), 1.0);
  EXPECT_DOUBLE_EQ(map.At({ 0.0, 20.0, 0.0 }), 1.0);
  // Under the grid, along one light ray: the whole ray's transmittance at any distance.
  const glm::dvec3 under(0.3, -3.0, 0.2);
  const double through = map.At(under);
  EXPECT_NEAR(through, OracleToPoint(blob, under, light), 0.01);
  EXPECT_LT(through, 0.01);
  EXPECT_NEAR(map.At(light + (under - light) * 5.0), through, 1e-6);
}

TEST(LightTransmittanceMap, PositionalTexelCentresAreTheTexturesCoordinates)
{
  const pss::LightTransmittanceMap map =
    pss::MakePositionalTransmittanceMap({ Blob() }, glm::dvec3(-4.0, 5.0, 6.0));
  ASSERT_FALSE(map.Empty());
  const glm::dvec3 n(map.Size);
  const glm::dvec3 distance = map.DistanceToTexture();
  // A point whose map coordinates are r: texture coordinates through the shaders' formula.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  for (int k = 0; k < 20; ++k)
  {
    const glm::dvec3 x(coordinate(random), coordinate(random), coordinate(random));
    glm::dvec3 r;
    ASSERT_TRUE(map.MapCoordinates(x, r));
    const glm::dvec4 c = map.WorldToTexture() * glm::dvec4(x, 1.0);
    const glm::dvec3 texture(c.x / c.w, c.y / c.w, distance.x * (glm::length(x - map.Light) - distance.y) + distance.z);
    const glm::dvec3 expected = (r * (n - 1.0) + 0.5) / n;
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(texture[a], expected[a], 1e-12);
    }
  }
}

TEST(LightTransmittanceMap, LightAmongTheVolumesIsEmptyAndSaidSo)
{
  for (const glm::dvec3 light : { glm::dvec3(0.0), glm::dvec3(2.1, 0.0, 0.0) })
  {
    bool among = false;
    EXPECT_TRUE(pss::MakePositionalTransmittanceMap({ Blob() }, light, 128, &among).Empty());
    EXPECT_TRUE(among) << light.x;
  }
  bool among = true;
  pss::PlacedExtinction clear = Blob();
  std::fill(clear.Grid.Sigma.begin(), clear.Grid.Sigma.end(), 0.0);
  EXPECT_TRUE(pss::MakePositionalTransmittanceMap({ clear }, glm::dvec3(0.0), 128, &among).Empty());
  EXPECT_FALSE(among) << "nothing to hold back is not the light among volumes";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(pss::MakePositionalTransmittanceMap({ Blob() }, glm::dvec3(nan, 9.0, 0.0)).Empty());
}
