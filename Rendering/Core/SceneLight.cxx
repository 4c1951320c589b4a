#include "SceneLight.h"

#include "ScatteringPhysics.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace pss
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// Adaptive Simpson on [a, b] (the classic recursion with Richardson's correction).
double Simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm,
  double fb, double whole, double tolerance, int depth)
{
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  const double delta = left + right - whole;
  if (depth <= 0 || std::abs(delta) <= 15.0 * tolerance)
  {
    return left + right + delta / 15.0;
  }
  return Simpson(f, a, m, fa, flm, fm, left, 0.5 * tolerance, depth - 1) +
    Simpson(f, m, b, fm, frm, fb, right, 0.5 * tolerance, depth - 1);
}

double Integrate(const std::function<double(double)>& f, double a, double b, double tolerance)
{
  // Eight panels first, so that a narrow peak (a point light close to the ray) is not missed
  // by the first estimate.
  double sum = 0.0;
  const int panels = 8;
  for (int i = 0; i < panels; ++i)
  {
    const double x0 = a + (b - a) * i / panels, x1 = a + (b - a) * (i + 1) / panels;
    const double f0 = f(x0), fm = f(0.5 * (x0 + x1)), f1 = f(x1);
    const double whole = (x1 - x0) / 6.0 * (f0 + 4.0 * fm + f1);
    sum += Simpson(f, x0, x1, f0, fm, f1, whole, tolerance / panels, 40);
  }
  return sum;
}
}

glm::dvec3 SceneLight::TravelDirectionAt(const glm::dvec3& x) const
{
  if (!this->IsPositional())
  {
    return this->Direction;
  }
  const glm::dvec3 d = x - this->Position;
  const double length = glm::length(d);
  return length > 0.0 ? d / length : this->Direction;
}

double SceneLight::DistanceTo(const glm::dvec3& x) const
{
  return this->IsPositional() ? glm::length(x - this->Position) : 0.0;
}

double SceneLight::FalloffAt(const glm::dvec3& x) const
{
  if (!this->IsPositional())
  {
    return 1.0;
  }
  const double d = glm::length(x - this->Position);
  double a = 1.0;
  if (this->Type == LightType::Spot)
  {
    const double cosAlpha = d > 0.0 ? glm::dot(x - this->Position, this->Direction) / d : 1.0;
    if (cosAlpha < std::cos(this->ConeAngle * Pi / 180.0))
    {
      return 0.0;
    }
    a = std::pow(std::max(cosAlpha, 0.0), this->Exponent);
  }
  const double denominator = this->Attenuation.x + this->Attenuation.y * d + this->Attenuation.z * d * d;
  return denominator > 0.0 ? a / denominator : 0.0;
}

void SceneLight::PatternFrame(glm::dvec3& right, glm::dvec3& up) const
{
  const glm::dvec3 axis = glm::normalize(this->Direction);
  // World +Y as up, as vtkCamera's default view up; +Z for an axis near Y (|a.y| > 0.99).
  const glm::dvec3 reference = std::abs(axis.y) > 0.99 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(0.0, 1.0, 0.0);
  up = glm::normalize(reference - glm::dot(reference, axis) * axis);
  // Seen from the light looking along its axis, as a camera with that view up sees it.
  right = glm::cross(axis, up);
}

glm::dvec2 SceneLight::PatternCoordinates(const glm::dvec3& x) const
{
  glm::dvec3 right, up;
  this->PatternFrame(right, up);
  const double aspect = this->Pattern ? this->Pattern->Aspect() : 1.0;
  if (this->Type == LightType::Directional)
  {
    const glm::dvec3 q = x - this->PatternCenter;
    return glm::dvec2(0.5) + glm::dvec2(glm::dot(q, right), glm::dot(q, up) / aspect) / this->PatternWidth;
  }
  // A spot: the perspective projection through the light, its cone's diameter across the
  // image's shorter side.
  const glm::dvec3 q = x - this->Position;
  const double depth = glm::dot(q, glm::normalize(this->Direction));
  const double side = 2.0 * std::tan(this->ConeAngle * Pi / 180.0) * std::max(1.0, 1.0 / aspect);
  const glm::dvec2 across(glm::dot(q, right), glm::dot(q, up) / aspect);
  return glm::dvec2(0.5) + across / (side * (depth > 0.0 ? depth : 1e-6 * glm::length(q)));
}

glm::dvec3 SceneLight::PatternAt(const glm::dvec3& x) const
{
  if (!this->HasPattern())
  {
    return glm::dvec3(1.0);
  }
  return this->Pattern->Sample(this->PatternCoordinates(x), this->Type == LightType::Directional);
}

glm::dvec3 SceneLight::ScatteredTowards(
  const glm::dvec3& x, const glm::dvec3& omega, double sigmaT, double g) const
{
  const double phase = HenyeyGreensteinPhase(g, glm::dot(this->TravelDirectionAt(x), -omega));
  return phase * this->FalloffAt(x) * std::exp(-sigmaT * this->DistanceTo(x)) * this->PatternAt(x);
}

std::vector<glm::dvec2> SceneLight::InsideIntervals(
  const glm::dvec3& origin, const glm::dvec3& omega, double s) const
{
  if (this->Type != LightType::Spot)
  {
    return { { 0.0, s } };
  }
  // Points inside the cone: f(t) = (q.a)^2 - c^2 |q|^2 >= 0 with q.a >= 0, q = origin - P +
  // t omega; f is a quadratic in t, and its roots (with t = 0 and s) split [0, s] into
  // pieces each wholly inside or outside. Test each piece's midpoint.
  const double c = std::cos(this->ConeAngle * Pi / 180.0);
  const glm::dvec3 q0 = origin - this->Position;
  const double qa = glm::dot(q0, this->Direction), wa = glm::dot(omega, this->Direction);
  const double A = wa * wa - c * c;
  const double B = 2.0 * (qa * wa - c * c * glm::dot(q0, omega));
  const double C = qa * qa - c * c * glm::dot(q0, q0);
  std::vector<double> cuts = { 0.0, s };
  if (std::abs(A) > 1e-14)
  {
    const double disc = B * B - 4.0 * A * C;
    if (disc >= 0.0)
    {
      const double root = std::sqrt(disc);
      for (const double t : { (-B - root) / (2.0 * A), (-B + root) / (2.0 * A) })
      {
        if (t > 0.0 && t < s)
        {
          cuts.push_back(t);
        }
      }
    }
  }
  else if (std::abs(B) > 1e-300)
  {
    const double t = -C / B;
    if (t > 0.0 && t < s)
    {
      cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<glm::dvec2> inside;
  for (size_t i = 0; i + 1 < cuts.size(); ++i)
  {
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    if (cuts[i + 1] > cuts[i] && this->FalloffAt(origin + mid * omega) > 0.0)
    {
      inside.push_back({ cuts[i], cuts[i + 1] });
    }
  }
  return inside;
}

glm::dvec3 UnshadowedInScattering(const SceneLight& light, const glm::dvec3& origin,
  const glm::dvec3& omega, double s, double sigmaT, double g, double tolerance)
{
  if (!(s > 0.0) || !(sigmaT > 0.0))
  {
    return glm::dvec3(0.0);
  }
  if (!light.IsPositional() && !light.HasPattern())
  {
    return light.Irradiance * HenyeyGreensteinPhase(g, glm::dot(light.Direction, -omega)) *
      OneMinusExp(sigmaT * s);
  }
  glm::dvec3 sum(0.0);
  for (int channel = 0; channel < (light.HasPattern() ? 3 : 1); ++channel)
  {
    const auto integrand = [&](double t) {
      return sigmaT * std::exp(-sigmaT * t) *
        light.ScatteredTowards(origin + t * omega, omega, sigmaT, g)[channel];
    };
    for (const glm::dvec2& interval : light.InsideIntervals(origin, omega, s))
    {
      // The tolerance relative to a first estimate of the interval's integral.
      const double scale = std::abs(Integrate(integrand, interval.x, interval.y, 1e-3)) + 1e-300;
      sum[channel] += Integrate(integrand, interval.x, interval.y, tolerance * scale);
    }
  }
  if (!light.HasPattern())
  {
    sum = glm::dvec3(sum.x);
  }
  return light.Irradiance * sum;
}

} // namespace pss
