#include "LightBalance.h"

#include <algorithm>
#include <cmath>

namespace pss
{
namespace
{
glm::dvec3 Irradiance(const std::vector<DirectionalLight>& lights, const glm::dvec3& normal)
{
  glm::dvec3 sum(0.0);
  for (const DirectionalLight& light : lights)
  {
    sum += light.Radiance * std::max(0.0, glm::dot(normal, glm::normalize(light.Direction)));
  }
  return sum;
}
}

glm::dvec3 PeakIrradiance(const std::vector<DirectionalLight>& lights)
{
  glm::dvec3 peak(0.0);
  for (int channel = 0; channel < 3; ++channel)
  {
    // Coarse: a Fibonacci sphere; fine: a shrinking pattern search around the best normal.
    const int samples = 4096;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    glm::dvec3 best(0.0, 0.0, 1.0);
    double bestValue = -1.0;
    for (int i = 0; i < samples; ++i)
    {
      const double z = 1.0 - 2.0 * (i + 0.5) / samples;
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const glm::dvec3 n(r * std::cos(golden * i), r * std::sin(golden * i), z);
      const double value = Irradiance(lights, n)[channel];
      if (value > bestValue)
      {
        bestValue = value;
        best = n;
      }
    }
    for (double step = 0.05; step > 1e-6; step *= 0.5)
    {
      bool improved = true;
      while (improved)
      {
        improved = false;
        const glm::dvec3 u = glm::normalize(glm::cross(best, std::abs(best.x) < 0.9
            ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0)));
        const glm::dvec3 v = glm::cross(best, u);
        for (const glm::dvec3& d : { u, -u, v, -v })
        {
          const glm::dvec3 n = glm::normalize(best + step * d);
          const double value = Irradiance(lights, n)[channel];
          if (value > bestValue)
          {
            bestValue = value;
            best = n;
            improved = true;
          }
        }
      }
    }
    peak[channel] = std::max(0.0, bestValue);
  }
  return peak;
}

double FillLightScale(double key, double fill)
{
  if (!(fill > 0.0))
  {
    return 1.0;
  }
  return std::min(1.0, std::max(0.0, 1.0 - key) / fill);
}

glm::dvec3 DirectionFromAngles(double elevation, double azimuth)
{
  const double e = glm::radians(elevation), a = glm::radians(azimuth);
  return glm::dvec3(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
}

} // namespace pss
