#ifndef pss_LightTransmittanceMap_h
#define pss_LightTransmittanceMap_h
/**
 * @file LightTransmittanceMap.h
 * @brief The volumes' transmittance towards a light as a light-space 3D map: what a view ray's
 * points read for graded volume shadows.
 *
 * For a directional light the map spans the volumes' footprint across the light (u, v) and
 * their extent along its travel (w); for a spot or point light, the directions from the light
 * that meet the volumes (u, v on the plane at unit distance along the light's axis towards
 * them, a perspective projection) and the distance from the light (w). Each (u, v) column is
 * marched once along its light ray, adding the optical depth of
 * every volume's trilinear extinction (VolumeTransmittance.h), and keeps T = exp(-depth) at
 * its slices: one march per column instead of one per point of every view ray, as deep
 * shadow maps (Lokovic and Veach 2000) store it. The first slice lies on the volumes' side
 * towards the light (T 1), the last on their far side (the whole column's T), and the
 * footprint has one texel of margin, outside every volume (T 1), so that a lookup clamped to
 * the map is right everywhere: in front of the volumes, behind them and beside them. Texel
 * centres sit on those ends, so the GPU's trilinear filter with clamp-to-edge reads what At
 * reads (pssVolumeTransmittance.glsl, its twin).
 */

#include "VolumeTransmittance.h"

#include <glm/glm.hpp>

#include <vector>

namespace pss
{

/// A volume placed in the world: its extinction on its points, and the frame of those points
/// from world coordinates (the volume's matrix and its image's origin, direction and spacing).
struct PlacedExtinction
{
  ExtinctionGrid Grid;
  glm::dmat4 WorldToGrid{ 1.0 };
};

struct LightTransmittanceMap
{
  glm::ivec3 Size = glm::ivec3(0); ///< texels along u, v, w
  /// World coordinates to the map's ranges, [0, 1] each from the first texel's centre to the
  /// last's: for a positional map u and v after the division by the fourth row (a point behind
  /// the light's plane, w <= 0, is outside the map: T 1), its third row unused.
  glm::dmat4 WorldToMap{ 1.0 };
  std::vector<float> T; ///< Size.x * Size.y * Size.z, u fastest
  /// A spot's or point light's map: w is the distance from Light, 0 to 1 over Distances.
  bool Positional = false;
  glm::dvec3 Light{ 0.0 };
  glm::dvec2 Distances{ 0.0, 1.0 }; ///< the first and the last slice's distance

  bool Empty() const { return this->T.empty(); }
  /// The map's coordinates of @p world (in [0, 1] inside it); false behind a positional
  /// light's plane.
  bool MapCoordinates(const glm::dvec3& world, glm::dvec3& out) const;
  /// The transmittance towards the light at @p world: trilinear between the texels, clamped to
  /// the map's ends; 1 for an empty map.
  double At(const glm::dvec3& world) const;
  /// World coordinates to the texture's coordinates (texel i's centre at (i + 0.5) / size);
  /// for a positional map u and v after the division, w by DistanceToTexture.
  glm::dmat4 WorldToTexture() const;
  /// A positional map's texture w as a (distance - d0) + c: (a, d0, c), d0 the first slice's
  /// distance (subtracted first, for float precision far from the light).
  glm::dvec3 DistanceToTexture() const;
};

/// The most texels along each of the map's axes: 128^3 floats hold 8 MiB.
constexpr int MaxTransmittanceTexels = 128;

/**
 * The map of @p volumes for a directional light travelling along @p travel: about one texel
 * per point spacing of the finest volume along each axis, at most @p maxTexels; each column
 * marched at 4 midpoints per point spacing. Empty when no volume has extinction or the
 * direction is not finite and non-zero.
 */
LightTransmittanceMap MakeDirectionalTransmittanceMap(const std::vector<PlacedExtinction>& volumes,
  const glm::dvec3& travel, int maxTexels = MaxTransmittanceTexels);

/**
 * The map of @p volumes for a spot or point light at @p light: the directions within the
 * volumes' bounds seen from the light and the distances from its nearest to its farthest
 * corner, about one texel per point spacing (at the volumes' distance across the light), at
 * most @p maxTexels; each column marched at 4 midpoints per point spacing. Empty where no
 * volume has extinction, and where the light is among the volumes' corners (a corner more than
 * 84 degrees off the axis towards their centre, or behind it): @p lightAmongVolumes then says
 * so, for the caller's message.
 */
LightTransmittanceMap MakePositionalTransmittanceMap(const std::vector<PlacedExtinction>& volumes,
  const glm::dvec3& light, int maxTexels = MaxTransmittanceTexels,
  bool* lightAmongVolumes = nullptr);

} // namespace pss

#endif
