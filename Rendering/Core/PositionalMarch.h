#ifndef pss_PositionalMarch_h
#define pss_PositionalMarch_h
/**
 * @file PositionalMarch.h
 * @brief The ray march towards a spot or point light (the ray-marched pass's, the reference
 * of every positional light): equi-angular segments (Kulla and Fajardo 2012).
 *
 * A positional light's falloff 1 / (c0 + c1 d + c2 d^2) peaks where the view ray passes the
 * light, and uniform segments miss the peak of a light near the ray. The march instead cuts
 * the part of the ray inside the light's cone into equal steps of u, t = t0 + w tan u
 * (FalloffPeak: t0 the closest approach, w the peak's width; for an inverse-square light u is
 * the angle seen from the light), which makes the falloff flat in u: the midpoint rule in u,
 *
 *   sum_j V(x_j) sigma_t exp(-sigma_t t_j) L(x_j) (dt/du)_j du,  dt/du = w / cos^2 u_j,
 *
 * L the light per unit of sigma_s (phase, falloff, the medium from the light) and x_j the
 * point at the segment's angular midpoint u_j. Where the falloff has no peak (w far longer
 * than the ray) the segments are uniform and this is the midpoint rule in t. It converges to
 * the exact integral (UnshadowedInScattering where nothing shadows) for any w > 0; w only
 * places the samples. A peak outside the interval by more than its width widens to that
 * distance, so that the ends' angles stay apart in float. pssCompositeRayMarched.glsl is the
 * twin on the GPU.
 */

#include "SceneLight.h"

#include <glm/glm.hpp>

#include <functional>

namespace pss
{

/// Where the falloff peaks along a ray: its closest approach t0 to the light, and the width w
/// with 1 / (c0 + c1 d + c2 d^2) ~ 1 / (c2 ((t - t0)^2 + w^2)) there.
struct FalloffPeak
{
  double T0 = 0.0;
  double Width = 1.0;
};

/**
 * The peak along origin + t omega, for a piece of the ray @p length long: w^2 = h^2 +
 * (c0 + c1 h) / c2, h the distance from the light to the ray, clamped to [1e-6, 1e3] times
 * length + |t0|. Without an inverse-square term there is no peak: w is the clamp's top, and the
 * angles are uniform in t to 1e-6. (pssClosestApproach is the twin.)
 */
FalloffPeak FalloffPeakAlong(const SceneLight& light, const glm::dvec3& origin,
  const glm::dvec3& omega, double length);

/**
 * The marched in-scattering per unit albedo of a positional light along origin + t omega,
 * t in [0, s], in @p steps equi-angular segments over the part of the ray inside the cone;
 * @p lit says whether a point sees the light (the shadow test). Per colour channel with a
 * pattern, as UnshadowedInScattering. Zero for a directional light, no steps, or s <= 0.
 */
glm::dvec3 MarchedInScattering(const SceneLight& light, const glm::dvec3& origin,
  const glm::dvec3& omega, double s, double sigmaT, double g, int steps,
  const std::function<bool(const glm::dvec3&)>& lit);

} // namespace pss

#endif
