#include "EpipoleDisc.h"

#include <algorithm>
#include <cmath>

namespace pss
{

double EpipoleMarchWeight(const glm::dvec3& omega, const glm::dvec3& light, double radius)
{
  if (!(radius > 0.0))
  {
    return 0.0;
  }
  // The angle to the nearer end of the axis, in [0, pi/2].
  const double angle =
    std::atan2(glm::length(glm::cross(omega, light)), std::abs(glm::dot(omega, light)));
  const double inner = EpipoleDiscInnerFraction * radius;
  return std::clamp((radius - angle) / (radius - inner), 0.0, 1.0);
}

bool EpipoleDiscOnScreen(double minAngleToLightAxis, double radius)
{
  return radius > 0.0 && minAngleToLightAxis < radius;
}

} // namespace pss
