// Sec. 6.1, Fig. 6: the linear rectification matrix, its degeneracy test, and the step along
// a row (the paper's constant growth factor d against the exact inverse mapping).
#include "AnalyticScene.h"
#include "LinearRectification.h"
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
constexpr double Degree = 3.14159265358979323846 / 180.0;
}

TEST(LinearRectification, ViewRaysMapToOneRowAtConstantDepthLeftToRight)
{
  std::mt19937 rng(11);
  int tested = 0;
  for (int c = 0; c < 400; ++c)
  {
    const RandomConfiguration cfg = MakeRandomConfiguration(rng);
    const LinearRectification rect(cfg.Camera, cfg.Light);
    if (rect.IsDegenerate(2.0 * Degree))
    {
      continue;
    }
    ++tested;
    for (int r = 0; r < 20; ++r)
    {
      const glm::dvec3 omega = RandomViewDirection(cfg.Camera, rng);
      const double tNear = cfg.Camera.Near / glm::dot(omega, cfg.Camera.Forward);
      const double tFar = cfg.Camera.Far / glm::dot(omega, cfg.Camera.Forward);
      const RectifiedCoordinates first = rect.ToRectified(cfg.Camera.Eye + tNear * omega);
      double previous = -1.0;
      for (int i = 0; i <= 16; ++i)
      {
        const double t = tNear * std::pow(tFar / tNear, i / 16.0);
        const RectifiedCoordinates p = rect.ToRectified(cfg.Camera.Eye + t * omega);
        ASSERT_NEAR(p.Row, first.Row, 1e-9) << "configuration " << c;
        ASSERT_NEAR(p.Depth, first.Depth, 1e-9) << "configuration " << c;
        ASSERT_GT(p.Column, previous) << "configuration " << c; // left to right
        previous = p.Column;
        // The map tightly holds the frustum: rows and columns in [0, 1], depth inside the margin.
        ASSERT_GE(p.Row, -1e-9);
        ASSERT_LE(p.Row, 1 + 1e-9);
        ASSERT_GE(p.Depth, rect.DepthMargin() - 1e-9);
        ASSERT_LE(p.Depth, 1 - rect.DepthMargin() + 1e-9);
        ASSERT_LE(p.Column, 1 + 1e-9);
      }
      // Another ray of the same epipolar slice (the plane through the eye and the light
      // direction that holds omega) lands on the same row.
      const glm::dvec3 n = glm::normalize(glm::cross(omega, cfg.Light));
      const glm::dvec3 other = glm::normalize(omega + 0.01 * glm::cross(n, omega));
      EXPECT_NEAR(rect.ToRectified(cfg.Camera.Eye + 5.0 * other).Row, first.Row, 1e-9);
    }
  }
  EXPECT_GT(tested, 200);
}

TEST(LinearRectification, MatrixIsTheLightFrustumOfFigureSix)
{
  const CameraFrustum cam = SpheresCamera();
  const LinearRectification rect(cam, SpheresLight());
  ASSERT_TRUE(rect.IsValid());
  // The bisectrix is perpendicular to the light; the light frustum is centred on the eye.
  EXPECT_NEAR(glm::dot(rect.Bisectrix(), SpheresLight()), 0.0, 1e-12);
  const glm::dvec4 eyeClip = rect.Matrix() * glm::dvec4(cam.Eye, 1.0);
  EXPECT_NEAR(eyeClip.w, 0.0, 1e-12);
  // Moving along the light changes only the depth: rows and columns are light rays.
  const glm::dvec3 x = cam.Eye + 8.0 * cam.Forward;
  const RectifiedCoordinates a = rect.ToRectified(x);
  const RectifiedCoordinates b = rect.ToRectified(x + 2.0 * SpheresLight());
  EXPECT_NEAR(a.Column, b.Column, 1e-12);
  EXPECT_NEAR(a.Row, b.Row, 1e-12);
  EXPECT_GT(b.Depth, a.Depth); // farther along the light's travel: farther from the light
}

TEST(LinearRectification, DegeneracyTest)
{
  const CameraFrustum cam = CameraFrustum::LookAt(
    glm::dvec3(0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), 40, 1.5, 0.1, 100);
  // Light from the side: fine.
  EXPECT_FALSE(LinearRectification(cam, { 1, -0.3, 0.2 }).IsDegenerate(5 * Degree));
  // Looking into the light, or with the light straight from behind: impossible.
  EXPECT_TRUE(LinearRectification(cam, { 0, 0, 1 }).IsDegenerate(5 * Degree));
  EXPECT_FALSE(LinearRectification(cam, { 0, 0, 1 }).IsValid());
  EXPECT_TRUE(LinearRectification(cam, { 0, 0, -1 }).IsDegenerate(5 * Degree));
  // The light 0.1 degree outside the view cone: constructible, but degenerate.
  const double edge = 20.0 * Degree + 0.1 * Degree; // vertical half angle 20 degrees
  const LinearRectification near(cam, { 0, -std::sin(edge), std::cos(edge) });
  EXPECT_NEAR(near.MinAngleToLightAxis(), 0.1 * Degree, 1e-6);
  EXPECT_TRUE(near.IsDegenerate(1 * Degree));
  EXPECT_FALSE(near.IsDegenerate(0.05 * Degree));
}

TEST(LinearRectification, InverseMappingGivesExactTexelDistances)
{
  const CameraFrustum cam = SpheresCamera();
  const LinearRectification rect(cam, SpheresLight());
  const int columns = 256;
  std::mt19937 rng(5);
  for (int r = 0; r < 20; ++r)
  {
    const glm::dvec3 omega = RandomViewDirection(cam, rng);
    const std::vector<double> t = rect.RayTexelBoundaries(omega, columns);
    EXPECT_EQ(t[0], 0.0);
    for (int i = 1; i <= columns; ++i)
    {
      EXPECT_NEAR(rect.ToRectified(cam.Eye + t[i] * omega).Column, double(i) / columns, 1e-10);
    }
  }
}

TEST(LinearRectification, RowPositionsAreHarmonicNotGeometric)
{
  // Perspective columns are uniform in 1/t: four uniformly spaced texels always have cross
  // ratio 4/3, which a geometric sequence matches only with d = 1 (docs/accuracy.md, Numerics).
  const CameraFrustum cam = SpheresCamera();
  const LinearRectification rect(cam, SpheresLight());
  const int columns = 512;
  const glm::dvec3 omega = rect.ReferenceRay(0.5);
  const std::vector<double> t = rect.RayTexelBoundaries(omega, columns);
  for (int i : { 1, 100, 400 })
  {
    const double a = t[i], b = t[i + 1], c = t[i + 2], d = t[i + 3];
    const double crossRatio = ((c - a) * (d - b)) / ((c - b) * (d - a));
    EXPECT_NEAR(crossRatio, 4.0 / 3.0, 1e-6) << "texel " << i;
    EXPECT_NEAR(1 / a - 1 / b, 1 / b - 1 / c, 1e-9 * (1 / a)); // harmonic
  }
}

TEST(LinearRectification, ConstantGrowthFactorMispredictsFarTexels)
{
  // docs/accuracy.md's worked example: 1024 columns, light-frustum near 0.5 and far 30, a ray along
  // the bisectrix (t = w). Steps between texel centres grow from 5e-4 to 1.55; d fitted to the
  // first three texel centres predicts the distance to the last texel as ~1.5 instead of ~28.7.
  const int n = 1024;
  const double nearW = 0.5, farW = 30.0;
  auto at = [&](double column) { return LinearRectification::DepthAtColumn(column, nearW, farW); };
  const double firstStep = at(1.5 / n) - at(0.5 / n);
  const double lastStep = at((n - 0.5) / n) - at((n - 1.5) / n);
  const double d = GrowthFactorFromTexelCentres(at(0.5 / n), at(1.5 / n), at(2.5 / n));
  const auto model = GrowthModelTexelBoundaries(n, firstStep, d);
  const double exactLast = at((n - 0.5) / n) - at(0.0);
  const double modelLast = 0.5 * (model[n - 1] + model[n]);
  std::printf("steps %.3g .. %.3g, d = %.6f, distance to last texel: exact %.2f, model %.2f\n",
    firstStep, lastStep, d, exactLast, modelLast);
  EXPECT_NEAR(firstStep, 5.0e-4, 0.3e-4);
  EXPECT_NEAR(lastStep, 1.55, 0.02);
  EXPECT_NEAR(exactLast, 28.7, 0.1);
  EXPECT_NEAR(modelLast, 1.5, 0.1);
  // Hence weights: the model's T' at the last texel against the exact texel's weight.
  const double sigma = 0.05;
  const double exactWeight =
    SegmentScatteringWeight(sigma, at((n - 1.0) / n) - at(0.0), at(1.0) - at(0.0));
  const double modelWeight = GrowthModelWeight(n - 1, firstStep, d, sigma);
  std::printf("weight of the last texel at sigma_t %.2f: exact %.4g, constant-d model %.4g\n",
    sigma, exactWeight, modelWeight);
  EXPECT_GT(exactWeight / modelWeight, 5.0);
}
