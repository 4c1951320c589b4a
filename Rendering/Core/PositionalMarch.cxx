#include "PositionalMarch.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pss
{

FalloffPeak FalloffPeakAlong(const SceneLight& light, const glm::dvec3& origin,
  const glm::dvec3& omega, double length)
{
  FalloffPeak peak;
  peak.T0 = glm::dot(light.Position - origin, omega);
  const double h = glm::length(origin + peak.T0 * omega - light.Position);
  const double span = std::max(length + std::abs(peak.T0), 1e-30);
  const glm::dvec3& c = light.Attenuation;
  const double plateau = c.z > 0.0 ? (c.x + c.y * h) / c.z : 1e6 * span * span;
  peak.Width = std::clamp(std::sqrt(h * h + plateau), 1e-6 * span, 1e3 * span);
  return peak;
}

glm::dvec3 MarchedInScattering(const SceneLight& light, const glm::dvec3& origin,
  const glm::dvec3& omega, double s, double sigmaT, double g, int steps,
  const std::function<bool(const glm::dvec3&)>& lit)
{
  if (!light.IsPositional() || steps < 1 || !(s > 0.0))
  {
    return glm::dvec3(0.0);
  }
  // A spot's cone is convex: the ray is inside it over one interval at most.
  const std::vector<glm::dvec2> inside = light.InsideIntervals(origin, omega, s);
  if (inside.empty())
  {
    return glm::dvec3(0.0);
  }
  const double a = inside.front().x, b = inside.back().y;
  FalloffPeak peak = FalloffPeakAlong(light, origin, omega, b - a);
  peak.Width = std::max({ peak.Width, a - peak.T0, peak.T0 - b });
  const double ua = std::atan((a - peak.T0) / peak.Width);
  const double du = (std::atan((b - peak.T0) / peak.Width) - ua) / steps;
  glm::dvec3 sum(0.0);
  for (int j = 0; j < steps; ++j)
  {
    const double r = peak.Width * std::tan(ua + (j + 0.5) * du); // t - t0
    const glm::dvec3 x = origin + (peak.T0 + r) * omega;
    if (lit(x))
    {
      const double dtdu = peak.Width + r * r / peak.Width; // w / cos^2 u
      sum += sigmaT * std::exp(-sigmaT * (peak.T0 + r)) * dtdu * du *
        light.ScatteredTowards(x, omega, sigmaT, g);
    }
  }
  return light.Irradiance * sum;
}

} // namespace pss
