#include "DensityVolume.h"

#include "ScatteringPhysics.h"

#include <algorithm>
#include <cmath>

namespace pss
{

namespace
{
/// @p world in the grid's points (0 to Dimensions - 1 along each axis inside).
glm::dvec3 PointsOf(const DensityVolume& v, const glm::dvec4& world)
{
  return (glm::dvec3(v.WorldToGrid * world) - v.Grid.Origin) / v.Grid.Spacing;
}
/// The direction @p omega in the grid's points per unit of distance.
glm::dvec3 StepOf(const DensityVolume& v, const glm::dvec3& omega)
{
  return glm::dvec3(v.WorldToGrid * glm::dvec4(omega, 0.0)) / v.Grid.Spacing;
}
}

bool DensityVolume::Inside(const glm::dvec3& world) const
{
  const glm::dvec3 p = PointsOf(*this, glm::dvec4(world, 1.0));
  return glm::all(glm::greaterThanEqual(p, glm::dvec3(0.0))) &&
    glm::all(glm::lessThanEqual(p, glm::dvec3(this->Grid.Dimensions - 1)));
}

double DensityVolume::DensityAt(const glm::dvec3& world) const
{
  return this->Inside(world) ? this->Grid.At(glm::dvec3(this->WorldToGrid * glm::dvec4(world, 1.0)))
                             : this->Outside;
}

bool DensityVolume::Clip(const glm::dvec3& origin, const glm::dvec3& omega, double a, double b,
  double& t0, double& t1) const
{
  // The slabs of the points' bounds in the grid's points, where the ray is p0 + t p1.
  const glm::dvec3 p0 = PointsOf(*this, glm::dvec4(origin, 1.0));
  const glm::dvec3 p1 = StepOf(*this, omega);
  const glm::dvec3 top(this->Grid.Dimensions - 1);
  t0 = a;
  t1 = b;
  for (int i = 0; i < 3; ++i)
  {
    if (p1[i] == 0.0)
    {
      if (p0[i] < 0.0 || p0[i] > top[i])
      {
        return false;
      }
      continue;
    }
    const double u = -p0[i] / p1[i], w = (top[i] - p0[i]) / p1[i];
    t0 = std::max(t0, std::min(u, w));
    t1 = std::min(t1, std::max(u, w));
  }
  return t1 > t0;
}

int DensityVolume::DensitySteps(double cells, int maxSteps)
{
  return int(std::clamp(std::ceil(2.0 * cells), 1.0, double(std::max(maxSteps, 1))));
}

double DensityVolume::DepthAlong(
  const glm::dvec3& origin, const glm::dvec3& omega, double a, double b, int maxSteps) const
{
  if (!(b > a))
  {
    return 0.0;
  }
  double t0, t1;
  if (!this->Clip(origin, omega, a, b, t0, t1))
  {
    return this->Outside * (b - a);
  }
  const glm::dvec3 p1 = StepOf(*this, omega);
  const int steps = DensitySteps(glm::length(p1) * (t1 - t0), maxSteps);
  const double dt = (t1 - t0) / steps;
  double inside = 0.0;
  for (int j = 0; j < steps; ++j)
  {
    const glm::dvec3 x = origin + (t0 + (j + 0.5) * dt) * omega;
    inside += this->Grid.At(glm::dvec3(this->WorldToGrid * glm::dvec4(x, 1.0)));
  }
  return this->Outside * ((b - a) - (t1 - t0)) + inside * dt;
}

PlacedExtinction DensityVolume::Extinction(double sigma0) const
{
  PlacedExtinction out;
  out.Grid = this->Grid;
  for (double& s : out.Grid.Sigma)
  {
    s *= sigma0;
  }
  out.WorldToGrid = this->WorldToGrid;
  return out;
}

void DensityVolume::ViewWeights(double sigma0, const glm::dvec3& origin, const glm::dvec3& omega,
  double s, int segments, std::vector<double>& cumulative) const
{
  cumulative.assign(size_t(segments) + 1, 0.0);
  double viewed = 1.0;
  const double d = s / segments;
  for (int k = 0; k < segments; ++k)
  {
    const double depth =
      sigma0 * this->DepthAlong(origin, omega, k * d, (k + 1) * d, DensitySamplesPerSegment);
    cumulative[size_t(k) + 1] = cumulative[size_t(k)] + HeterogeneousSegment(depth, 1.0, viewed);
  }
}

double HeterogeneousSegment(double depth, double lightTransmittance, double& viewed)
{
  const double share = viewed * OneMinusExp(depth) * lightTransmittance;
  viewed *= std::exp(-depth);
  return share;
}

} // namespace pss
