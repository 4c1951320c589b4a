#ifndef pss_EpipolarGeometry_h
#define pss_EpipolarGeometry_h
/**
 * @file EpipolarGeometry.h
 * @brief The camera frustum and the epipolar parameterisation of a directional light's
 * rectified space (Sec. 3.2, Baran et al. 2010).
 *
 * Around the light axis through the eye C (direction L, the way the light travels), a point x
 * has epipolar coordinates: the slice angle phi (which half-plane through the axis holds it),
 * r = its distance from the axis, and v = (x - C).L. A view ray from C at angle theta to L keeps
 * phi and theta constant; along it r = t sin(theta), v = t cos(theta). The light ray through x is
 * the line (phi, r) = const, so the rectified shadow map is indexed by (phi, r) and stores the
 * angle theta_b = atan2(r, v_b) at which the eye sees the first blocker on that light ray: a
 * point on a view ray at angle theta is lit iff theta > theta_b.
 */

#include <glm/glm.hpp>

#include <array>

namespace pss
{

/// A perspective camera as vtkCamera describes one (vertical view angle, clipping planes
/// perpendicular to the view direction at distances Near and Far from the eye).
struct CameraFrustum
{
  glm::dvec3 Eye{ 0.0 };
  glm::dvec3 Forward{ 0.0, 0.0, -1.0 }; ///< unit view direction
  glm::dvec3 Up{ 0.0, 1.0, 0.0 };       ///< unit, orthogonal to Forward
  double ViewAngle = 30.0;              ///< vertical, degrees (vtkCamera::GetViewAngle)
  double Aspect = 1.0;                  ///< width / height
  double Near = 0.1;
  double Far = 100.0;
  /**
   * vtkCamera's WindowCenter: the image window's centre in units of its half size, (0, 0)
   * for the usual frustum centred on Forward. Tiles of a large screenshot (VTK's
   * vtkWindowToImageFilter, ParaView's SaveScreenshot) render off-axis frusta this way:
   * x in [(c.x - 1), (c.x + 1)] tan(angle / 2) aspect, likewise y.
   */
  glm::dvec2 WindowCenter{ 0.0 };
  /**
   * vtkCamera's ParallelProjection: every view ray runs along Forward from its own point on
   * the camera plane (through Eye, perpendicular to Forward), the image window ParallelScale
   * high (half its height, world units) around Eye. ViewAngle is then unused.
   */
  bool Parallel = false;
  double ParallelScale = 1.0;

  /// Builds an orthonormal frame from vtkCamera-style inputs (view-up need not be orthogonal).
  static CameraFrustum LookAt(const glm::dvec3& eye, const glm::dvec3& focalPoint,
    const glm::dvec3& viewUp, double viewAngle, double aspect, double nearDistance,
    double farDistance);

  glm::dvec3 Right() const;
  /// Directions from the eye through the four image corners, scaled to unit forward component,
  /// counter-clockwise from bottom-left.
  std::array<glm::dvec3, 4> CornerDirections() const;
  /// Unit direction from the eye through image point (x, y) in pixels of a w x h image, origin
  /// at the bottom-left image corner (pixel centres at half-integers), as OpenGL's window space.
  /// A parallel camera's rays all run along Forward.
  glm::dvec3 PixelDirection(double x, double y, int w, int h) const;
  /// Where the view ray of image point (x, y) starts: the eye, or (parallel) its point on the
  /// camera plane. Scattering is integrated from here (docs/physics.md).
  glm::dvec3 PixelOrigin(double x, double y, int w, int h) const;
  /**
   * The image window's four corners at distance @p nearDistance and four at @p farDistance
   * along Forward (counter-clockwise from bottom-left, near first): with 0 and Far, the
   * corners of the convex hull of every view ray, for either projection.
   */
  std::array<glm::dvec3, 8> CornerPoints(double nearDistance, double farDistance) const;
  /// The length of the longest view ray, from its origin to the far plane.
  double LongestRay() const;
  /// True if direction d (any length) lies inside the view cone from the eye.
  bool ConeContains(const glm::dvec3& d) const;
};

/// Epipolar coordinates of a point (see the file comment).
struct EpipolarPoint
{
  double Phi = 0.0;   ///< slice angle around the light axis, (-pi, pi]
  double R = 0.0;     ///< distance from the light axis through the eye
  double V = 0.0;     ///< signed distance along the light direction from the eye's plane
  double Theta = 0.0; ///< angle between (x - eye) and the light direction, [0, pi]
};

/// Orthonormal frame of the rectified space: the eye, the light direction and two axes
/// spanning the plane perpendicular to it.
struct EpipolarFrame
{
  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Light{ 0.0, 0.0, -1.0 }; ///< unit direction the light travels
  glm::dvec3 E1{ 1.0, 0.0, 0.0 };
  glm::dvec3 E2{ 0.0, 1.0, 0.0 };

  static EpipolarFrame Make(const glm::dvec3& eye, const glm::dvec3& lightDirection);
  EpipolarPoint ToEpipolar(const glm::dvec3& x) const;
  glm::dvec3 FromEpipolar(double phi, double r, double v) const;
  /// Unit vector perpendicular to the light pointing into the half-plane of slice phi.
  glm::dvec3 SliceDirection(double phi) const;
};

/// Angle between direction d (any length) and the light direction, [0, pi].
double AngleToLight(const glm::dvec3& d, const glm::dvec3& light);

/// Wraps an angle to (-pi, pi].
double WrapAngle(double a);

/**
 * Sec. 3.2 / 6.1: the bounds of the rectified space that enclose the camera frustum, from its
 * corners. Slices cover [PhiMin, PhiMax]; columns cover r in [0, RMax] (every view ray starts
 * on the axis at the eye); view-ray angles to the light cover [ThetaMin, ThetaMax].
 */
struct ReprojectionBounds
{
  double PhiMin = 0.0;
  double PhiMax = 0.0;
  double RMax = 0.0;
  double ThetaMin = 0.0;
  double ThetaMax = 0.0;
  bool LightAlongView = false;   ///< L is inside the view cone (light behind the camera)
  bool LightAgainstView = false; ///< -L is inside the view cone (looking into the light)
  /// Slices must cover the whole circle: the light axis pierces the view cone.
  bool FullCircle() const { return LightAlongView || LightAgainstView; }
  /// Smallest angle between any view ray and the light axis (either way): the measure of the
  /// degeneracy of every rectification (Sec. 6.1).
  double MinAngleToLightAxis() const;
};

ReprojectionBounds ComputeReprojectionBounds(
  const CameraFrustum& camera, const EpipolarFrame& frame);

/**
 * The two limit view rays of the epipolar slice whose half-plane is spanned by the light
 * direction and unit vector @p sliceDirection (perpendicular to it): the smallest and largest
 * angle to the light of the view rays in that half-plane. Returns false if the half-plane
 * misses the view cone.
 */
bool SliceLimitAngles(const CameraFrustum& camera, const glm::dvec3& light,
  const glm::dvec3& sliceDirection, double& thetaLow, double& thetaHigh);

/// Unit direction in the slice half-plane at angle theta to the light.
glm::dvec3 SliceRayDirection(const glm::dvec3& light, const glm::dvec3& sliceDirection, double theta);

} // namespace pss

#endif
