#ifndef pss_HeightFog_h
#define pss_HeightFog_h
/**
 * @file HeightFog.h
 * @brief A medium whose extinction falls exponentially with height, the atmosphere's form:
 *
 *   sigma_t(x) = Sigma0 exp(-(h(x) - Height0) / ScaleHeight),   h(x) = dot(x, Up).
 *
 * Its optical depth along any straight ray is closed-form (the exponent is linear along the
 * ray), so the view's transmittance up to a point and the light's down to it need no march
 * (docs/physics.md, "Height fog"). Finite for finite inputs and ScaleHeight > 0: an optical
 * depth may be +inf (opaque: a directional light below the fog's horizon), never NaN.
 */
#include <glm/vec3.hpp>

namespace pss
{

struct HeightFog
{
  glm::dvec3 Up{ 0.0, 1.0, 0.0 }; ///< unit: the direction of increasing height
  double Sigma0 = 0.0;           ///< sigma_t at Height0, per world unit
  double ScaleHeight = 1.0;      ///< H > 0 in world units: sigma_t falls by e per H of height
  double Height0 = 0.0;          ///< h0 in world units

  /// sigma_t at @p x; its exponent is clamped to MaximumExponent, so that it stays finite.
  double ExtinctionAt(const glm::dvec3& x) const;

  /**
   * The optical depth Integral_a^b sigma_t(origin + t omega) dt along the unit direction
   * @p omega; 0 where b <= a. Factored at the denser end, so that a ray deep into the fog
   * neither overflows nor loses its thin end.
   */
  double OpticalDepth(const glm::dvec3& origin, const glm::dvec3& omega, double a, double b) const;

  /**
   * The optical depth from @p x towards a directional light, Integral_0^inf sigma_t(x + s
   * towardsLight) ds, with @p towardsLight unit: sigma_t(x) H / cos, cos its angle's cosine
   * to Up (with the bounded extinction's stretch where x lies below its height); +inf where
   * the light comes from the horizon or below (cos <= 0) and the fog is not empty.
   */
  double OpticalDepthTowardsLight(const glm::dvec3& x, const glm::dvec3& towardsLight) const;

  /// The exponent's bound: sigma_t is at most Sigma0 e^MaximumExponent (a float holds e^88,
  /// for a GLSL twin).
  static constexpr double MaximumExponent = 80.0;
};

/**
 * The scale height a fog takes when none is given: a quarter of the extent of @p bounds
 * (xmin, xmax, ymin, ymax, zmin, zmax; nullptr: none) along the unit @p up, or of
 * @p fallbackLength where the bounds are absent or flat along it, so that the fog thins across
 * the scene in any unit. Positive for a positive @p fallbackLength.
 */
double DefaultScaleHeight(const double* bounds, const glm::dvec3& up, double fallbackLength);

/**
 * The share of a ray's single scattering of a directional light through the fog on its
 * segment [a, b], per unit irradiance, phase and albedo: Integral_a^b sigma_t exp(-tau_view(t))
 * dt = T_view(a) (1 - exp(-tau_ab)) exactly (the form that keeps a thin segment's precision),
 * times the light's transmittance at the segment's middle. @p viewed is T_view(a) on entry
 * and T_view(b) on return.
 */
double HeightFogSegment(const HeightFog& fog, const glm::dvec3& origin, const glm::dvec3& omega,
  double a, double b, const glm::dvec3& towardsLight, double& viewed);

/**
 * HeightFogSegment over a ray's equal segments from its origin, in a recurrence: along a
 * straight ray the fog's extinction is exponential in the distance, so each segment's optical
 * depth, and the light's at its middle, is the last one's times one factor (two exponentials a
 * segment where HeightFogSegment takes five). Where the ray's exponent leaves
 * +-MaximumExponent (the bounded extinction, or one a float cannot hold), or a segment's
 * factor would, each segment is HeightFogSegment's own.
 */
class HeightFogMarch
{
public:
  HeightFogMarch(const HeightFog& fog, const glm::dvec3& origin, const glm::dvec3& omega,
    double s, int segments, const glm::dvec3& towardsLight);
  /// The next segment's share (HeightFogSegment's).
  double Next();

private:
  const HeightFog& Fog;
  glm::dvec3 Origin, Omega, TowardsLight;
  double Length;
  int Index = 0;
  bool Recurrent = false;
  double Extinction = 0.0, Ratio = 1.0, DepthFactor = 0.0, LightFactor = 0.0, Viewed = 1.0;
};

/**
 * The single-scattering fraction of a directional light through the fog, without shadows and
 * per unit irradiance and phase (times E f for the radiance; ScatteringPhysics.h's
 * UnshadowedScatteredFraction is its homogeneous twin): Integral_0^s albedo sigma_t(x(t))
 * exp(-tau_view(t)) exp(-tau_light(x(t))) dt, x(t) = origin + t omega, the light's optical
 * depth by OpticalDepthTowardsLight. Over @p steps equal segments (HeightFogMarch, the form
 * a ray march takes): exact where the light's depth is constant along the ray.
 */
double HeightFogScatteredFraction(const HeightFog& fog, double albedo, const glm::dvec3& origin,
  const glm::dvec3& omega, double s, const glm::dvec3& towardsLight, int steps);

} // namespace pss

#endif
