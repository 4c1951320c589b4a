// A volume's transmittance along a light ray (VolumeTransmittance.h): VTK's opacity per unit
// distance as extinction, and the march through a grid against a sphere of constant density's
// closed form exp(-sigma chord).
#include "VolumeTransmittance.h"

#include "TestVolumes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace
{
/// A sphere of radius 1 and extinction sigma at the origin, sampled at the points of a grid of
/// the given spacing over [-1.2, 1.2]^3 (a point inside has sigma, outside 0). The points sit
/// half a spacing off the axes' crossings of the sphere, so that along the x axis the
/// trilinear ramp's integral is the exact chord's.
pss::ExtinctionGrid Sphere(double sigma, double spacing)
{
  pss::ExtinctionGrid grid;
  const int n = 2 * int(std::ceil(1.2 / spacing)) + 1;
  grid.Dimensions = glm::ivec3(n);
  grid.Spacing = glm::dvec3(spacing);
  grid.Origin = glm::dvec3((0.5 - 0.5 * (n - 1)) * spacing); // spacing divides 1
  grid.Sigma.resize(size_t(n) * n * n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
      {
        const glm::dvec3 p = grid.Origin + glm::dvec3(x, y, z) * spacing;
        grid.Sigma[(size_t(z) * n + y) * n + x] = glm::length(p) < 1.0 ? sigma : 0.0;
      }
  return grid;
}

double OpticalDepth(double transmittance)
{
  return -std::log(transmittance);
}
}

TEST(VolumeTransmittance, OpacityPerUnitDistanceIsVTKsCorrection)
{
  // VTK's GPU ray caster's step opacity 1 - (1 - alpha)^(d / u) is 1 - exp(-sigma d).
  for (double alpha : { 0.01, 0.3, 0.5, 0.99 })
  {
    for (double u : { 0.1, 1.0, 7.5 })
    {
      const double sigma = pss::OpacityToExtinction(alpha, u);
      for (double d : { 0.05, 1.0, 3.0 })
      {
        EXPECT_NEAR(std::exp(-sigma * d), std::pow(1.0 - alpha, d / u), 1e-12)
          << alpha << " " << u << " " << d;
      }
    }
  }
  EXPECT_DOUBLE_EQ(pss::OpacityToExtinction(0.5, 2.0), std::log(2.0) / 2.0);
}

TEST(VolumeTransmittance, BadOpacityHoldsNothingBackAndOpaqueIsFinite)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(pss::OpacityToExtinction(0.0, 1.0), 0.0);
  EXPECT_EQ(pss::OpacityToExtinction(-0.5, 1.0), 0.0);
  EXPECT_EQ(pss::OpacityToExtinction(nan, 1.0), 0.0);
  EXPECT_EQ(pss::OpacityToExtinction(0.5, 0.0), 0.0);
  EXPECT_EQ(pss::OpacityToExtinction(0.5, nan), 0.0);
  const double opaque = pss::OpacityToExtinction(1.0, 1.0);
  EXPECT_TRUE(std::isfinite(opaque));
  EXPECT_NEAR(std::exp(-opaque), 1e-6, 1e-12); // one unit distance passes 1e-6
  EXPECT_EQ(pss::OpacityToExtinction(2.0, 1.0), opaque);
}

TEST(VolumeTransmittance, SphereOfConstantDensityIsItsChordsExp)
{
  // Through the centre along x the lattice's ramps integrate to the chord 2 exactly, up to the
  // march's own error.
  const double sigma = 2.0;
  const pss::ExtinctionGrid coarse = Sphere(sigma, 0.025), fine = Sphere(sigma, 0.0125);
  const double through = pss::TransmittanceAlong(coarse, { -3.0, 0.0, 0.0 }, { 3.0, 0.0, 0.0 });
  EXPECT_NEAR(OpticalDepth(through), sigma * 2.0, 1e-5);
  // Off the axes the sphere's surface crosses cells anywhere: chords at 24 offsets, against
  // 2 sigma sqrt(1 - h^2).
  double worst[2] = { 0.0, 0.0 }, mean[2] = { 0.0, 0.0 };
  for (int k = 0; k < 24; ++k)
  {
    const double h = 0.9 * (k + 0.5) / 24.0, angle = 0.7 * k;
    const glm::dvec3 offset(0.0, h * std::cos(angle), h * std::sin(angle));
    const glm::dvec3 a = offset + glm::dvec3(-3.0, 0.0, 0.0), b = offset + glm::dvec3(3.0, 0.0, 0.0);
    const double exact = 2.0 * sigma * std::sqrt(1.0 - h * h);
    int g = 0;
    for (const pss::ExtinctionGrid* grid : { &coarse, &fine })
    {
      const double error = std::abs(OpticalDepth(pss::TransmittanceAlong(*grid, a, b)) - exact);
      worst[g] = std::max(worst[g], error);
      mean[g++] += error / 24.0;
    }
  }
  std::printf("optical depth error, spacing 0.025: mean %.5f, worst %.5f; 0.0125: mean %.5f, "
              "worst %.5f\n", mean[0], worst[0], mean[1], worst[1]);
  // A binary sphere on a lattice is first order in the spacing: measured worst 0.81 and 0.83
  // sigma spacings, means 0.0136 and 0.0091.
  EXPECT_LT(worst[0], sigma * 0.025);
  EXPECT_LT(worst[1], sigma * 0.0125);
  EXPECT_LT(worst[1], 0.6 * worst[0]);
  EXPECT_LT(mean[1], mean[0]);
  // The light from either side is attenuated alike.
  const glm::dvec3 a(-3.0, 0.5, 0.3), b(3.0, 0.5, 0.3);
  EXPECT_NEAR(
    pss::TransmittanceAlong(coarse, b, a) / pss::TransmittanceAlong(coarse, a, b), 1.0, 1e-4);
}

TEST(VolumeTransmittance, OnlyThePartInsideTheGridAttenuates)
{
  const pss::ExtinctionGrid grid = Sphere(2.0, 0.05);
  // Missing the grid, or a point: nothing held back.
  EXPECT_EQ(pss::TransmittanceAlong(grid, { -3.0, 2.0, 0.0 }, { 3.0, 2.0, 0.0 }), 1.0);
  EXPECT_EQ(pss::TransmittanceAlong(grid, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 }), 1.0);
  // Ending at the centre: half the chord.
  const double half = pss::TransmittanceAlong(grid, { 0.0, 0.0, -5.0 }, { 0.0, 0.0, 0.0 });
  EXPECT_NEAR(OpticalDepth(half), 2.0, 2.0 * 0.05);
  // A grid whose values do not match its dimensions holds nothing back.
  pss::ExtinctionGrid broken = grid;
  broken.Sigma.pop_back();
  EXPECT_EQ(pss::TransmittanceAlong(broken, { -3.0, 0.0, 0.0 }, { 3.0, 0.0, 0.0 }), 1.0);
}

TEST(VolumeTransmittance, ConvergesWithItsSteps)
{
  // A smooth density (a Gaussian blob) on a coarse grid: the march's own error, against many
  // steps, falls about 4 times per doubling.
  const pss::ExtinctionGrid grid = pss::test::GaussianBlob();
  const glm::dvec3 a(-2.0, 0.1, -0.3), b(2.0, -0.2, 0.4);
  const double reference = OpticalDepth(pss::TransmittanceAlong(grid, a, b, 512));
  const double e1 = std::abs(OpticalDepth(pss::TransmittanceAlong(grid, a, b, 1)) - reference);
  const double e2 = std::abs(OpticalDepth(pss::TransmittanceAlong(grid, a, b, 2)) - reference);
  const double e4 = std::abs(OpticalDepth(pss::TransmittanceAlong(grid, a, b, 4)) - reference);
  EXPECT_LT(e2, 0.5 * e1);
  EXPECT_LT(e4, 0.5 * e2);
  EXPECT_LT(e4, 1e-3 * reference);
}
