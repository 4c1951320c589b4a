#ifndef pss_VolumeVisibility_h
#define pss_VolumeVisibility_h
/**
 * @file VolumeVisibility.h
 * @brief A rectified texel's visibility through semi-transparent volumes, in the prefilter's
 * Fourier basis (stage 2 with graded volume shadows).
 *
 * A texel's light ray reaches depth z with V(z) = T(z) H(z_i - z): the volumes' transmittance
 * towards the light times the step of its surface at z_i. T falls from 1 as the ray crosses
 * the volumes, so V is a sum of steps: weight T(z_a) - T(z_b) at each stretch [z_a, z_b] of
 * the crossing, and T(z_i) at the surface, weights that sum to 1. Appendix A's basis is linear
 * in the visibility, so the texel's basis is the weighted sum of its steps' bases; the
 * constant term 1/2 stays (the weights sum to 1, V(0) = 1, V(1) = 0), the prefix sums and the
 * composite are those of surfaces, one lookup per region and piece. This is Fourier opacity
 * mapping (Jansen and Bavoil 2010) in the prefiltered single-scattering basis.
 *
 * The crossing is read from the light-space transmittance map (LightTransmittanceMap.h): the
 * texel's light ray is one of its (u, v) columns, from the first slice to the last.
 * The basis resolves depth to about 1/M (its ramp's width), so the crossing is cut into
 * 2 M steps per unit of rectified depth (VolumeStepCount), each a step at its middle: twice
 * as many changed the prefiltered image by 0.2% of the volume's shadow on a sphere of
 * constant density (Rendering.GradedAccuracy.sphere).
 * pssPrefilter.comp.glsl's pssGradedBasis is the twin.
 */

#include "LightTransmittanceMap.h"
#include "ScatteringOracle.h"

#include <glm/glm.hpp>

#include <vector>

namespace pss
{
class Rectification;

/// One step of a texel's visibility: @p Weight of the light is held back from @p Depth on.
struct VisibilityStep
{
  double Depth = 1.0;
  double Weight = 0.0;
};

/// The map's column along the light ray through a point: its texture (u, v) and the world
/// points of the map's first and last slice on that ray.
struct TransmittanceColumn
{
  bool Crosses = false; ///< false beside the map (T 1 everywhere) or behind the light's plane
  glm::dvec2 UV{ 0.0 };
  glm::dvec3 Near{ 0.0 }; ///< the first slice's point (towards the light)
  glm::dvec3 Far{ 0.0 };  ///< the last slice's
};

/// The column of @p map through world point @p point (for a positional map, the light ray
/// from map.Light through it).
TransmittanceColumn ColumnThrough(const LightTransmittanceMap& map, const glm::dvec3& point);

/// Steps per unit of rectified depth and per frequency (the shaders' PSS_VOLUME_STEPS).
constexpr double VolumeStepsPerFrequency = 2.0;

/// The steps across a crossing @p depthSpan deep in rectified depth for M @p m:
/// ceil(VolumeStepsPerFrequency M |span|), at least 1 and at most VolumeStepsPerFrequency M.
int VolumeStepCount(double depthSpan, int m);

/**
 * The visibility steps of the texel whose light ray runs through world point @p texelPoint and
 * whose surface lies at rectified depth @p surfaceDepth, in @p rect's depth (clamped to
 * [0, 1]) with M @p m: the crossing's steps in front of the surface, then the surface's with
 * the transmittance that reaches it. One step of weight 1 where the ray misses the volumes.
 */
std::vector<VisibilityStep> TexelVisibilitySteps(const LightTransmittanceMap& map,
  const Rectification& rect, const glm::dvec3& texelPoint, double surfaceDepth, int m);

/// Appendix A's basis of the visibility @p steps: sum_j Weight_j FourierBasis(Depth_j);
/// @p out is resized to 2M.
void FourierBasisOfSteps(const std::vector<VisibilityStep>& steps, int m, std::vector<double>& out);

/**
 * Stage 2's texel basis (PrefilterRow's TexelBasis) with the volumes of @p map over a map of
 * @p columns x @p rows of @p rect at M @p m: each texel's light ray runs through its row's
 * reference ray at the middle of the texel's distances (the light pattern's point).
 */
TexelBasis GradedTexelBasis(
  const LightTransmittanceMap& map, const Rectification& rect, int columns, int rows, int m);

/// The point of texel @p column of normalised row @p row that GradedTexelBasis takes.
glm::dvec3 TexelLightRayPoint(const Rectification& rect, int columns, int column, double row);

} // namespace pss

#endif
