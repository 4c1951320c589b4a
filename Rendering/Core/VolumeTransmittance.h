#ifndef pss_VolumeTransmittance_h
#define pss_VolumeTransmittance_h
/**
 * @file VolumeTransmittance.h
 * @brief A semi-transparent volume's transmittance along a light ray, from VTK's scalar
 * opacity: the physics that graded volume shadows are tested against.
 *
 * The light reaching a point through a volume is E times the surfaces' visibility times
 * T = exp(-integral of sigma_vol along the light ray). VTK defines a volume's scalar opacity
 * per unit distance (vtkVolumeProperty::SetScalarOpacityUnitDistance, default 1): a sample of
 * opacity alpha holds back alpha of the light over that distance u, and VTK's GPU ray caster
 * corrects a step of length d to the opacity 1 - (1 - alpha)^(d / u)
 * (vtkOpenGLVolumeOpacityTable). That is the transmittance exp(-sigma_vol d) of the extinction
 * sigma_vol = -ln(1 - alpha) / u, so the light's attenuation and the volume's own look agree.
 */

#include <glm/glm.hpp>

#include <vector>

namespace pss
{

/// The opacity a volume sample may hold before it counts as opaque: 1 - 1e-6, so that an
/// opacity-1 sample passes 1e-6 of the light per unit distance instead of an infinite sigma.
constexpr double MaxVolumeOpacity = 1.0 - 1e-6;

/**
 * VTK's scalar opacity @p alpha over @p unitDistance as an extinction coefficient (per world
 * unit): -ln(1 - alpha) / unitDistance, alpha clamped to [0, MaxVolumeOpacity]. 0 where alpha
 * or unitDistance is NaN, alpha <= 0 or unitDistance <= 0 (the callers report bad input).
 */
double OpacityToExtinction(double alpha, double unitDistance);

/// A volume's extinction at vtkImageData's points (x fastest), trilinear between them, 0
/// outside the points' bounds.
struct ExtinctionGrid
{
  glm::ivec3 Dimensions = glm::ivec3(0);
  glm::dvec3 Origin = glm::dvec3(0.0);
  glm::dvec3 Spacing = glm::dvec3(1.0);
  std::vector<double> Sigma;

  /// The trilinear extinction at @p x; 0 outside, or for a grid whose Sigma does not match
  /// Dimensions.
  double At(const glm::dvec3& x) const;
  /// The points' bounds, lower and upper corner.
  glm::dvec3 Lower() const { return this->Origin; }
  glm::dvec3 Upper() const { return this->Origin + glm::dvec3(this->Dimensions - 1) * this->Spacing; }
};

/**
 * exp(-integral of sigma from @p a to @p b): the midpoint rule over the part of the segment
 * inside the grid, in steps of at most the smallest spacing / @p stepsPerSpacing. Trilinear
 * sigma is a cubic along a step inside a cell, so the error falls as the steps' square.
 */
double TransmittanceAlong(const ExtinctionGrid& grid, const glm::dvec3& a, const glm::dvec3& b,
  int stepsPerSpacing = 4);

} // namespace pss

#endif
