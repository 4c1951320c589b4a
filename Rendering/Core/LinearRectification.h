#ifndef pss_LinearRectification_h
#define pss_LinearRectification_h
/**
 * @file LinearRectification.h
 * @brief The paper's linear rectification matrix for a directional light (Sec. 6.1, Fig. 6).
 *
 * Construction: the bisectrix b of the camera frustum projected along the light direction L;
 * a light frustum centred on the eye with up vector L and view direction b (its near and far
 * planes are parallel to L); its side planes (slices) and top planes (depth) fitted tightly
 * around the camera's near and far plane corners; then the axes swizzled so that rows are
 * slices, columns run along the view rays and depth is the view ray's angle to the light.
 *
 * With p = x - eye, s = L x b and w = p.b > 0 on the whole camera frustum:
 *   column: x_ndc = ((f + n) w - 2 f n) / ((f - n) w)    (perspective depth along b)
 *   row:    y_ndc = (2 p.s / w - (qmax + qmin)) / (qmax - qmin)  (q = p.s / w names the slice)
 *   depth:  z_ndc = 2 zmap - 1, zmap = Margin + (1 - 2 Margin) (h - hmin) / (hmax - hmin),
 *           h = p.L / w (constant along a view ray, smaller towards the light)
 * all over the homogeneous coordinate w. Every view ray from the eye keeps q and h, so it maps
 * to one row at constant depth; x_ndc grows with t, so it runs left to right.
 *
 * Columns are uniform in 1/w, i.e. in 1/t: positions along a ray form a harmonic sequence, not
 * the geometric one of the paper's constant growth factor d (docs/accuracy.md, Numerics). Texel
 * distances are therefore computed exactly from the inverse mapping (RayTexelBoundaries).
 * The stretch of each ray from the eye to the plane w = n is assigned to the first column.
 */

#include "Rectification.h"

#include <glm/glm.hpp>

namespace pss
{

class LinearRectification : public Rectification
{
public:
  RectificationKind Kind() const override { return RectificationKind::Linear; }
  /**
   * @p nearRatio: the light frustum's near plane is at least this fraction of its far plane
   * (0: the camera's near plane decides). A larger near plane spends fewer columns next to the
   * eye, where the harmonic columns crowd, and more far away (Sec. 6.1, "non-linearity"); the
   * stretch from the eye to it is the first column.
   * @p sceneBounds (xmin, xmax, ymin, ymax, zmin, zmax of everything that casts shadows, or
   * nullptr): the near plane moves out to the nearest w at which anything of the scene can
   * shadow the view (NearestShadowingDepth), since nothing closer can cast or receive a
   * shadow; this gives the far field the columns the empty near field does not need.
   */
  LinearRectification(const CameraFrustum& camera, const glm::dvec3& lightDirection,
    double margin = 0.1, double nearRatio = 0.0, const double* sceneBounds = nullptr);

  RectifiedCoordinates ToRectified(const glm::dvec3& x) const override;
  glm::dvec4 TexelDistanceForm(const glm::dvec3& omega, int columns) const override;
  RectifiedRayForm RayForm(int columns) const override;
  glm::dvec3 ReferenceRay(double row) const override;

  /**
   * World to clip space, column-major as glm and OpenGL: x_clip = column, y_clip = row,
   * z_clip = depth, w_clip = w. Replaces the light's view-projection when rendering the shadow
   * map, with GL_DEPTH_CLAMP on so that blockers outside the depth range still land (Sec. 6.1).
   */
  const glm::dmat4& Matrix() const { return this->WorldToClip; }
  const glm::dmat4* RenderMatrix() const override { return &this->WorldToClip; }

  /// The bisectrix b (unit, perpendicular to the light).
  const glm::dvec3& Bisectrix() const { return this->B; }
  /// Light-frustum near and far distances along the bisectrix.
  double NearDistance() const { return this->N; }
  double FarDistance() const { return this->F; }
  /**
   * Inverse of the column mapping: the light-frustum depth w at normalised column coordinate
   * @p column in [0, 1] for near and far distances @p n and @p f: w = 2 f n / ((f + n) - x (f - n))
   * with x = 2 column - 1. A view ray reaches it at t = w / (omega . b).
   */
  static double DepthAtColumn(double column, double n, double f);

  /**
   * The smallest w = (x - eye).b of any point x of the view frustum that the scene's box can
   * shadow: x in the frustum with x - lambda L in the box for some lambda >= 0 (the box swept
   * downstream along the light). A linear program in (x, lambda), solved by enumerating the
   * vertices of its 13 constraints. Returns -infinity when no such point exists.
   */
  static double NearestShadowingDepth(const CameraFrustum& camera, const glm::dvec3& light,
    const glm::dvec3& b, const double sceneBounds[6]);

  /// Smallest angle between a view ray and the light axis; the degeneracy measure.
  double MinAngleToLightAxis() const { return this->MinAngle; }

  /**
   * Sec. 6.1: the construction is impossible when a view ray is parallel to the light, and its
   * non-linearity grows as one approaches it. Degenerate when some view ray is within
   * @p minAngle radians of the light axis (either direction), or when construction failed.
   */
  bool IsDegenerate(double minAngle) const;

private:
  glm::dvec3 B{ 0.0 };
  glm::dvec3 S{ 0.0 };
  double N = 0.0, F = 0.0;
  double QMin = 0.0, QMax = 0.0, HMin = 0.0, HMax = 0.0;
  double MinAngle = 0.0;
  glm::dmat4 WorldToClip{ 1.0 };
};

} // namespace pss

#endif
