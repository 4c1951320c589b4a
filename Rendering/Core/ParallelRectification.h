#ifndef pss_ParallelRectification_h
#define pss_ParallelRectification_h
/**
 * @file ParallelRectification.h
 * @brief The rectification of a parallel-projection camera and a directional light.
 *
 * Every view ray runs along the camera's Forward w from its own point on the camera plane, so
 * the epipolar slices (planes holding a view ray and the light direction L) are parallel
 * planes with normal n = w x L / |w x L|. Write a point as
 *   x - eye = r n + u w + z L        (oblique coordinates in the slice plane)
 * Then r names the slice (row), z is constant along every view ray (depth: a view ray is
 * z = const, a light ray is r, u = const) and u runs along the rays (column). The map from x
 * to (u, r, z) is affine, so the shadow map is rendered rectified directly through it (as the
 * linear rectification of Sec. 6.1, without its perspective divide: the columns are uniform,
 * Delta is the same on every ray and Delta_opt is exact).
 *
 * What changes against the perspective case: a ray does not start at column 0 but at the
 * column of its point on the camera plane, which varies across a row. The composite reads
 * the normalised prefix sums at the ray's start as well as at its hit and takes their
 * transmittance-weighted difference (ScatteringOracle EvaluateRay with a StartColumn).
 *
 * Degenerate where a view ray is parallel to the light (w x L = 0): every ray is then one
 * light ray and the slices are undefined; IsValid() is false within MinAngle of it.
 */

#include "Rectification.h"

namespace pss
{

class ParallelRectification : public Rectification
{
public:
  RectificationKind Kind() const override { return RectificationKind::Parallel; }
  /// Smallest angle between the view direction and the light axis (either way) it accepts.
  static constexpr double MinAngle = 1.0 * 3.14159265358979323846 / 180.0;

  ParallelRectification(const CameraFrustum& camera, const glm::dvec3& lightDirection,
    double margin = 0.1);

  RectifiedCoordinates ToRectified(const glm::dvec3& x) const override;
  /// Boundaries from the row's column 0 (t = Delta u): a ray subtracts its start's distance.
  /// (0, Delta, 1, 0): uniform steps from column 0.
  glm::dvec4 TexelDistanceForm(const glm::dvec3& omega, int columns) const override;
  RectifiedRayForm RayForm(int columns) const override;
  /// Forward: every ray of every slice.
  glm::dvec3 ReferenceRay(double row) const override;
  /// The row's point at column 0: eye + r n + UMin w.
  glm::dvec3 RowOrigin(double row) const override;
  const glm::dmat4* RenderMatrix() const override { return &this->WorldToClip; }

  /// World length of the whole column range along a ray (Delta = ColumnLength / columns).
  double ColumnLength() const { return this->UMax - this->UMin; }

private:
  glm::dmat3 ToOblique{ 1.0 }; ///< x - eye -> (r, u, z)
  glm::dmat3 FromOblique{ 1.0 }; ///< its inverse: columns n, w, L
  double RMin = 0.0, RMax = 0.0, UMin = 0.0, UMax = 0.0, ZMin = 0.0, ZMax = 0.0;
  glm::dmat4 WorldToClip{ 1.0 };
};

} // namespace pss

#endif
