#ifndef pss_EpipoleDisc_h
#define pss_EpipoleDisc_h
/**
 * @file EpipoleDisc.h
 * @brief Where the epipolar parametrisation collapses, the composite ray-marches instead.
 *
 * The reprojection rectification (Sec. 3.2) gives a view ray's depth as its angle theta to
 * the light's axis and its columns as r = t sin(theta). Near the epipole (the screen point
 * towards the light) and the anti-epipole (away from it, the light behind the camera) both
 * collapse: theta spans a small fraction of the Fourier series' depth range, so M
 * frequencies cannot tell a ray's depth from its blockers', and the ray covers only the first
 * few columns. Measured on the spheres with the light 3 degrees off the view direction behind
 * the camera (Testing/Benchmark/pss_accuracy.py, 320x180, M 16): 70% of the squared error lies
 * within 5 pixels of the anti-epipole, 81% within 10. No M and no map size removes it (M 64
 * and a 4096 x 2048 map leave shadow error 0.22).
 *
 * The remedy is a small cone around the light's axis, both ways, in which the composite
 * marches the light's standard shadow map (which the reprojection renders anyway) over the
 * view ray, like vtkRayMarchedScatteringPass: its rays are nearly parallel to the light, so
 * their march crosses few shadow-map texels and a few dozen steps suffice. Its cost is
 * bounded by the cone's solid angle: at most a few percent of the pixels, and none where the
 * axis is off screen (the pass then compiles the composite without it). Between 3/4 of the
 * radius and the radius the two estimates blend linearly in the angle, so no seam shows.
 */

#include <glm/glm.hpp>

namespace pss
{

/// The share of the ray-marched estimate for a view ray of direction @p omega, the light
/// travelling along @p light (unit vectors), within a disc of angular radius @p radius
/// (radians) around either end of the light's axis (the epipole and the anti-epipole): 1
/// within 3/4 of the radius, 0 beyond it, linear in the angle between; 0 everywhere for a
/// radius of 0. The angle is atan2(|omega x light|, |omega . light|), exact near the axis
/// (acos of the dot product loses it in float).
double EpipoleMarchWeight(const glm::dvec3& omega, const glm::dvec3& light, double radius);

/// Whether a frame needs the disc at all: some view ray lies within @p radius of the light's
/// axis (@p minAngleToLightAxis, ReprojectionBounds::MinAngleToLightAxis).
bool EpipoleDiscOnScreen(double minAngleToLightAxis, double radius);

/// The inner radius, where the blend starts, as a fraction of the radius.
constexpr double EpipoleDiscInnerFraction = 0.75;

} // namespace pss

#endif
