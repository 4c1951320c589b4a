#include "ScatteringPhysics.h"

#include <algorithm>
#include <cmath>

namespace pss
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
}

double OneMinusExp(double x)
{
  return -std::expm1(-x);
}

double Transmittance(double sigmaT, double s)
{
  return std::exp(-sigmaT * s);
}

double TransmittanceIntegral(double sigmaT, double s)
{
  const double x = sigmaT * s;
  // (1 - e^-x)/x -> 1 - x/2 as x -> 0; below 1e-8 the series is exact to double precision.
  if (x < 1e-8)
  {
    return s * (1.0 - 0.5 * x);
  }
  return OneMinusExp(x) / sigmaT;
}

double SegmentScatteringWeight(double sigmaT, double a, double b)
{
  return Transmittance(sigmaT, a) * OneMinusExp(sigmaT * (b - a));
}

double IsotropicPhase()
{
  return 1.0 / (4.0 * Pi);
}

double HenyeyGreensteinPhase(double g, double cosTheta)
{
  g = std::clamp(g, -0.999, 0.999);
  cosTheta = std::clamp(cosTheta, -1.0, 1.0);
  const double denom = 1.0 + g * g - 2.0 * g * cosTheta;
  return (1.0 - g * g) / (4.0 * Pi * denom * std::sqrt(denom));
}

double UnshadowedScatteredFraction(double albedo, double sigmaT, double s)
{
  return albedo * OneMinusExp(sigmaT * s);
}

} // namespace pss
