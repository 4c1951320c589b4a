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

bool LightTransmittanceMap::MapCoordinates(const glm::dvec3& world, glm::dvec3& out) const
{
  const glm::dvec4 r = this->WorldToMap * glm::dvec4(world, 1.0);
  if (!this->Positional)
  {
    out = glm::dvec3(r);
    return true;
  }
  if (!(r.w > 0.0))
  {
    return false;
  }
  const double span = this->Distances.y - this->Distances.x;
  out = glm::dvec3(r.x / r.w, r.y / r.w,
    span > 0.0 ? (glm::length(world - this->Light) - this->Distances.x) / span : 0.0);
  return true;
}

double LightTransmittanceMap::At(const glm::dvec3& world) const
{
  const glm::ivec3 n = this->Size;
  glm::dvec3 r;
  if (this->Empty() || this->T.size() != size_t(n.x) * size_t(n.y) * size_t(n.z) ||
    !this->MapCoordinates(world, r))
  {
    return 1.0;
  }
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
  // Homogeneous: the offset scales with the fourth row, so it holds after the division too.
  return glm::scale(glm::translate(glm::dmat4(1.0), 0.5 / n), (n - 1.0) / n) * this->WorldToMap;
}

glm::dvec3 LightTransmittanceMap::DistanceToTexture() const
{
  const double n = std::max(this->Size.z, 1);
  const double span = this->Distances.y - this->Distances.x;
  return { span > 0.0 ? (n - 1.0) / n / span : 0.0, this->Distances.x, 0.5 / n };
}

namespace
{
/// The volumes that hold light back, their world corners and their finest point spacing.
struct VolumeBounds
{
  std::vector<const PlacedExtinction*> Used;
  std::vector<glm::dvec3> Corners;
  double Spacing = std::numeric_limits<double>::max();
};

VolumeBounds BoundsOf(const std::vector<PlacedExtinction>& volumes)
{
  VolumeBounds b;
  for (const PlacedExtinction& volume : volumes)
  {
    const glm::dmat4 toWorld = glm::inverse(volume.WorldToGrid);
    if (!HasExtinction(volume) || !std::isfinite(toWorld[3][3]))
    {
      continue;
    }
    b.Used.push_back(&volume);
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3 c((corner & 1) ? volume.Grid.Upper().x : volume.Grid.Lower().x,
        (corner & 2) ? volume.Grid.Upper().y : volume.Grid.Lower().y,
        (corner & 4) ? volume.Grid.Upper().z : volume.Grid.Lower().z);
      b.Corners.push_back(glm::dvec3(toWorld * glm::dvec4(c, 1.0)));
    }
    for (int k = 0; k < 3; ++k)
    {
      b.Spacing = std::min(b.Spacing, volume.Grid.Spacing[k] * glm::length(glm::dvec3(toWorld[k])));
    }
  }
  if (!(b.Spacing > 0.0) || !std::isfinite(b.Spacing))
  {
    b.Used.clear();
  }
  return b;
}

/// A frame whose third axis is @p w (unit).
void FrameAround(const glm::dvec3& w, glm::dvec3& u, glm::dvec3& v)
{
  u = glm::normalize(glm::cross(w, std::abs(w.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  v = glm::cross(w, u);
}

/// Texels along u and v over [lo, hi] at @p texel each, one of margin on each side, at most
/// @p most; widens the range by the margin.
int AcrossTexels(double& lo, double& hi, double texel, int most)
{
  const double extent = std::max(hi - lo, texel);
  const int n = std::clamp(int(std::ceil(extent / texel)) + 1, 2, most - 2);
  const double step = extent / (n - 1);
  hi = lo + extent + step;
  lo -= step;
  return n + 2;
}

/// The part [t0, t1] of the ray @p origin + t @p dir inside @p volume's points' box; t0 > t1
/// where it misses.
glm::dvec2 InsideGrid(const PlacedExtinction& volume, const glm::dvec3& origin, const glm::dvec3& dir)
{
  const glm::dvec3 o(volume.WorldToGrid * glm::dvec4(origin, 1.0));
  const glm::dvec3 d(volume.WorldToGrid * glm::dvec4(dir, 0.0));
  glm::dvec2 t(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  for (int k = 0; k < 3; ++k)
  {
    const double lo = volume.Grid.Lower()[k], hi = volume.Grid.Upper()[k];
    if (d[k] == 0.0)
    {
      if (o[k] < lo || o[k] > hi)
      {
        return { 1.0, 0.0 };
      }
      continue;
    }
    const double a = (lo - o[k]) / d[k], b = (hi - o[k]) / d[k];
    t = { std::max(t.x, std::min(a, b)), std::min(t.y, std::max(a, b)) };
  }
  return t;
}

/// T = exp(-depth) at each of @p n slices of the ray x(r) = @p origin + r @p dir, r from
/// @p r0 to @p r1, into @p out (stride @p stride): the midpoint rule at 4 points per spacing,
/// each step cut to the part inside each volume's box, so that the extinction's jump at the
/// box does not cost a step's worth of error (its slices need not line up with the box).
void MarchColumn(const std::vector<const PlacedExtinction*>& used, const glm::dvec3& origin,
  const glm::dvec3& dir, double r0, double r1, int n, double spacing, float* out, size_t stride)
{
  const double slice = (r1 - r0) / (n - 1);
  const int sub = std::max(1, int(std::ceil(4.0 * slice / spacing)));
  const double ds = slice / sub;
  std::vector<glm::dvec2> inside;
  for (const PlacedExtinction* volume : used)
  {
    inside.push_back(InsideGrid(*volume, origin, dir));
  }
  double depth = 0.0;
  out[0] = 1.0f;
  for (int k = 1; k < n; ++k)
  {
    for (int s = 0; s < sub; ++s)
    {
      const double a = r0 + slice * (k - 1) + ds * s;
      for (size_t v = 0; v < used.size(); ++v)
      {
        const double from = std::max(a, inside[v].x), to = std::min(a + ds, inside[v].y);
        if (to > from)
        {
          const glm::dvec4 x(origin + dir * (0.5 * (from + to)), 1.0);
          depth += used[v]->Grid.At(glm::dvec3(used[v]->WorldToGrid * x)) * (to - from);
        }
      }
    }
    out[k * stride] = float(std::exp(-depth));
  }
}
} // namespace

LightTransmittanceMap MakeDirectionalTransmittanceMap(
  const std::vector<PlacedExtinction>& volumes, const glm::dvec3& travel, int maxTexels)
{
  LightTransmittanceMap map;
  const double length = glm::length(travel);
  const VolumeBounds bounds = BoundsOf(volumes);
  if (!(length > 0.0) || !std::isfinite(length) || bounds.Used.empty())
  {
    return map;
  }
  // The light's frame: u and v across its travel, w along it.
  const glm::dvec3 w = travel / length;
  glm::dvec3 u, v;
  FrameAround(w, u, v);
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const glm::dvec3& x : bounds.Corners)
  {
    const glm::dvec3 m(glm::dot(x, u), glm::dot(x, v), glm::dot(x, w));
    lo = glm::min(lo, m);
    hi = glm::max(hi, m);
  }
  const double spacing = bounds.Spacing;
  const int most = std::max(maxTexels, 4);
  // About one texel per spacing, and across the light one texel of margin on each side.
  glm::ivec3 n;
  n.x = AcrossTexels(lo.x, hi.x, spacing, most);
  n.y = AcrossTexels(lo.y, hi.y, spacing, most);
  const double depth = std::max(hi.z - lo.z, spacing);
  n.z = std::clamp(int(std::ceil(depth / spacing)) + 1, 2, most);
  hi.z = lo.z + depth;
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

  // Each column from the light's side.
  map.T.assign(size_t(n.x) * n.y * n.z, 1.0f);
  const size_t stride = size_t(n.x) * n.y;
  for (int j = 0; j < n.y; ++j)
  {
    for (int i = 0; i < n.x; ++i)
    {
      const glm::dvec3 base = u * (lo.x + range.x * i / (n.x - 1)) + v * (lo.y + range.y * j / (n.y - 1));
      MarchColumn(bounds.Used, base, w, lo.z, hi.z, n.z, spacing, &map.T[size_t(j) * n.x + i], stride);
    }
  }
  return map;
}

LightTransmittanceMap MakePositionalTransmittanceMap(const std::vector<PlacedExtinction>& volumes,
  const glm::dvec3& light, int maxTexels, bool* lightAmongVolumes)
{
  LightTransmittanceMap map;
  if (lightAmongVolumes)
  {
    *lightAmongVolumes = false;
  }
  const VolumeBounds bounds = BoundsOf(volumes);
  if (bounds.Used.empty() || !std::isfinite(light.x + light.y + light.z))
  {
    return map;
  }
  // The axis from the light to the corners' centre; every corner must lie well in front of
  // the light's plane, where the projection onto the plane at unit distance is finite.
  glm::dvec3 centre(0.0);
  for (const glm::dvec3& x : bounds.Corners)
  {
    centre += x / double(bounds.Corners.size());
  }
  const double toCentre = glm::length(centre - light);
  const glm::dvec3 w = toCentre > 0.0 ? (centre - light) / toCentre : glm::dvec3(0.0);
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  double nearest = std::numeric_limits<double>::max(), farthest = 0.0;
  glm::dvec3 u(0.0), v(0.0);
  if (toCentre > 0.0)
  {
    FrameAround(w, u, v);
  }
  for (const glm::dvec3& x : bounds.Corners)
  {
    const glm::dvec3 d = x - light;
    const double along = glm::dot(d, w);
    if (!(toCentre > 0.0) || !(along > 0.1 * glm::length(d)))
    {
      if (lightAmongVolumes)
      {
        *lightAmongVolumes = true;
      }
      return map;
    }
    // The projection's extremes over the corners' hull are at corners (a linear-fractional
    // map with a positive denominator); so are the largest distance and the smallest
    // distance along the axis, a lower bound of the nearest point's.
    const glm::dvec2 p(glm::dot(d, u) / along, glm::dot(d, v) / along);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
    nearest = std::min(nearest, along);
    farthest = std::max(farthest, glm::length(d));
  }
  const double spacing = bounds.Spacing;
  const int most = std::max(maxTexels, 4);
  // About one texel per spacing at the centre's distance across the light.
  glm::ivec3 n;
  n.x = AcrossTexels(lo.x, hi.x, spacing / toCentre, most);
  n.y = AcrossTexels(lo.y, hi.y, spacing / toCentre, most);
  const double depth = std::max(farthest - nearest, spacing);
  n.z = std::clamp(int(std::ceil(depth / spacing)) + 1, 2, most);
  map.Size = n;
  map.Positional = true;
  map.Light = light;
  map.Distances = { nearest, nearest + depth };
  // (u, v) = ((d.u / d.w - lo) / range): rows of d.u - lo d.w, d.v - lo d.w, over d.w.
  const glm::dvec2 range = hi - lo;
  glm::dmat4 toMap(0.0);
  for (int c = 0; c < 3; ++c)
  {
    toMap[c][0] = (u[c] - lo.x * w[c]) / range.x;
    toMap[c][1] = (v[c] - lo.y * w[c]) / range.y;
    toMap[c][3] = w[c];
  }
  for (int k : { 0, 1, 3 })
  {
    toMap[3][k] = -(toMap[0][k] * light.x + toMap[1][k] * light.y + toMap[2][k] * light.z);
  }
  map.WorldToMap = toMap;

  map.T.assign(size_t(n.x) * n.y * n.z, 1.0f);
  const size_t stride = size_t(n.x) * n.y;
  for (int j = 0; j < n.y; ++j)
  {
    for (int i = 0; i < n.x; ++i)
    {
      const glm::dvec3 dir = glm::normalize(
        w + u * (lo.x + range.x * i / (n.x - 1)) + v * (lo.y + range.y * j / (n.y - 1)));
      MarchColumn(bounds.Used, light, dir, map.Distances.x, map.Distances.y, n.z, spacing,
        &map.T[size_t(j) * n.x + i], stride);
    }
  }
  return map;
}

} // namespace pss
