// Analytic test scene for the core tests: spheres over a ground plane, with exact ray
// intersections. It builds rectified shadow maps from the geometry (the CPU stand-in for the
// GPU's shadow-map render) and gives the exact scattering integral by a fine march with exact
// shadow rays, the ground truth the oracle must converge to.
#ifndef pss_AnalyticScene_h
#define pss_AnalyticScene_h

#include "Rectification.h"
#include "ScatteringOracle.h"

#include <glm/glm.hpp>

#include <random>
#include <vector>

namespace pss
{
namespace test
{

struct Sphere
{
  glm::dvec3 Center;
  double Radius;
};

struct AnalyticScene
{
  std::vector<Sphere> Spheres;
  double GroundHeight = 0.0; ///< plane y = GroundHeight, facing +y
  bool HasGround = true;

  /// The spheres-over-a-plane scene at @p scale (positions and sizes multiplied by it).
  static AnalyticScene SpheresOverPlane(double scale = 1.0);

  /// Distance along unit direction d from origin o to the first surface, or +inf.
  double Intersect(const glm::dvec3& o, const glm::dvec3& d) const;
  /// True if point x sees the light (nothing between it and the light along -lightDirection).
  bool Lit(const glm::dvec3& x, const glm::dvec3& lightDirection) const;
  /// True if point x sees a positional light at @p lightPosition (nothing on the segment).
  bool LitFrom(const glm::dvec3& x, const glm::dvec3& lightPosition) const;
  /// True if a sphere lies within @p distance of x along unit @p toLight (or x is inside one).
  bool SphereBetween(const glm::dvec3& x, const glm::dvec3& toLight, double distance) const;
};

/// Camera of the spheres scene at @p scale.
CameraFrustum SpheresCamera(double scale = 1.0, double aspect = 16.0 / 9.0);

/// Light direction of the spheres scene (travel direction, unit).
glm::dvec3 SpheresLight();

/**
 * Rectified shadow map of @p scene under @p rect, columns x rows: per texel the depth of the
 * first blocker on the light ray through the texel centre, clamped to [0, 1] (1 = none).
 * Works for every rectification by searching each texel's light ray in world space (from the
 * light's position for PositionalRectification).
 */
RectifiedShadowMap RenderRectifiedShadowMap(
  const AnalyticScene& scene, const Rectification& rect, int columns, int rows);

/// A pixel's view ray for the oracle: row, hit column, depth, boundaries (its own distances).
bool MakeOracleRay(const AnalyticScene& scene, const Rectification& rect, int columns, int rows,
  const glm::dvec3& direction, OracleRay& ray);

/// Exact scattered fraction along a view ray by a fine midpoint march with shadow rays to a
/// positional light at @p lightPosition (visibility only: no falloff, no phase).
double ExactPositionalScatteredFraction(const AnalyticScene& scene, const glm::dvec3& eye,
  const glm::dvec3& direction, double hitDistance, const glm::dvec3& lightPosition, double sigmaT,
  int steps);

/// Exact scattered fraction along a view ray by a fine midpoint march with shadow rays.
double ExactScatteredFraction(const AnalyticScene& scene, const glm::dvec3& eye,
  const glm::dvec3& direction, double hitDistance, const glm::dvec3& light, double sigmaT,
  int steps);

/// Relative RMSE of the whole method and of a march over the same map, against the exact.
struct PipelineError
{
  double VersusExact;
  double MarchVersusExact;
};

/**
 * The whole method on the spheres scene: rectified map from the geometry, prefilter with the
 * reference rays' distances, evaluation per direction (ringing suppression off); against
 * @p exact (ExactScatteredFraction per direction).
 */
PipelineError RunPipeline(const Rectification& rect, int m, int columns, int rows, double sigma,
  const std::vector<glm::dvec3>& directions, const std::vector<double>& exact);

/// Relative RMSE of @p values against @p reference (RMSE / RMS of the reference).
double RelativeRMSE(const std::vector<double>& values, const std::vector<double>& reference);

/// Random configurations: a camera looking somewhere and a light direction.
struct RandomConfiguration
{
  CameraFrustum Camera;
  glm::dvec3 Light;
};
RandomConfiguration MakeRandomConfiguration(std::mt19937& rng);

/// A random direction inside the view cone of @p camera.
glm::dvec3 RandomViewDirection(const CameraFrustum& camera, std::mt19937& rng);

} // namespace test
} // namespace pss

#endif
