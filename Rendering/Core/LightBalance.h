#ifndef pss_LightBalance_h
#define pss_LightBalance_h
/**
 * @file LightBalance.h
 * @brief How bright a set of directional lights can make a white diffuse surface, and how far
 * fill lights are dimmed so that a key light and they together stay within 1.
 *
 * A Lambertian white surface of normal n under directional lights l_i of intensity I_i
 * receives E(n) = sum_i I_i max(0, n . l_i). ParaView's light kit (five camera lights) peaks
 * near 1 on its own; a scattering light (the sun) added to it pushes a surface facing both past
 * 1, which an 8-bit image shows as a flat white. The rule: the sun keeps its intensity and the
 * fill lights are scaled by (1 - sun) / peak(fill), so that no surface exceeds 1
 * (docs/physics.md, "Lighting").
 */

#include <glm/glm.hpp>

#include <vector>

namespace pss
{

/// A directional light: @p Direction towards the light (any length but 0), @p Intensity
/// times its colour per channel.
struct DirectionalLight
{
  glm::dvec3 Direction;
  glm::dvec3 Radiance;
};

/**
 * The largest irradiance over all normals, max_n sum_i Radiance_i max(0, n . l_i), per channel.
 * Evaluated on 4096 directions of a Fibonacci sphere and refined around the best: within
 * 1e-4 relative of the maximum (a clamped-cosine sum is smooth except on the lights' horizons).
 * Written here because GLM has no maximisation; 0 for no light.
 */
glm::dvec3 PeakIrradiance(const std::vector<DirectionalLight>& lights);

/**
 * The factor on the fill lights' intensities: min(1, max(0, 1 - key) / fill), @p key and
 * @p fill the largest channel of each peak irradiance. 1 where the fill has no peak; 0 where
 * the key alone reaches 1.
 */
double FillLightScale(double key, double fill);

/// The direction towards a vtkLight placed by SetDirectionAngle(@p elevation, @p azimuth),
/// degrees, in the camera's frame (x right, y up, z towards the viewer).
glm::dvec3 DirectionFromAngles(double elevation, double azimuth);

} // namespace pss

#endif
