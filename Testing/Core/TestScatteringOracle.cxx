// Sec. 4.1 and 5: the CPU oracle of the whole method (prefilter, evaluate) against the
// brute-force march over the same rectified shadow map and against the exact integral.
#include "AnalyticScene.h"
#include "DensityVolume.h"
#include "FourierBasis.h"
#include "LinearRectification.h"
#include "ReprojectionRectification.h"
#include "ScatteringOracle.h"
#include "ScatteringPhysics.h"
#include "TransmittanceWeights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace pss;
using namespace pss::test;

namespace
{
OracleRay UniformRay(int columns, double delta, double hitColumn, double depth, double row = 0.5)
{
  OracleRay ray;
  ray.Row = row;
  ray.HitColumn = hitColumn;
  ray.Depth = depth;
  ray.Boundaries = UniformTexelBoundaries(columns, delta);
  ray.HitDistance = hitColumn * delta;
  return ray;
}

// A one-row map with blockers at depth 0.3 over columns [a, b) of every 64: a comb of shafts.
RectifiedShadowMap CombRow(int columns)
{
  RectifiedShadowMap map(columns, 1, 1.0f);
  for (int i = 0; i < columns; ++i)
  {
    const double x = double(i) / columns;
    if (std::fmod(x * 8.0, 1.0) < 0.4)
    {
      map.At(i, 0) = 0.3f + 0.2f * float(x);
    }
  }
  return map;
}
}

TEST(ScatteringOracle, NoOccludersGivesTheClosedForm)
{
  // An empty texel stores depth 1; a ray at depth z then reconstructs the square wave
  // 0.5 + sum_k 2 sin(c_k z) / c_k, which ripples around 1 by at most 1 / (pi^2 M d), d the
  // distance of z from 0 and 1. The ringing suppression's scale of 1.04 lifts every ripple of
  // less than 4% to 1 before the clamp, so with it the closed form is met exactly; without it
  // the error stays within the ripple bound.
  constexpr double Pi = 3.14159265358979323846;
  for (int m : { 8, 16, 32, 64 })
  {
    for (double sigma : { 0.0, 1e-4, 0.3, 5.0 })
    {
      const int columns = 128;
      const double delta = 0.1;
      RectifiedShadowMap map(columns, 2, 1.0f);
      auto rows = [&](int) { return UniformTexelBoundaries(columns, delta); };
      for (int regions : { 1, 2, 3 })
      {
        const FilteredBasis basis = Prefilter(map, rows, m, regions, sigma);
        for (double hit : { 0.3, 17.0, 77.5, 128.0 })
        {
          for (double z : { 0.1, 0.5, 0.9 })
          {
            const OracleRay ray = UniformRay(columns, delta, hit, z);
            const double closed = OneMinusExp(sigma * ray.HitDistance);
            const double ripple = 1.0 / (Pi * Pi * m * std::min(z, 1.0 - z));
            EXPECT_NEAR(EvaluateRay(basis, ray, sigma, true), closed, 1e-6)
              << "M " << m << " sigma " << sigma << " regions " << regions << " hit " << hit;
            EXPECT_NEAR(EvaluateRay(basis, ray, sigma, false), closed, ripple * closed + 1e-6)
              << "M " << m << " sigma " << sigma << " regions " << regions << " hit " << hit;
            EXPECT_NEAR(MarchRay(map, ray, sigma), closed, 1e-12);
          }
        }
      }
    }
  }
}

TEST(ScatteringOracle, FilteredBasisIsTheNormalisedPrefixSum)
{
  // Texel by texel against the definition of Sec. 5, computed independently here.
  const int columns = 64, m = 16;
  const double sigma = 0.8, delta = 0.05;
  const RectifiedShadowMap map = CombRow(columns);
  const FilteredBasis basis =
    Prefilter(map, [&](int) { return UniformTexelBoundaries(columns, delta); }, m, 1, sigma);
  std::vector<double> b;
  std::vector<double> sum(2 * m, 0.0);
  double weights = 0.0;
  for (int i = 0; i < columns; ++i)
  {
    FourierBasis(map.At(i, 0), m, b);
    const double w = TransmittanceWeight(i, delta, sigma);
    weights += w;
    for (int k = 0; k < 2 * m; ++k)
    {
      sum[k] += b[k] * w;
      ASSERT_NEAR(basis.At(i, 0)[k], sum[k] / weights, 1e-6) << "texel " << i << " value " << k;
    }
  }
}

TEST(ScatteringOracle, ConvergesToTheMarchAsMGrows)
{
  // The same map, the reference ray's own steps: the only error left is the truncated series.
  // Ray depths stay 0.1 away from the blockers' depths (0.3 to 0.5): where a ray's depth equals
  // a blocker's, the series sits on its jump, where it converges to 0.5 for every M (Gibbs),
  // so there the error does not fall with M; that case is the whole-method test's below.
  const int columns = 1024;
  const RectifiedShadowMap map = CombRow(columns);
  const double delta = 2.0 / columns;
  double previous = 1e9;
  for (int m : { 8, 16, 32, 64 })
  {
    for (double sigma : { 0.2, 2.0 })
    {
      const FilteredBasis basis =
        Prefilter(map, [&](int) { return UniformTexelBoundaries(columns, delta); }, m, 1, sigma);
      double error = 0.0, norm = 0.0;
      for (double z : { 0.15, 0.2, 0.6, 0.7, 0.85 })
      {
        for (int hit = 16; hit <= columns; hit += 16)
        {
          const OracleRay ray = UniformRay(columns, delta, hit, z);
          const double march = MarchRay(map, ray, sigma);
          const double oracle = EvaluateRay(basis, ray, sigma, false);
          error += (oracle - march) * (oracle - march);
          norm += march * march;
        }
      }
      const double rel = std::sqrt(error / norm);
      std::printf("M = %2d, sigma_t = %.1f: relative RMS error against the march %.4f\n", m, sigma, rel);
      if (sigma == 2.0)
      {
        EXPECT_LT(rel, 0.7 * previous) << "M = " << m;
        previous = rel;
      }
    }
  }
  EXPECT_LT(previous, 0.01); // M = 64
}

TEST(ScatteringOracle, RegionsAgreeWithOneRegion)
{
  const int columns = 300, m = 32;
  const double sigma = 1.5, delta = 0.01;
  const RectifiedShadowMap map = CombRow(columns);
  auto rows = [&](int) { return UniformTexelBoundaries(columns, delta); };
  const FilteredBasis one = Prefilter(map, rows, m, 1, sigma);
  for (int regions : { 2, 3 })
  {
    const FilteredBasis split = Prefilter(map, rows, m, regions, sigma);
    double worst = 0.0, worstMarch = 0.0, worstOne = 0.0;
    for (double z : { 0.2, 0.5, 0.8 })
    {
      for (int hit = 5; hit <= columns; hit += 5)
      {
        const OracleRay ray = UniformRay(columns, delta, hit, z);
        const double a = EvaluateRay(one, ray, sigma, false);
        const double b = EvaluateRay(split, ray, sigma, false);
        const double march = MarchRay(map, ray, sigma);
        worst = std::max(worst, std::abs(a - b));
        worstMarch = std::max(worstMarch, std::abs(b - march));
        worstOne = std::max(worstOne, std::abs(a - march));
      }
    }
    std::printf("%d regions: max |split - one| %.4f, max error vs march: split %.4f, one %.4f\n",
      regions, worst, worstMarch, worstOne);
    EXPECT_LT(worst, 0.03);
    EXPECT_LT(worstMarch, 1.2 * worstOne + 1e-3); // splitting costs no accuracy
  }
}

TEST(ScatteringOracle, ExtremeExtinction)
{
  const int columns = 64;
  const RectifiedShadowMap map = CombRow(columns);
  auto rows = [&](int) { return UniformTexelBoundaries(columns, 0.1); };
  for (double sigma : { 0.0, 1e4 })
  {
    const FilteredBasis basis = Prefilter(map, rows, 16, 2, sigma);
    for (float v : basis.Values)
    {
      ASSERT_TRUE(std::isfinite(v));
    }
    for (double hit : { 0.0, 0.5, 31.0, 64.0 })
    {
      const OracleRay ray = UniformRay(columns, 0.1, hit, 0.4);
      const double f = EvaluateRay(basis, ray, sigma, true);
      ASSERT_TRUE(std::isfinite(f));
      ASSERT_GE(f, 0.0);
      ASSERT_LE(f, 1.0);
      if (sigma == 0.0)
      {
        EXPECT_EQ(f, 0.0); // no medium, no scattering
      }
    }
  }
  // Opaque medium: all light comes from the first texel, which is in shadow (blocker 0.3 < 0.4).
  const FilteredBasis dense = Prefilter(map, rows, 64, 1, 1e4);
  EXPECT_NEAR(EvaluateRay(dense, UniformRay(columns, 0.1, 64.0, 0.4), 1e4, false), 0.0, 0.05);
  EXPECT_NEAR(MarchRay(map, UniformRay(columns, 0.1, 64.0, 0.4), 1e4), 0.0, 1e-12);
}

TEST(ScatteringOracle, WholeMethodConvergesToTheExactIntegral)
{
  // Thin medium as in the independent simulation in docs/accuracy.md: the error left is the
  // series truncation and the map resolution, both of which must fall.
  const double sigma = 0.02;
  const CameraFrustum cam = SpheresCamera(1.0, 16.0 / 9.0);
  const AnalyticScene scene = AnalyticScene::SpheresOverPlane();
  std::vector<glm::dvec3> directions;
  std::vector<double> exact;
  const int w = 48, h = 27;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const glm::dvec3 d = cam.PixelDirection(x + 0.5, y + 0.5, w, h);
      const double s = std::min(scene.Intersect(cam.Eye, d), cam.Far / glm::dot(d, cam.Forward));
      directions.push_back(d);
      exact.push_back(ExactScatteredFraction(scene, cam.Eye, d, s, SpheresLight(), sigma, 4000));
    }
  }
  const ReprojectionRectification reprojection(cam, SpheresLight());
  const LinearRectification linear(cam, SpheresLight());
  for (const Rectification* rect : { (const Rectification*)&reprojection, (const Rectification*)&linear })
  {
    const char* name = rect == &reprojection ? "reprojection" : "linear";
    double previous = 1e9;
    const int settings[][2] = { { 8, 128 }, { 16, 256 }, { 32, 512 }, { 64, 1024 } };
    for (const auto& s : settings)
    {
      const PipelineError e = RunPipeline(*rect, s[0], s[1], s[1], sigma, directions, exact);
      std::printf("%s M = %2d, %4d^2: oracle vs exact %.4f, march over the map vs exact %.4f\n",
        name, s[0], s[1], e.VersusExact, e.MarchVersusExact);
      EXPECT_LT(e.VersusExact, previous) << name << " M = " << s[0];
      previous = e.VersusExact;
    }
    EXPECT_LT(previous, 0.01) << name; // M = 64, 1024^2
  }
}

namespace
{
// A ray of a parallel camera: it starts at column @p startColumn, not at 0 (ParallelRectification).
OracleRay StartedRay(int columns, double delta, double startColumn, double hitColumn, double depth)
{
  OracleRay ray = UniformRay(columns, delta, hitColumn, depth);
  ray.StartColumn = startColumn;
  for (double& t : ray.Boundaries)
  {
    t -= startColumn * delta;
  }
  ray.HitDistance = (hitColumn - startColumn) * delta;
  return ray;
}
}

TEST(ScatteringOracle, RaysStartingInsideARowGiveTheClosedFormWithoutOccluders)
{
  // The difference of the prefixes at the hit and at the start, in one region or several,
  // with the start in any of them.
  const int columns = 600;
  const double delta = 0.01;
  const RectifiedShadowMap map(columns, 1, 1.0f);
  for (int regions : { 1, 3 })
  {
    for (double sigma : { 0.0, 0.5, 5.0 })
    {
      const FilteredBasis basis =
        Prefilter(map, [&](int) { return UniformTexelBoundaries(columns, delta); }, 16, regions, sigma);
      for (double start : { 0.0, 37.3, 250.0, 420.6 })
      {
        for (double hit : { start, start + 0.4, start + 60.0, 599.5, 600.0 })
        {
          if (hit < start)
          {
            continue;
          }
          const OracleRay ray = StartedRay(columns, delta, start, hit, 0.5);
          const double closed = OneMinusExp(sigma * ray.HitDistance);
          EXPECT_NEAR(EvaluateRay(basis, ray, sigma, true), closed, 1e-5)
            << "regions " << regions << " sigma " << sigma << " start " << start << " hit " << hit;
          EXPECT_NEAR(MarchRay(map, ray, sigma), closed, 1e-12);
        }
      }
    }
  }
}

TEST(ScatteringOracle, RaysStartingInsideARowConvergeToTheMarchAsMGrows)
{
  const int columns = 1024;
  const RectifiedShadowMap map = CombRow(columns);
  const double delta = 2.0 / columns;
  double previous = 1e9;
  for (int m : { 8, 16, 32, 64 })
  {
    for (int regions : { 1, 3 })
    {
      const double sigma = 2.0;
      const FilteredBasis basis = Prefilter(
        map, [&](int) { return UniformTexelBoundaries(columns, delta); }, m, regions, sigma);
      double error = 0.0, norm = 0.0;
      for (double z : { 0.15, 0.2, 0.6, 0.7, 0.85 })
      {
        for (double start : { 0.0, 100.5, 333.0, 700.25 })
        {
          for (double hit = start + 16.0; hit <= columns; hit += 16.0)
          {
            const OracleRay ray = StartedRay(columns, delta, start, hit, z);
            const double march = MarchRay(map, ray, sigma);
            const double oracle = EvaluateRay(basis, ray, sigma, false);
            error += (oracle - march) * (oracle - march);
            norm += march * march;
          }
        }
      }
      const double rel = std::sqrt(error / norm);
      std::printf("M = %2d, %d region(s), rays starting inside the row: relative RMS error against "
                  "the march %.4f\n", m, regions, rel);
      if (regions == 1)
      {
        EXPECT_LT(rel, 0.8 * previous) << "M = " << m;
        previous = rel;
      }
    }
  }
  EXPECT_LT(previous, 0.02); // M = 64
}

TEST(ScatteringOracle, PiecesRecoverARayWhoseWeightsDifferFromItsRow)
{
  // The row was prefiltered with its reference ray's weights (texel length 4 Delta); a ray of
  // the row at another angle to the light has texel length Delta. In a thick medium (sigma_t
  // times the ray's length 6) its own weights fall much faster along the row than the
  // reference's, so the single lookup averages in far texels that the ray hardly sees: a
  // shadow over the first quarter of the ray is washed out. In pieces of equal own weight the
  // error against the brute-force march over the same map falls several times.
  const int columns = 512;
  const double delta = 0.01, sigma = 6.0 / (columns * delta);
  RectifiedShadowMap map(columns, 1, 1.0f);
  for (int i = 20; i < 128; ++i)
  {
    map.At(i, 0) = 0.2f; // blockers in front of the ray's depth 0.5
  }
  const std::vector<double> reference = UniformTexelBoundaries(columns, 4.0 * delta);
  const FilteredBasis basis =
    Prefilter(map, [&](int) { return reference; }, 32, 1, sigma);
  OracleRay ray = UniformRay(columns, delta, columns, 0.5);
  ray.HasForms = true;
  ray.Form = glm::dvec4(0.0, delta, 1.0, 0.0);
  ray.ReferenceForm = glm::dvec4(0.0, 4.0 * delta, 1.0, 0.0);
  const double exact = MarchRay(map, ray, sigma);
  Reconstruction one, pieces;
  one.Lanczos = pieces.Lanczos = true;
  pieces.MaximumPieces = 16;
  EXPECT_EQ(PieceCount(sigma * ray.HitDistance, sigma * 4.0 * ray.HitDistance, pieces), 16);
  const double eOne = std::abs(EvaluateRay(basis, ray, sigma, one) - exact);
  const double ePieces = std::abs(EvaluateRay(basis, ray, sigma, pieces) - exact);
  std::printf("thick row, weights 4x apart: |error| one lookup %.4f, in pieces %.4f (exact %.4f)\n",
    eOne, ePieces, exact);
  EXPECT_LT(ePieces, 0.25 * eOne);
  // Where the weights agree (the reference ray itself) the pieces change nothing.
  OracleRay same = UniformRay(columns, 4.0 * delta, columns, 0.5);
  same.HasForms = true;
  same.Form = same.ReferenceForm = glm::dvec4(0.0, 4.0 * delta, 1.0, 0.0);
  EXPECT_EQ(PieceCount(sigma * same.HitDistance, sigma * same.HitDistance, pieces), 1);
  EXPECT_DOUBLE_EQ(EvaluateRay(basis, same, sigma, pieces), EvaluateRay(basis, same, sigma, one));
}

TEST(ScatteringOracle, UnshadowedRaysDoNotFeelTheDepthOffset)
{
  // Empty texels take their basis at 1 - offset / M (EmptyTexelDepth): a lit ray's error
  // against the closed form is the same with the offset as without it, over the depths a
  // rectification gives rays (margin 0.1). Without the move the offset brings the low depths
  // towards the series' wrap-around at 0 (measured at M 16 with Lanczos: 0.48% against 0.26%).
  const int columns = 64;
  const double delta = 0.05, sigma = 0.3;
  const RectifiedShadowMap map(columns, 1, 1.0f);
  for (int m : { 8, 16, 32 })
  {
    Reconstruction plain, offset;
    plain.Lanczos = offset.Lanczos = true;
    offset.DepthOffset = 0.375;
    const auto rows = [&](int) { return UniformTexelBoundaries(columns, delta); };
    const FilteredBasis basisPlain = Prefilter(map, rows, m, 1, sigma);
    const FilteredBasis basisOffset = Prefilter(map, rows, m, 1, sigma, 0.375);
    double worstPlain = 0.0, worstOffset = 0.0;
    for (int i = 0; i <= 80; ++i)
    {
      const OracleRay ray = UniformRay(columns, delta, columns, 0.1 + 0.01 * i);
      const double closed = SegmentScatteringWeight(sigma, 0.0, ray.HitDistance);
      worstPlain = std::max(worstPlain, std::abs(EvaluateRay(basisPlain, ray, sigma, plain) / closed - 1.0));
      worstOffset = std::max(worstOffset, std::abs(EvaluateRay(basisOffset, ray, sigma, offset) / closed - 1.0));
    }
    std::printf("M %d, unshadowed, Lanczos: max relative error %.4f, with the offset %.4f\n", m,
      worstPlain, worstOffset);
    EXPECT_LE(worstOffset, worstPlain * 1.01 + 1e-9) << m;
  }
}

TEST(ScatteringOracle, ThroughAHeightFogTheRayTakesItsOwnWeights)
{
  // A ray looking down into a fog 2 units deep per e, from 4 units above its base, under a
  // light from above: its own weights (the fog's scattering, densest at the far end) differ
  // from the row's homogeneous reference weights. Without occluders the pieces give the fog's
  // unshadowed fraction (HeightFogScatteredFraction, to its 16 segments and Lanczos' ripple);
  // with a shadow over the ray's far half they follow the brute-force march of the fog's own
  // weights over the same map, where one lookup does not.
  const int columns = 512;
  const double delta = 0.02;
  HeightFog fog;
  fog.Sigma0 = 0.2;
  fog.ScaleHeight = 2.0;
  FogRay fogRay;
  fogRay.Fog = &fog;
  fogRay.Origin = glm::dvec3(0.0, 4.0, 0.0);
  fogRay.Omega = glm::normalize(glm::dvec3(1.0, -0.5, 0.0));
  fogRay.TowardsLight = glm::normalize(glm::dvec3(0.3, 0.9, 0.2));
  const std::vector<double> reference = UniformTexelBoundaries(columns, delta);
  OracleRay ray = UniformRay(columns, delta, columns, 0.5);
  ray.HasForms = true;
  ray.Form = ray.ReferenceForm = glm::dvec4(0.0, delta, 1.0, 0.0);
  const double s = ray.HitDistance;
  Reconstruction how;
  how.Lanczos = true;
  how.MaximumPieces = 8;

  const RectifiedShadowMap empty(columns, 1, 1.0f);
  const FilteredBasis lit = Prefilter(empty, [&](int) { return reference; }, 16, 1, fog.Sigma0);
  const double unshadowed =
    HeightFogScatteredFraction(fog, 1.0, fogRay.Origin, fogRay.Omega, s, fogRay.TowardsLight, 4096);
  const double got = EvaluateRay(lit, ray, fog.Sigma0, how, fogRay);
  std::printf("height fog, no occluders: %.6f against %.6f\n", got, unshadowed);
  EXPECT_NEAR(got, unshadowed, 5e-3 * unshadowed);

  // The far half of the ray in shadow (as the floor under an occluder): the fog's weight is
  // there, the reference weights' near the eye, so one lookup sees the ray mostly lit. The
  // exact fraction: the fog's own weights over each lit texel, 64 segments each.
  RectifiedShadowMap shadowed(columns, 1, 1.0f);
  for (int i = columns / 2; i < columns; ++i)
  {
    shadowed.At(i, 0) = 0.3f; // in front of the ray's depth 0.5
  }
  const FilteredBasis basis = Prefilter(shadowed, [&](int) { return reference; }, 16, 1, fog.Sigma0);
  double exact = 0.0, viewed = 1.0;
  for (int i = 0; i < columns; ++i)
  {
    double share = 0.0;
    for (int k = 0; k < 64; ++k)
    {
      share += HeightFogSegment(fog, fogRay.Origin, fogRay.Omega, (i + k / 64.0) * delta,
        (i + (k + 1) / 64.0) * delta, fogRay.TowardsLight, viewed);
    }
    exact += ray.Depth < shadowed.At(i, 0) ? share : 0.0;
  }
  Reconstruction one = how;
  one.MaximumPieces = 1;
  int pieces = 0;
  const double ePieces = std::abs(EvaluateRay(basis, ray, fog.Sigma0, how, fogRay, &pieces) - exact);
  const double eOne = std::abs(EvaluateRay(basis, ray, fog.Sigma0, one, fogRay) - exact);
  std::printf("height fog, the far half shadowed: |error| one piece %.5f, in %d pieces %.5f "
              "(exact %.5f)\n", eOne, pieces, ePieces, exact);
  EXPECT_GT(pieces, 1); // the fog's weights are not the reference's
  EXPECT_GT(eOne, 0.5 * exact);
  EXPECT_LT(ePieces, 0.005 * exact);
}

TEST(ScatteringOracle, ThroughADensityVolumeTheRayTakesItsOwnWeights)
{
  // A ray along +x from the eye: no density over its first half, density 1 (sigma_t 0.2) over
  // its far half, the light's transmittance 1 (no map). Its own weights lie in the far half,
  // the reference weights' (the homogeneous sigma_t 0.2) near the eye. Without occluders the
  // pieces give the closed form 1 - exp(-0.2 L / 2); with the far half shadowed they give 0,
  // where one lookup sees the ray mostly lit. Density 1 everywhere is the homogeneous ray.
  const int columns = 512;
  const double delta = 0.02, sigma = 0.2;
  const std::vector<double> reference = UniformTexelBoundaries(columns, delta);
  OracleRay ray = UniformRay(columns, delta, columns, 0.5);
  ray.HasForms = true;
  ray.Form = ray.ReferenceForm = glm::dvec4(0.0, delta, 1.0, 0.0);
  const double s = ray.HitDistance;
  Reconstruction how;
  how.Lanczos = true;
  how.MaximumPieces = 8;
  DensityVolume far;
  far.Grid.Dimensions = glm::ivec3(2, 2, 2);
  far.Grid.Origin = glm::dvec3(0.5 * s, -1.0, -1.0);
  far.Grid.Spacing = glm::dvec3(0.5 * s + 1.0, 2.0, 2.0);
  far.Grid.Sigma.assign(8, 1.0);
  std::vector<double> weights;
  far.ViewWeights(sigma, glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0), s, MediumRaySegments, weights);

  const RectifiedShadowMap empty(columns, 1, 1.0f);
  const FilteredBasis lit = Prefilter(empty, [&](int) { return reference; }, 16, 1, sigma);
  const double unshadowed = -std::expm1(-sigma * 0.5 * s);
  const double got = EvaluateRay(lit, ray, sigma, how, weights);
  std::printf("density volume, no occluders: %.6f against %.6f\n", got, unshadowed);
  EXPECT_NEAR(got, unshadowed, 5e-3 * unshadowed);

  RectifiedShadowMap shadowed(columns, 1, 1.0f);
  for (int i = columns / 2; i < columns; ++i)
  {
    shadowed.At(i, 0) = 0.3f; // in front of the ray's depth 0.5
  }
  const FilteredBasis basis = Prefilter(shadowed, [&](int) { return reference; }, 16, 1, sigma);
  Reconstruction one = how;
  one.MaximumPieces = 1;
  int pieces = 0;
  const double inPieces = EvaluateRay(basis, ray, sigma, how, weights, &pieces);
  const double oneLookup = EvaluateRay(basis, ray, sigma, one, weights);
  std::printf("density volume, the far half shadowed: one piece %.5f, in %d pieces %.5f (exact 0, "
              "the lit ray %.5f)\n", oneLookup, pieces, inPieces, unshadowed);
  EXPECT_GT(pieces, 1);
  EXPECT_GT(oneLookup, 0.3 * unshadowed);
  EXPECT_LT(std::abs(inPieces), 0.02 * unshadowed);

  // Density 1 everywhere: the reference's own weights, one piece, the homogeneous ray's one
  // lookup.
  DensityVolume everywhere = far;
  everywhere.Outside = 1.0;
  everywhere.ViewWeights(sigma, glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0), s, MediumRaySegments, weights);
  EXPECT_NEAR(EvaluateRay(basis, ray, sigma, how, weights, &pieces), EvaluateRay(basis, ray, sigma, one),
    1e-6);
  EXPECT_EQ(pieces, 1);
}
