#include "VolumeTransmittance.h"

#include <algorithm>
#include <cmath>

namespace pss
{

double OpacityToExtinction(double alpha, double unitDistance)
{
  if (!(alpha > 0.0) || !(unitDistance > 0.0))
  {
    return 0.0;
  }
  return -std::log1p(-std::min(alpha, MaxVolumeOpacity)) / unitDistance;
}

double ExtinctionGrid::At(const glm::dvec3& x) const
{
  const glm::ivec3 n = this->Dimensions;
  if (glm::any(glm::lessThan(n, glm::ivec3(1))) ||
    this->Sigma.size() != size_t(n.x) * size_t(n.y) * size_t(n.z))
  {
    return 0.0;
  }
  const glm::dvec3 g = (x - this->Origin) / this->Spacing; // in points
  const glm::dvec3 top(n - 1);
  if (glm::any(glm::lessThan(g, glm::dvec3(0.0))) || glm::any(glm::greaterThan(g, top)))
  {
    return 0.0;
  }
  // The cell's lower point, kept inside so that the upper face interpolates too.
  const glm::ivec3 i = glm::clamp(glm::ivec3(glm::floor(g)), glm::ivec3(0), glm::max(n - 2, 0));
  const glm::dvec3 f = glm::clamp(g - glm::dvec3(i), 0.0, 1.0);
  const auto value = [&](int dx, int dy, int dz) {
    const glm::ivec3 p = glm::min(i + glm::ivec3(dx, dy, dz), n - 1);
    return this->Sigma[(size_t(p.z) * n.y + p.y) * n.x + p.x];
  };
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
    sum += (dx ? f.x : 1.0 - f.x) * (dy ? f.y : 1.0 - f.y) * (dz ? f.z : 1.0 - f.z) *
      value(dx, dy, dz);
  }
  return sum;
}

double TransmittanceAlong(const ExtinctionGrid& grid, const glm::dvec3& a, const glm::dvec3& b,
  int stepsPerSpacing)
{
  // The segment's part inside the grid's bounds (slabs).
  const glm::dvec3 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double lo = grid.Lower()[k], hi = grid.Upper()[k];
    if (std::abs(d[k]) < 1e-300)
    {
      if (a[k] < lo || a[k] > hi)
      {
        return 1.0;
      }
      continue;
    }
    double u0 = (lo - a[k]) / d[k], u1 = (hi - a[k]) / d[k];
    if (u0 > u1)
    {
      std::swap(u0, u1);
    }
    t0 = std::max(t0, u0);
    t1 = std::min(t1, u1);
  }
  const double length = glm::length(d) * (t1 - t0);
  if (!(t1 > t0) || !(length > 0.0))
  {
    return 1.0;
  }
  const double spacing = std::min({ grid.Spacing.x, grid.Spacing.y, grid.Spacing.z });
  const int steps =
    std::max(1, int(std::ceil(length * std::max(stepsPerSpacing, 1) / spacing)));
  double depth = 0.0;
  for (int j = 0; j < steps; ++j)
  {
    depth += grid.At(a + (t0 + (t1 - t0) * (j + 0.5) / steps) * d);
  }
  return std::exp(-depth * length / steps);
}

} // namespace pss
