#ifndef pss_Rectification_h
#define pss_Rectification_h
/**
 * @file Rectification.h
 * @brief What both rectifications of a directional light's shadow map provide (Sec. 3.2, 6.1).
 *
 * A rectified shadow map has one row per epipolar slice and columns running along the view
 * rays from the eye outwards; its depth is a function of a view ray's angle to the light, so
 * that it is constant along every view ray (Fig. 2). Coordinates here are normalised:
 * Column and Row in [0, 1] across the map, Depth in [0, 1] with 0 towards the light.
 * A view ray's depth lies in [Margin, 1 - Margin]: the truncated Fourier series of the step
 * jumps at |z_i - z| = 1 (docs/accuracy.md, Numerics), and the margin keeps every
 * (ray, blocker) pair away from that jump. Blockers outside the range are clamped to [0, 1].
 */

#include "EpipolarGeometry.h"

#include <glm/glm.hpp>

#include <limits>

#include <vector>

namespace pss
{

/// Normalised rectified coordinates of a point.
struct RectifiedCoordinates
{
  double Column = 0.0;
  double Row = 0.0;
  double Depth = 0.0;
};

/// The kinds of rectification; the shaders see them as PSS_RECTIFICATION_REPROJECTION, _LINEAR,
/// _PARALLEL and _POSITIONAL (pss::gl::RectificationKindDefines).
enum class RectificationKind
{
  Reprojection = 0, ///< Sec. 3.2: a standard shadow map resampled along epipolar slices
  Linear = 1,       ///< Sec. 6.1: rendered rectified through one projective matrix
  Parallel = 2,     ///< a parallel camera's affine map, rendered rectified
  Positional = 3    ///< Sec. 6.2: around a spot or point light, resampled from cube faces
};

/**
 * What the composite needs to place a view ray in the map (pssRectifiedRay.glsl, whose block
 * mirrors it), for a map of a given number of columns, and the view's angle to the light's
 * axis. Each kind fills its own fields; the others keep these defaults.
 */
struct RectifiedRayForm
{
  /// Eye-relative world to clip space of the map rendered rectified (RenderMatrix).
  glm::dmat4 EyeToClip{ 1.0 };
  /// The epipolar slices (reprojection, positional): the frame, the slices' angle phi about
  /// the axis (their first, middle and span), the largest distance from the axis, the view
  /// rays' angles theta to it (the largest and the span) and the depth margin
  /// (pssDepthOfTheta).
  glm::dvec3 FrameE1{ 0.0 };
  glm::dvec3 FrameE2{ 0.0 };
  double PhiMin = 0.0;
  double PhiMid = 0.0;
  double PhiRange = 0.0;
  double RMax = 0.0;
  double ThetaMax = 0.0;
  double ThetaSpan = 0.0;
  double Margin = 0.0;
  /// The linear rectification's near and far distances (Sec. 6.1).
  double Near = 0.0;
  double Far = 0.0;
  /// The parallel camera's world length of one column.
  double TexelLength = 0.0;
  /// Around a positional light: the slices' axis (E - P) / D, the angle at the light of the
  /// last column's end and of one column, and D.
  glm::dvec3 SliceAxis{ 0.0 };
  double BetaMax = 0.0;
  double BetaStep = 0.0;
  double LightDistance = 0.0;
  /// The view's smallest angle to the light's axis where the epipole disc may be on screen
  /// (EpipoleDiscOnScreen); infinite for the kinds that need no disc.
  double EpipoleAngle = std::numeric_limits<double>::infinity();
  /// The smallest angle between a view ray and the light's axis, either way (the adaptive
  /// quality's signal), where the kind has it (the reprojection, the linear rectification);
  /// infinite elsewhere.
  double AngleToLightAxis = std::numeric_limits<double>::infinity();
};

class Rectification
{
public:
  virtual ~Rectification() = default;

  virtual RectificationKind Kind() const = 0;

  /// False when the construction failed (degenerate configuration); nothing else is usable then.
  bool IsValid() const { return this->Valid; }

  const CameraFrustum& Camera() const { return this->View; }
  const glm::dvec3& LightDirection() const { return this->Light; }
  double DepthMargin() const { return this->Margin; }

  /// Rectified coordinates of world point x (Depth unclamped).
  virtual RectifiedCoordinates ToRectified(const glm::dvec3& x) const = 0;

  /**
   * Distances from the eye along unit view direction @p omega at the boundaries of the
   * @p columns texels of its row: columns + 1 values, the first 0 (every ray is integrated from
   * the eye, docs/physics.md): TexelDistanceOf its TexelDistanceForm at u = 0..columns.
   */
  std::vector<double> RayTexelBoundaries(const glm::dvec3& omega, int columns) const;

  /**
   * The same distances in closed form, as the shaders evaluate them: boundary u >= 1 of the
   * ray along @p omega lies at t(u) = (x + y u) / (z + w u), boundary 0 at the eye. Uniform
   * steps (reprojection) are (0, Delta, 1, 0); the linear rectification's harmonic ones are
   * projective in u (Sec. 6.1, docs/accuracy.md, Numerics).
   */
  virtual glm::dvec4 TexelDistanceForm(const glm::dvec3& omega, int columns) const = 0;

  /// t(u) of a TexelDistanceForm (0 for u <= 0).
  static double TexelDistance(const glm::dvec4& form, double u);
  /// t(u) of this rectification's TexelDistanceForm: TexelDistance, or the angular form of
  /// PositionalRectification.
  virtual double TexelDistanceOf(const glm::dvec4& form, double u) const { return TexelDistance(form, u); }

  /**
   * Unit direction of the reference ray of the slice at normalised row @p row: the bisectrix
   * of the slice's two limit view rays (Sec. 4.1), whose step is Delta_opt.
   */
  virtual glm::dvec3 ReferenceRay(double row) const = 0;

  /**
   * Where the reference ray of the slice at normalised row @p row starts, at texel distance 0:
   * the eye, or a parallel camera's point on its plane at column 0. With ReferenceRay and the
   * texel distances it gives each texel's light ray a point (a light pattern's lookup).
   */
  virtual glm::dvec3 RowOrigin(double /*row*/) const { return this->View.Eye; }

  /// Delta_opt of a row (Sec. 4.1): the reference ray's length of the first texel.
  double DeltaOpt(double row, int columns) const;

  /**
   * Sec. 5 (after Baran et al. 2010): the smallest number of slices for which every pixel
   * centre of a width x height image lies within half a pixel of a slice. With rows spaced
   * 1/N apart, a pixel is at most (1/(2N)) / |grad Row| pixels from the nearest slice, so
   * N = 1 / min |grad Row| over the image, which the screen border and a coarse interior grid
   * sample. Clamped to [1, maxSlices].
   */
  int SliceCount(int width, int height, int maxSlices = 8192) const;

  /**
   * World to clip space (x = column, y = row, z = depth) where the shadow map is rendered
   * rectified directly (the linear rectification, Sec. 6.1, and the parallel camera's affine
   * one); nullptr where a standard shadow map is resampled (the reprojection).
   */
  virtual const glm::dmat4* RenderMatrix() const { return nullptr; }

  /// Clamp of a blocker's depth into the map (Sec. 3.2; GL_DEPTH_CLAMP on the GPU).
  static double ClampBlockerDepth(double z);

  /// The composite's view of this rectification for a map of @p columns.
  virtual RectifiedRayForm RayForm(int columns) const = 0;

protected:
  /// The slices' part of a RayForm (reprojection, positional).
  static RectifiedRayForm SliceForm(
    const EpipolarFrame& frame, const ReprojectionBounds& bounds, double margin);
  /// The rendered map's part of a RayForm (linear, parallel).
  RectifiedRayForm RenderedForm() const;

  CameraFrustum View;
  glm::dvec3 Light{ 0.0, 0.0, -1.0 };
  double Margin = 0.1;
  bool Valid = false;
};

} // namespace pss

#endif
