#include "LightTransmittanceMap.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pss
{

namespace
{
bool HasExtinction(const PlacedExtinction& v)
{
  const glm::ivec3 n = v.Grid.Dimensions;
  return glm::all(glm::greaterThan(n, glm::ivec3(0))) &&
    v.Grid.Sigma.size() == size_t(n.x) * size_t(n.y) * size_t(n.z) &&
    std::any_of(v.Grid.Sigma.begin(), v.Grid.Sigma.end(), [](double s) { return s > 0.0; });
}
}

double LightTransmittanceMap::At(const glm::dvec3& world) const
{
  const glm::ivec3 n = this->Size;
  if (this->Empty() || this->T.size() != size_t(n.x) * size_t(n.y) * size_t(n.z))
  {
    return 1.0;
  }
  const glm::dvec3 r = glm::dvec3(this->WorldToMap * glm::dvec4(world, 1.0));
  const glm::dvec3 top(n - 1);
  const glm::dvec3 g = glm::clamp(r * top, glm::dvec3(0.0), top);
  const glm::ivec3 i = glm::clamp(glm::ivec3(glm::floor(g)), glm::ivec3(0), glm::max(n - 2, 0));
  const glm::dvec3 f = glm::clamp(g - glm::dvec3(i), 0.0, 1.0);
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::ivec3 d(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const glm::ivec3 p = glm::min(i + d, n - 1);
    const double w = (d.x ? f.x : 1.0 - f.x) * (d.y ? f.y : 1.0 - f.y) * (d.z ? f.z : 1.0 - f.z);
    sum += w * this->T[(size_t(p.z) * n.y + p.y) * n.x + p.x];
  }
  return sum;
}

glm::dmat4 LightTransmittanceMap::WorldToTexture() const
{
  const glm::dvec3 n(glm::max(this->Size, glm::ivec3(1)));
  return glm::scale(glm::translate(glm::dmat4(1.0), 0.5 / n), (n - 1.0) / n) * this->WorldToMap;
}

LightTransmittanceMap MakeDirectionalTransmittanceMap(
  const std::vector<PlacedExtinction>& volumes, const glm::dvec3& travel, int maxTexels)
{
  LightTransmittanceMap map;
  const double length = glm::length(travel);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return map;
  }
  // The light's frame: u and v across its travel, w along it.
  const glm::dvec3 w = travel / length;
  const glm::dvec3 u = glm::normalize(
    glm::cross(w, std::abs(w.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const glm::dvec3 v = glm::cross(w, u);
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  double spacing = std::numeric_limits<double>::max();
  std::vector<const PlacedExtinction*> used;
  for (const PlacedExtinction& volume : volumes)
  {
    const glm::dmat4 toWorld = glm::inverse(volume.WorldToGrid);
    if (!HasExtinction(volume) || !std::isfinite(toWorld[3][3]))
    {
      continue;
    }
    used.push_back(&volume);
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3 c((corner & 1) ? volume.Grid.Upper().x : volume.Grid.Lower().x,
        (corner & 2) ? volume.Grid.Upper().y : volume.Grid.Lower().y,
        (corner & 4) ? volume.Grid.Upper().z : volume.Grid.Lower().z);
      const glm::dvec3 x = glm::dvec3(toWorld * glm::dvec4(c, 1.0));
      const glm::dvec3 m(glm::dot(x, u), glm::dot(x, v), glm::dot(x, w));
      lo = glm::min(lo, m);
      hi = glm::max(hi, m);
    }
    for (int k = 0; k < 3; ++k)
    {
      spacing = std::min(spacing, volume.Grid.Spacing[k] * glm::length(glm::dvec3(toWorld[k])));
    }
  }
  if (used.empty() || !(spacing > 0.0) || !std::isfinite(spacing))
  {
    return map;
  }
  const int most = std::max(maxTexels, 4);
  // About one texel per spacing, and across the light one texel of margin on each side.
  glm::ivec3 n;
  for (int k = 0; k < 3; ++k)
  {
    const double extent = std::max(hi[k] - lo[k], spacing);
    const int margin = k < 2 ? 2 : 0;
    n[k] = std::clamp(int(std::ceil(extent / spacing)) + 1, 2, most - margin);
    const double texel = extent / (n[k] - 1);
    hi[k] = lo[k] + extent + (k < 2 ? texel : 0.0);
    lo[k] -= k < 2 ? texel : 0.0;
    n[k] += margin;
  }
  map.Size = n;
  const glm::dvec3 range = hi - lo;
  glm::dmat4 toMap(1.0);
  for (int k = 0; k < 3; ++k)
  {
    const glm::dvec3 axis = k == 0 ? u : k == 1 ? v : w;
    for (int c = 0; c < 3; ++c)
    {
      toMap[c][k] = axis[c] / range[k];
    }
    toMap[3][k] = -lo[k] / range[k];
  }
  map.WorldToMap = toMap;

  // Each column from the light's side: the midpoint rule at 4 points per spacing.
  const double slice = range.z / (n.z - 1);
  const int sub = std::max(1, int(std::ceil(4.0 * slice / spacing)));
  const double ds = slice / sub;
  map.T.assign(size_t(n.x) * n.y * n.z, 1.0f);
  for (int j = 0; j < n.y; ++j)
  {
    for (int i = 0; i < n.x; ++i)
    {
      const glm::dvec3 base =
        u * (lo.x + range.x * i / (n.x - 1)) + v * (lo.y + range.y * j / (n.y - 1)) + w * lo.z;
      double depth = 0.0;
      for (int k = 1; k < n.z; ++k)
      {
        for (int s = 0; s < sub; ++s)
        {
          const glm::dvec4 x(base + w * (slice * (k - 1) + ds * (s + 0.5)), 1.0);
          for (const PlacedExtinction* volume : used)
          {
            depth += volume->Grid.At(glm::dvec3(volume->WorldToGrid * x)) * ds;
          }
        }
        map.T[(size_t(k) * n.y + j) * n.x + i] = float(std::exp(-depth));
      }
    }
  }
  return map;
}

} // namespace pss
