#ifndef pss_DensityVolume_h
#define pss_DensityVolume_h
/**
 * @file DensityVolume.h
 * @brief A medium whose density is a scalar field on a grid: sigma_t(x) = sigma_0 rho(x), rho
 * trilinear between the grid's points inside their bounds and the outside density beyond
 * them (docs/physics.md, "Density volume"). pssMedium.glsl is its GLSL twin.
 *
 * The light is attenuated by the grid on its way to each point (its optical depth towards the
 * light joins the volumes' in the light-space transmittance map, LightTransmittanceMap.h); the
 * outside density, as the homogeneous medium, leaves a directional light unattenuated. The
 * view is attenuated by all of it.
 */

#include "LightTransmittanceMap.h" // PlacedExtinction

#include <glm/glm.hpp>

#include <vector>

namespace pss
{

/// The most steps DepthAlong takes inside the grid by default (the ray march's view).
constexpr int MaxDensitySteps = 256;
/// The density's samples per segment of ViewWeights: at most 32 a ray at 16 segments.
constexpr int DensitySamplesPerSegment = 2;

struct DensityVolume
{
  /// The density rho, in units of sigma_0 (the user's density times DensityScale), at the
  /// grid's points and its frame from world coordinates (as a volume's extinction is placed).
  ExtinctionGrid Grid;
  glm::dmat4 WorldToGrid{ 1.0 };
  /// rho outside the grid's bounds.
  double Outside = 0.0;

  /// Whether @p world lies within the grid's points' bounds.
  bool Inside(const glm::dvec3& world) const;
  /// rho at @p world: trilinear inside, Outside beyond.
  double DensityAt(const glm::dvec3& world) const;
  /**
   * Integral_a^b rho(origin + t omega) dt: Outside times the length beyond the grid's bounds,
   * and over the part inside the midpoint rule in DensitySteps equal steps, at most
   * @p maxSteps (0 where b <= a).
   */
  double DepthAlong(const glm::dvec3& origin, const glm::dvec3& omega, double a, double b,
    int maxSteps = MaxDensitySteps) const;
  /**
   * The steps the view's optical depth takes over a piece of the grid @p cells of its cells
   * long: two per cell crossed, 1 to @p maxSteps.
   */
  static int DensitySteps(double cells, int maxSteps = MaxDensitySteps);
  /// The part [t0, t1] of the ray inside the grid's bounds; false where it misses them.
  bool Clip(const glm::dvec3& origin, const glm::dvec3& omega, double a, double b, double& t0,
    double& t1) const;
  /// The grid with each density times @p sigma0: the extinction the light's map marches.
  PlacedExtinction Extinction(double sigma0) const;
  /**
   * The view's part of a ray's single scattering over @p segments equal segments of [0, s]:
   * their HeterogeneousSegment shares T_view(a) (1 - exp(-tau_ab)), tau_ab sigma0 times
   * DepthAlong in at most DensitySamplesPerSegment steps (a cost per ray that does not grow
   * with the grid's size beyond that), summed at the segments' ends:
   * @p cumulative[0] = 0 to [segments]. The light's transmittance 1 (the composite multiplies
   * each segment by the map's at its middle).
   */
  void ViewWeights(double sigma0, const glm::dvec3& origin, const glm::dvec3& omega, double s,
    int segments, std::vector<double>& cumulative) const;
};

/**
 * A segment's share of a directional light's single scattering, per unit irradiance, phase
 * and albedo, for a segment of optical depth @p depth whose light arrives with
 * @p lightTransmittance: T_view(a) (1 - exp(-depth)) T_light, exact where sigma_t and T_light
 * are constant over it. @p viewed is T_view(a) on entry and T_view(b) on return.
 */
double HeterogeneousSegment(double depth, double lightTransmittance, double& viewed);

} // namespace pss

#endif
