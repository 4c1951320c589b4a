#ifndef pss_LightShadowProjection_h
#define pss_LightShadowProjection_h
/**
 * @file LightShadowProjection.h
 * @brief The standard (unrectified) shadow map of a directional light (Sec. 3.2): an
 * orthographic projection along the light that covers everything that can shadow the camera
 * frustum, as tightly as the scene allows.
 *
 * Laterally (across the light) it covers the camera frustum's footprint, intersected with the
 * scene's footprint: outside the scene there is nothing to cast a shadow, outside the frustum
 * nothing to receive one. Along the light it runs from the most upstream scene point to the
 * most downstream frustum point: blockers downstream of the whole frustum shadow nothing in it.
 * Depth is linear in v = (x - eye).L, the coordinate of the epipolar frame (EpipolarGeometry.h),
 * so that the rectification can turn a stored depth back into a blocker position exactly.
 */

#include "EpipolarGeometry.h"
#include "SceneLight.h"

#include <glm/glm.hpp>

#include <vector>

namespace pss
{

struct DirectionalShadowProjection
{
  /// World to OpenGL clip space (w = 1); window depth d = (v - VNear) / (VFar - VNear).
  glm::dmat4 WorldToClip{ 1.0 };
  EpipolarFrame Frame;
  double UMin = -1.0, UMax = 1.0; ///< extent along Frame.E1 (relative to the eye)
  double WMin = -1.0, WMax = 1.0; ///< extent along Frame.E2 (relative to the eye)
  double VNear = 0.0, VFar = 1.0; ///< extent along the light (relative to the eye)
  /// False when scene and frustum footprints do not overlap: nothing can shadow the frustum.
  bool HasBlockers = false;

  /// v = (x - eye).L of window depth d in [0, 1].
  double DepthToV(double d) const { return this->VNear + d * (this->VFar - this->VNear); }
};

/**
 * @p sceneBounds: the axis-aligned bounds of everything that casts shadows (xmin, xmax, ymin,
 * ymax, zmin, zmax), or nullptr for none. @p pad widens every extent by this fraction of its
 * size, so that geometry on the border is not clipped by rounding.
 */
DirectionalShadowProjection MakeDirectionalShadowProjection(const CameraFrustum& camera,
  const glm::dvec3& lightDirection, const double* sceneBounds, double pad = 0.01);

/**
 * One face of a positional light's shadow maps: a 90-degree perspective frustum from the light
 * along one of the world axes +x, -x, +y, -y, +z, -z (Face 0 to 5), the faces of a cube map
 * around it. A point light needs all six; a spot those its cone reaches (Sec. 6.2: an
 * omnidirectional source as several spotlights). Window depth is the perspective depth of the
 * face: monotonic along each light ray, so a point is lit when its depth is at most the stored
 * one.
 */
struct PositionalShadowFace
{
  int Face = 0;
  glm::dmat4 WorldToClip{ 1.0 };
};

/// The major axis of @p q as a face index (0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z).
int CubeFaceOf(const glm::dvec3& q);

/**
 * The shadow faces of a positional @p light that can shadow what @p camera sees: near and far
 * planes from the light to the nearest and farthest of the scene box's and the camera
 * frustum's corners (the far plane beyond them, the near one at least 1e-4 of the far
 * distance). @p sceneBounds as in MakeDirectionalShadowProjection, or nullptr.
 */
std::vector<PositionalShadowFace> MakePositionalShadowFaces(
  const SceneLight& light, const CameraFrustum& camera, const double* sceneBounds);

/// The largest side of a light's standard shadow map chosen by StandardShadowMapSize: a
/// directional light's, and each cube face of a positional light's.
constexpr int MaximumStandardShadowMapSize = 4096;
constexpr int MaximumShadowFaceSize = 2048;

/**
 * The side of a light's standard shadow map (@p cubeFace: of each of its cube faces), the one
 * size rule of every method: twice the larger side of the rectified map it is resampled into,
 * @p rectifiedSide, so that each rectified texel sees about two of its texels, within [512,
 * the maximum]; without a rectified map (@p rectifiedSide 0: the ray march) half the maximum.
 */
int StandardShadowMapSize(int rectifiedSide, bool cubeFace);

/**
 * Places a directional light's pattern in the scene (SceneLight PatternCenter, PatternWidth):
 * centred on the centre of @p bounds (xmin, xmax, ymin, ymax, zmin, zmax), or where there are
 * none on the camera's axis halfway between its clipping planes; @p width wide, or for 0 the
 * bounds' diagonal (the clipping range's length), so that the image spans the scene once.
 */
void PlaceDirectionalPattern(SceneLight& light, const CameraFrustum& camera, const double* bounds, double width);

} // namespace pss

#endif
