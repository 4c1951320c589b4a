#ifndef pss_ScatteringPhysics_h
#define pss_ScatteringPhysics_h
/**
 * @file ScatteringPhysics.h
 * @brief The physics contract of docs/physics.md: homogeneous medium, single scattering,
 * light undimmed on its way to the scattering point, distances from the eye.
 *
 * All functions are finite for every finite non-negative input, including sigma_t = 0 and very
 * large optical depths (they use expm1 and the sigma_t -> 0 limits explicitly).
 */

namespace pss
{

/// 1 - exp(-x), accurate for small x (docs/accuracy.md, Numerics: never `1 - exp(-x)` directly).
double OneMinusExp(double x);

/// Transmittance exp(-sigma_t * s) of a path of length s.
double Transmittance(double sigmaT, double s);

/// Integral_0^s exp(-sigma_t t) dt = (1 - exp(-sigma_t s)) / sigma_t, with the limit s at
/// sigma_t -> 0 (Sec. 5, "the analytic weight integral" without the factor sigma_t).
double TransmittanceIntegral(double sigmaT, double s);

/// Integral_a^b sigma_t exp(-sigma_t t) dt = exp(-sigma_t a) - exp(-sigma_t b), computed as
/// exp(-sigma_t a) * (1 - exp(-sigma_t (b - a))) so that thin segments keep their precision.
double SegmentScatteringWeight(double sigmaT, double a, double b);

/// Isotropic phase function 1 / (4 pi).
double IsotropicPhase();

/**
 * Henyey-Greenstein phase function, normalised over the sphere:
 * f = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos)^1.5). @p cosTheta is the cosine between the light's
 * travel direction and the direction from the scattering point towards the camera, so g > 0 is
 * brightest when looking into the light. @p g is clamped to [-0.999, 0.999].
 */
double HenyeyGreensteinPhase(double g, double cosTheta);

/**
 * The scattering-only term without shadows (V = 1), per unit irradiance and phase:
 * albedo * (1 - exp(-sigma_t s)). Multiply by E * f for the radiance of docs/physics.md.
 */
double UnshadowedScatteredFraction(double albedo, double sigmaT, double s);

} // namespace pss

#endif
