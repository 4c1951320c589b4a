#ifndef pss_SceneLight_h
#define pss_SceneLight_h
/**
 * @file SceneLight.h
 * @brief The one light model of every pass (docs/physics.md, "Positional lights"): a
 * directional, spot or point light with VTK's own cone, exponent and attenuation, and the
 * light it brings to a point of the medium.
 *
 * A directional light arrives undimmed (the paper's convention); a positional light sits in
 * the medium, and its light is attenuated by exp(-sigma_t d) on the way (d the distance from
 * the light). The irradiance falloff is VTK 9.1's surface shading's
 * (vtkOpenGLPolyDataMapper): E(x) = E0 A(x) / (c0 + c1 d + c2 d^2), A = (cos alpha)^Exponent
 * inside the cone (alpha between x - P and the axis) and 0 outside, for a cone angle of 90
 * degrees or less (a spot); above 90 VTK has no cone (a point light), and neither does this.
 *
 * A spot or directional light may project a pattern (LightPattern, Sec. 6.2), which weights
 * E along each light ray. Its image frame (PatternFrame) is the light's axis with an up
 * vector: world +Y made orthogonal to the axis, or world +Z where the axis is within about
 * 8 degrees of Y. A spot's image spans its cone's diameter across its shorter side (the cone
 * crops it to a disc; beyond the image its edge continues, where the falloff is 0); a
 * directional light's spans PatternWidth world units across, centred on the line through
 * PatternCenter, and tiles the plane.
 */

#include "LightPattern.h"

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace pss
{

enum class LightType
{
  Directional,
  Spot,
  Point
};

struct SceneLight
{
  LightType Type = LightType::Directional;
  /// Where a positional light is (world).
  glm::dvec3 Position{ 0.0 };
  /// Unit: the way a directional light travels, or a spot's axis (position to focal point).
  glm::dvec3 Direction{ 0.0, 0.0, -1.0 };
  /// Half-angle of a spot's cone in degrees (vtkLight::ConeAngle: 90 or less).
  double ConeAngle = 30.0;
  /// vtkLight::Exponent of the angular falloff inside the cone.
  double Exponent = 1.0;
  /// vtkLight::AttenuationValues (c0, c1, c2): 1 / (c0 + c1 d + c2 d^2).
  glm::dvec3 Attenuation{ 1.0, 0.0, 0.0 };
  /// E0 = Intensity * DiffuseColor.
  glm::dvec3 Irradiance{ 1.0 };
  /// The projected pattern, or none (a spot or directional light only).
  std::shared_ptr<const LightPattern> Pattern;
  /// A directional light's pattern: a point on its centre line, and its width in world units.
  glm::dvec3 PatternCenter{ 0.0 };
  double PatternWidth = 1.0;

  bool IsPositional() const { return this->Type != LightType::Directional; }

  /// Unit direction the light travels at @p x (for a positional light, from it to @p x).
  glm::dvec3 TravelDirectionAt(const glm::dvec3& x) const;
  /// Distance the light travels through the medium to @p x: 0 for a directional light.
  double DistanceTo(const glm::dvec3& x) const;
  /// The cone and distance falloff at @p x, without the medium: A / (c0 + c1 d + c2 d^2)
  /// (1 for a directional light, 0 outside a spot's cone).
  double FalloffAt(const glm::dvec3& x) const;
  /// E(x) before the medium: Irradiance * FalloffAt(x).
  glm::dvec3 IrradianceAt(const glm::dvec3& x) const { return this->Irradiance * this->FalloffAt(x); }

  /// True if the light projects a pattern (a spot or directional light with a non-empty one).
  bool HasPattern() const
  {
    return this->Pattern && !this->Pattern->IsEmpty() && this->Type != LightType::Point;
  }
  /// The pattern image's right and up axes (unit, orthogonal to Direction; see above).
  void PatternFrame(glm::dvec3& right, glm::dvec3& up) const;
  /// Normalised image coordinates of the light ray through @p x (behind a spot, far outside
  /// the image towards the side @p x lies on, so that its edge continues).
  glm::dvec2 PatternCoordinates(const glm::dvec3& x) const;
  /// The pattern's factor on E at @p x, per channel: 1 without a pattern.
  glm::dvec3 PatternAt(const glm::dvec3& x) const;
  /// IrradianceAt times PatternAt.
  glm::dvec3 PatternedIrradianceAt(const glm::dvec3& x) const
  {
    return this->IrradianceAt(x) * this->PatternAt(x);
  }
  /// The light at @p x per unit Irradiance and sigma_s that scatters along -@p omega (towards
  /// the eye): phase f(g, cos) * FalloffAt * exp(-sigma_t DistanceTo) * PatternAt, the
  /// integrand of every march and quadrature (the twin: pssPositionalLight times the pattern).
  glm::dvec3 ScatteredTowards(const glm::dvec3& x, const glm::dvec3& omega, double sigmaT, double g) const;

  /**
   * The distances t in [0, s] along origin + t omega where the ray enters and leaves a spot's
   * cone, sorted, as [t0, t1) intervals inside it; [0, s] for other lights.
   */
  std::vector<glm::dvec2> InsideIntervals(const glm::dvec3& origin, const glm::dvec3& omega, double s) const;
};

/**
 * The exact unshadowed in-scattering per unit albedo along origin + t omega, t in [0, s]:
 * Integral_0^s sigma_t f(cos(t)) E(x_t) exp(-sigma_t d(x_t)) exp(-sigma_t t) dt, f the
 * Henyey-Greenstein phase with cos between the light's travel at x_t and -omega. For a
 * directional light without a pattern that is E f (1 - exp(-sigma_t s)); otherwise adaptive
 * Simpson quadrature on each interval inside the cone (per colour channel, with the pattern),
 * to a relative tolerance of @p tolerance: the reference the passes are checked against where
 * the light is unshadowed.
 */
glm::dvec3 UnshadowedInScattering(const SceneLight& light, const glm::dvec3& origin,
  const glm::dvec3& omega, double s, double sigmaT, double g, double tolerance = 1e-10);

} // namespace pss

#endif
