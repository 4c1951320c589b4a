#ifndef pss_MediumScale_h
#define pss_MediumScale_h
/**
 * @file MediumScale.h
 * @brief The medium stated relative to the scene, and what a frame can tell about its look
 * before it is drawn (docs/physics.md, "Units and scale").
 *
 * Scientific data come in any unit, so a default extinction in world units fogs out a scene
 * in millimetres and vanishes in one in kilometres. The relative statement is an optical depth
 * along the longest view ray through the scene: sigma_t = tau / D, D the distance from the eye
 * to the farthest corner of the visible bounds, so the farthest surface keeps at least e^-tau of
 * its light however far the camera was reset. (The bounds' diagonal alone fogs out a scene
 * seen from ResetCamera's distance, about twice the diagonal: measured, contrast 0.12 of the
 * plain view at tau 1.) Every formula of the method is invariant under x -> k x,
 * sigma_t -> sigma_t / k, so a scene and its scaled copy render the same image.
 *
 * The diagnostics are bounds from the scene's box and the camera, computed on the CPU without a
 * read-back: they can say "every surface is fogged out" or "nothing scatters visibly" for sure,
 * and stay silent where they cannot tell.
 */

#include "EpipolarGeometry.h"

#include <glm/glm.hpp>

namespace pss
{

/// Distance from @p point to the nearest point of the box; 0 inside it.
double DistanceToBox(const glm::dvec3& point, const double bounds[6]);

/// Distance from @p point to the farthest corner of the box (xmin, xmax, ymin, ymax, zmin,
/// zmax); 0 when the box is empty (a minimum above its maximum) or not finite.
double DistanceToFarthestCorner(const glm::dvec3& point, const double bounds[6]);

/**
 * sigma_t of a medium whose optical depth across the length @p sceneLength is
 * @p opticalDepth: opticalDepth / sceneLength. Where the scene has no length (empty, a point)
 * @p fallbackLength is used (the passes give the camera's clipping range); 0 when neither is
 * positive and finite, so that a degenerate frame gets vacuum, never Inf.
 */
double ExtinctionFromOpticalDepth(double opticalDepth, double sceneLength, double fallbackLength);

/// The largest value of the Henyey-Greenstein phase function over all angles:
/// (1 + |g|) / (4 pi (1 - |g|)^2), at the angle the lobe points to.
double MaxHenyeyGreensteinPhase(double g);

/// Transmittances below this are "opaque" to the diagnostics.
constexpr double OpaqueTransmittance = 1e-3;

/// In-scattered values below one 8-bit step are "invisible" to the diagnostics.
constexpr double InvisibleRadiance = 1.0 / 255.0;

/**
 * A lower bound of every view ray's distance to the box: from the eye to the box's nearest
 * point, or (parallel camera) from the camera plane to the box's nearest corner along the view.
 * 0 where a ray may start inside it.
 */
double NearestRayDistance(const CameraFrustum& camera, const double bounds[6]);

/**
 * True if the medium hides every surface in the box, given NearestRayDistance: the
 * transmittance over it is under OpaqueTransmittance. False at distance 0 (a surface may then
 * be arbitrarily near): the test never warns wrongly.
 */
bool IsMediumOpaque(double sigmaT, double nearestRayDistance);

/**
 * An upper bound of the in-scattered radiance of any pixel: @p radianceScale (the largest
 * channel of the factor on E sigma_s f F, i.e. scale times albedo times E) times the phase
 * function's maximum times (1 - exp(-sigma_t s_max)), s_max the longest view ray.
 */
double MaxInScatteredRadiance(
  double radianceScale, double sigmaT, double anisotropy, double longestRay);

} // namespace pss

#endif
