#include "HeightFog.h"

#include "ScatteringPhysics.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pss
{

namespace
{
/// The exponent -(h - h0) / H of sigma_t at height @p h.
double ExponentAt(const HeightFog& fog, double h)
{
  return -(h - fog.Height0) / fog.ScaleHeight;
}
}

double HeightFog::ExtinctionAt(const glm::dvec3& x) const
{
  return this->Sigma0 * std::exp(std::min(ExponentAt(*this, glm::dot(x, this->Up)), MaximumExponent));
}

double HeightFog::OpticalDepth(
  const glm::dvec3& origin, const glm::dvec3& omega, double a, double b) const
{
  if (!(b > a) || this->Sigma0 == 0.0)
  {
    return 0.0;
  }
  // The exponent falls by |k| per unit of distance d from the ray's denser end:
  // sigma_t = sigma_t(denser end) exp(-|k| d), whose integral over the length L is
  // sigma_t(denser end) (1 - exp(-|k| L)) / |k| (TransmittanceIntegral, with its k -> 0
  // limit). Where the exponent is over MaximumExponent, sigma_t is its constant bound.
  const double k = std::abs(glm::dot(omega, this->Up)) / this->ScaleHeight;
  const double ea = ExponentAt(*this, glm::dot(origin + a * omega, this->Up));
  const double eb = ExponentAt(*this, glm::dot(origin + b * omega, this->Up));
  const double denser = std::max(ea, eb), length = b - a;
  if (denser <= MaximumExponent)
  {
    return this->Sigma0 * std::exp(denser) * TransmittanceIntegral(k, length);
  }
  const double capped = std::min(length, (denser - MaximumExponent) / k); // k = 0: all of it
  const double bound = this->Sigma0 * std::exp(MaximumExponent);
  return bound * (capped + TransmittanceIntegral(k, length - capped));
}

double HeightFog::OpticalDepthTowardsLight(const glm::dvec3& x, const glm::dvec3& towardsLight) const
{
  if (this->Sigma0 == 0.0)
  {
    return 0.0;
  }
  const double cosine = glm::dot(towardsLight, this->Up);
  if (!(cosine > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  // Up the light's ray the exponent falls by cos / H per unit: sigma_t(x) H / cos to infinity,
  // plus, below the bound's height, the stretch at the bound's constant sigma_t.
  const double exponent = ExponentAt(*this, glm::dot(x, this->Up));
  const double reach = this->ScaleHeight / cosine;
  if (exponent <= MaximumExponent)
  {
    return this->Sigma0 * std::exp(exponent) * reach;
  }
  return this->Sigma0 * std::exp(MaximumExponent) * ((exponent - MaximumExponent) * reach + reach);
}

double HeightFogSegment(const HeightFog& fog, const glm::dvec3& origin, const glm::dvec3& omega,
  double a, double b, const glm::dvec3& towardsLight, double& viewed)
{
  const double depth = fog.OpticalDepth(origin, omega, a, b);
  const glm::dvec3 middle = origin + 0.5 * (a + b) * omega;
  const double share =
    viewed * OneMinusExp(depth) * std::exp(-fog.OpticalDepthTowardsLight(middle, towardsLight));
  viewed *= std::exp(-depth);
  return share;
}

HeightFogMarch::HeightFogMarch(const HeightFog& fog, const glm::dvec3& origin,
  const glm::dvec3& omega, double s, int segments, const glm::dvec3& towardsLight)
  : Fog(fog)
  , Origin(origin)
  , Omega(omega)
  , TowardsLight(towardsLight)
  , Length(s / std::max(segments, 1))
{
  const double cosine = glm::dot(towardsLight, fog.Up);
  const double e0 = ExponentAt(fog, glm::dot(origin, fog.Up));
  const double e1 = ExponentAt(fog, glm::dot(origin + s * omega, fog.Up));
  // sigma_t(t) = sigma_t(0) exp(beta t): a segment of length d holds sigma_t(start) g, g =
  // (exp(beta d) - 1) / beta, and the light's depth at its middle is sigma_t(start)
  // exp(beta d / 2) H / cos. Within +-MaximumExponent along the ray, so that neither the
  // extinction nor the factor leaves a float's range (the GLSL twin's).
  const double beta = -glm::dot(omega, fog.Up) / fog.ScaleHeight;
  const double d = this->Length;
  const double bound = HeightFog::MaximumExponent;
  this->Recurrent = cosine > 0.0 && std::max(e0, e1) <= bound && std::min(e0, e1) >= -bound &&
    std::abs(beta * d) <= bound;
  if (this->Recurrent)
  {
    this->Ratio = std::exp(beta * d);
    this->DepthFactor = std::abs(beta * d) < 1e-9 ? d : std::expm1(beta * d) / beta;
    this->LightFactor = std::exp(0.5 * beta * d) * fog.ScaleHeight / cosine;
    this->Extinction = fog.Sigma0 * std::exp(e0);
  }
}

double HeightFogMarch::Next()
{
  const int i = this->Index++;
  if (!this->Recurrent)
  {
    return HeightFogSegment(this->Fog, this->Origin, this->Omega, i * this->Length,
      (i + 1) * this->Length, this->TowardsLight, this->Viewed);
  }
  const double depth = this->Extinction * this->DepthFactor;
  const double share =
    this->Viewed * OneMinusExp(depth) * std::exp(-this->Extinction * this->LightFactor);
  this->Viewed *= std::exp(-depth);
  this->Extinction *= this->Ratio;
  return share;
}

double DefaultScaleHeight(const double* bounds, const glm::dvec3& up, double fallbackLength)
{
  double extent = 0.0;
  if (bounds)
  {
    // The box's extent along up: the sum of its sides' projections.
    extent = std::abs(up.x) * (bounds[1] - bounds[0]) + std::abs(up.y) * (bounds[3] - bounds[2]) +
      std::abs(up.z) * (bounds[5] - bounds[4]);
  }
  return 0.25 * (extent > 0.0 && std::isfinite(extent) ? extent : fallbackLength);
}

double HeightFogScatteredFraction(const HeightFog& fog, double albedo, const glm::dvec3& origin,
  const glm::dvec3& omega, double s, const glm::dvec3& towardsLight, int steps)
{
  if (!(s > 0.0) || steps < 1 || fog.Sigma0 == 0.0 || albedo == 0.0)
  {
    return 0.0;
  }
  HeightFogMarch march(fog, origin, omega, s, steps, towardsLight);
  double sum = 0.0;
  for (int i = 0; i < steps; ++i)
  {
    sum += march.Next();
  }
  return albedo * sum;
}

} // namespace pss
