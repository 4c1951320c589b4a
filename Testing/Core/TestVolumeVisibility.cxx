// A rectified texel's visibility through semi-transparent volumes (VolumeVisibility.h): its
// steps against a slab's closed form, under a sun and a point light; its basis against the
// transmittance along its light ray; a column that misses the volumes, a surface inside them.
#include "VolumeVisibility.h"

#include "FourierBasis.h"
#include "ReprojectionRectification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace
{
constexpr double Sigma = 0.8; // the slab's extinction per unit length

/// A slab of constant extinction over [-1, 1]^3 on a 9^3 grid.
pss::PlacedExtinction Slab()
{
  pss::PlacedExtinction v;
  v.Grid.Dimensions = glm::ivec3(9);
  v.Grid.Spacing = glm::dvec3(0.25);
  v.Grid.Origin = glm::dvec3(-1.0);
  v.Grid.Sigma.assign(9 * 9 * 9, Sigma);
  return v;
}

/// Its closed form under a light travelling down -y: exp(-sigma (1 - y)) through it.
double SlabTransmittance(double y)
{
  return std::exp(-Sigma * std::clamp(1.0 - y, 0.0, 2.0));
}

const glm::dvec3 Down(0.0, -1.0, 0.0);

pss::CameraFrustum Camera()
{
  return pss::CameraFrustum::LookAt(
    glm::dvec3(0.0, 0.5, 9.0), glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0), 40.0, 1.5, 0.1, 40.0);
}

double Sum(const std::vector<pss::VisibilityStep>& steps)
{
  return std::accumulate(steps.begin(), steps.end(), 0.0,
    [](double s, const pss::VisibilityStep& step) { return s + step.Weight; });
}
}

TEST(VolumeVisibility, AColumnBesideTheVolumesIsItsSurfaceAlone)
{
  const pss::LightTransmittanceMap map = pss::MakeDirectionalTransmittanceMap({ Slab() }, Down);
  const pss::ReprojectionRectification rect(Camera(), Down);
  const glm::dvec3 beside(3.0, 0.0, 0.0);
  EXPECT_FALSE(pss::ColumnThrough(map, beside).Crosses);
  const std::vector<pss::VisibilityStep> steps = pss::TexelVisibilitySteps(map, rect, beside, 0.7, 16);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].Depth, 0.7);
  EXPECT_EQ(steps[0].Weight, 1.0);
  std::vector<double> graded, plain;
  pss::FourierBasisOfSteps(steps, 16, graded);
  pss::FourierBasis(0.7, 16, plain);
  EXPECT_EQ(graded, plain);
}

TEST(VolumeVisibility, StepsFollowTheSlabsTransmittance)
{
  const pss::LightTransmittanceMap map = pss::MakeDirectionalTransmittanceMap({ Slab() }, Down);
  const pss::ReprojectionRectification rect(Camera(), Down);
  const glm::dvec3 point(0.3, 0.0, 0.2);
  const double floor = rect.ToRectified(glm::dvec3(0.3, -3.0, 0.2)).Depth;
  for (int m : { 16, 32 })
  {
    const std::vector<pss::VisibilityStep> steps = pss::TexelVisibilitySteps(map, rect, point, floor, m);
    ASSERT_GT(steps.size(), 2u);
    EXPECT_NEAR(Sum(steps), 1.0, 1e-12);
    double held = 0.0, previous = 0.0;
    for (size_t j = 0; j + 1 < steps.size(); ++j)
    {
      EXPECT_GE(steps[j].Weight, 0.0);
      EXPECT_GT(steps[j].Depth, previous) << "in order of depth, away from the light";
      previous = steps[j].Depth;
      held += steps[j].Weight;
    }
    // What reaches the floor: the whole slab's transmittance, exp(-1.6).
    EXPECT_NEAR(steps.back().Weight, SlabTransmittance(-1.0), 2e-3);
    EXPECT_NEAR(held, 1.0 - SlabTransmittance(-1.0), 2e-3);
    EXPECT_EQ(steps.back().Depth, floor);
  }
}

TEST(VolumeVisibility, ItsBasisReconstructsTheTransmittanceAlongTheLightRay)
{
  // The series with Lanczos' factors against T(z) H(z_i - z) along the texel's light ray,
  // further than 4 / M from the surface's jump. What is left is the series' smoothing of the
  // slab's kinks over its ramp (1/M wide): measured 0.040 at M 16 and 0.020 at M 32, so it
  // halves as M doubles.
  const pss::LightTransmittanceMap map = pss::MakeDirectionalTransmittanceMap({ Slab() }, Down);
  const pss::ReprojectionRectification rect(Camera(), Down);
  const glm::dvec3 point(0.3, 0.0, 0.2);
  const double floor = rect.ToRectified(glm::dvec3(0.3, -3.0, 0.2)).Depth;
  double previousWorst = 1.0;
  for (int m : { 16, 32 })
  {
    std::vector<double> basis, rays;
    pss::FourierBasisOfSteps(pss::TexelVisibilitySteps(map, rect, point, floor, m), m, basis);
    double worst = 0.0;
    int checked = 0;
    for (double y = 2.0; y > -2.9; y -= 0.05)
    {
      const double z = rect.ToRectified(glm::dvec3(0.3, y, 0.2)).Depth;
      if (std::abs(z - floor) < 4.0 / m || z < rect.DepthMargin() || z > 1.0 - rect.DepthMargin())
      {
        continue;
      }
      pss::FourierRayCoefficients(z, m, rays, true);
      const double v = pss::ReconstructVisibility(rays, basis.data());
      worst = std::max(worst, std::abs(v - SlabTransmittance(y)));
      ++checked;
    }
    EXPECT_GT(checked, 40);
    EXPECT_LT(worst, m == 32 ? 0.022 : 0.044) << "M " << m;
    EXPECT_LT(worst, 0.6 * previousWorst) << "M " << m << ": the error converges as 1/M";
    previousWorst = worst;
    std::printf("[ measured ] M %d: the graded basis within %.4f of T along the light ray\n", m, worst);
  }
}

TEST(VolumeVisibility, ASurfaceInsideTheVolumeHoldsBackWhatReachesIt)
{
  const pss::LightTransmittanceMap map = pss::MakeDirectionalTransmittanceMap({ Slab() }, Down);
  const pss::ReprojectionRectification rect(Camera(), Down);
  const glm::dvec3 point(0.3, 0.0, 0.2);
  const double middle = rect.ToRectified(glm::dvec3(0.3, 0.0, 0.2)).Depth;
  const std::vector<pss::VisibilityStep> steps = pss::TexelVisibilitySteps(map, rect, point, middle, 32);
  EXPECT_NEAR(Sum(steps), 1.0, 1e-12);
  for (size_t j = 0; j + 1 < steps.size(); ++j)
  {
    EXPECT_LT(steps[j].Depth, middle);
  }
  // Half the slab lies in front: exp(-0.8), to a step's width (1 / (2 M) of depth).
  EXPECT_NEAR(steps.back().Weight, SlabTransmittance(0.0), 0.03);
  // A surface in front of the volume: nothing of it.
  const double above = rect.ToRectified(glm::dvec3(0.3, 1.5, 0.2)).Depth;
  const std::vector<pss::VisibilityStep> none = pss::TexelVisibilitySteps(map, rect, point, above, 32);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].Weight, 1.0);
}

TEST(VolumeVisibility, APointLightsColumnRunsFromTheLight)
{
  const glm::dvec3 light(0.2, 8.0, -0.1);
  const pss::LightTransmittanceMap map = pss::MakePositionalTransmittanceMap({ Slab() }, light);
  ASSERT_FALSE(map.Empty());
  const glm::dvec3 point(0.3, 0.0, 0.2);
  const pss::TransmittanceColumn column = pss::ColumnThrough(map, point);
  ASSERT_TRUE(column.Crosses);
  const glm::dvec3 direction = glm::normalize(point - light);
  EXPECT_NEAR(glm::length(glm::cross(column.Near - light, direction)), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(glm::cross(column.Far - light, direction)), 0.0, 1e-9);
  EXPECT_LT(glm::length(column.Near - light), glm::length(column.Far - light));
  // Through the slab along that ray: its chord of 2 / cos(angle), trimmed by nothing.
  const pss::ReprojectionRectification rect(Camera(), direction);
  const double floor = rect.ToRectified(point + 3.0 * direction).Depth;
  const std::vector<pss::VisibilityStep> steps = pss::TexelVisibilitySteps(map, rect, point, floor, 32);
  EXPECT_NEAR(Sum(steps), 1.0, 1e-12);
  EXPECT_NEAR(steps.back().Weight, std::exp(-Sigma * 2.0 / std::abs(direction.y)), 0.01);
}

TEST(VolumeVisibility, StepCountResolvesTheBasis)
{
  EXPECT_EQ(pss::VolumeStepCount(0.0, 16), 1);
  EXPECT_EQ(pss::VolumeStepCount(0.1, 16), 4); // ceil(2 16 0.1)
  EXPECT_EQ(pss::VolumeStepCount(-0.1, 16), 4);
  EXPECT_EQ(pss::VolumeStepCount(2.0, 16), 32);
  EXPECT_EQ(pss::VolumeStepCount(std::nan(""), 16), 1);
}
