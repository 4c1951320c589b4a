#include "MediumScale.h"

#include "ScatteringPhysics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pss
{

double DistanceToBox(const glm::dvec3& point, const double bounds[6])
{
  glm::dvec3 d(0.0);
  for (int a = 0; a < 3; ++a)
  {
    d[a] = std::max({ bounds[2 * a] - point[a], 0.0, point[a] - bounds[2 * a + 1] });
  }
  return glm::length(d);
}

double DistanceToFarthestCorner(const glm::dvec3& point, const double bounds[6])
{
  glm::dvec3 d(0.0);
  for (int a = 0; a < 3; ++a)
  {
    if (!(bounds[2 * a + 1] >= bounds[2 * a]) || !std::isfinite(bounds[2 * a + 1] - bounds[2 * a]))
    {
      return 0.0;
    }
    d[a] = std::max(std::abs(point[a] - bounds[2 * a]), std::abs(point[a] - bounds[2 * a + 1]));
  }
  return glm::length(d);
}

double ExtinctionFromOpticalDepth(double opticalDepth, double sceneLength, double fallbackLength)
{
  const auto usable = [](double length) { return length > 0.0 && std::isfinite(length); };
  const double length = usable(sceneLength) ? sceneLength : fallbackLength;
  if (!usable(length) || !(opticalDepth > 0.0))
  {
    return 0.0;
  }
  const double sigmaT = opticalDepth / length;
  return std::isfinite(sigmaT) ? sigmaT : 0.0;
}

double MaxHenyeyGreensteinPhase(double g)
{
  const double a = std::min(std::abs(g), 0.999);
  return HenyeyGreensteinPhase(a, 1.0);
}

double NearestRayDistance(const CameraFrustum& camera, const double bounds[6])
{
  if (!camera.Parallel)
  {
    return DistanceToBox(camera.Eye, bounds);
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i)
  {
    const glm::dvec3 corner(bounds[(i & 1) ? 1 : 0], bounds[(i & 2) ? 3 : 2], bounds[(i & 4) ? 5 : 4]);
    nearest = std::min(nearest, glm::dot(corner - camera.Eye, camera.Forward));
  }
  return std::isfinite(nearest) ? std::max(nearest, 0.0) : 0.0;
}

bool IsMediumOpaque(double sigmaT, double nearestRayDistance)
{
  return nearestRayDistance > 0.0 && Transmittance(sigmaT, nearestRayDistance) < OpaqueTransmittance;
}

double MaxInScatteredRadiance(
  double radianceScale, double sigmaT, double anisotropy, double longestRay)
{
  return radianceScale * MaxHenyeyGreensteinPhase(anisotropy) * OneMinusExp(sigmaT * longestRay);
}

} // namespace pss
