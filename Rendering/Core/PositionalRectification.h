#ifndef pss_PositionalRectification_h
#define pss_PositionalRectification_h
/**
 * @file PositionalRectification.h
 * @brief The rectification around a positional light (Sec. 6.2, after Baran et al. 2010): the
 * reprojection of a spot's or point light's shadow maps into epipolar coordinates.
 *
 * The epipolar slices are the half-planes through the eye E and the light P; their axis is
 * L = (E - P) / D, D = |E - P|, the way the light travels when it reaches the eye, so that the
 * slices, the rows and a view ray's angle theta to L are those of a directional light along L
 * (ReprojectionRectification). What changes is the light rays: in a slice they fan out from P
 * instead of running parallel. A light ray is identified by its angle beta to L at P
 * (0 towards the eye): Column = beta / BetaMax, BetaMax the largest angle of a point of the view
 * up to the far plane. Along a view ray at angle theta, beta grows
 * from 0 at the eye towards theta at infinity, at distance
 *
 *   t(beta) = D sin(beta) / sin(theta - beta)   (the law of sines in the triangle E, P, x),
 *
 * so columns run along every view ray from the eye outwards, as the prefilter needs. Along a
 * light ray, the angle theta at which the eye sees its points falls from pi at P as they move
 * away from it, as along a directional light's rays: Depth = DepthOfTheta(theta) with 0
 * towards the light, a point lit where its depth is below its light ray's first blocker's.
 * TexelDistanceForm is angular, (D, Delta beta, theta, 0) for t(u) = D sin(u Delta beta) /
 * sin(theta - u Delta beta) (TexelDistanceOf; the shaders select it by a uniform).
 */

#include "ReprojectionRectification.h"

namespace pss
{

class PositionalRectification : public Rectification
{
public:
  RectificationKind Kind() const override { return RectificationKind::Positional; }
  /// @p lightPosition: where the light is (world). @p margin in [0, 0.45].
  PositionalRectification(const CameraFrustum& camera, const glm::dvec3& lightPosition, double margin = 0.1);

  RectifiedCoordinates ToRectified(const glm::dvec3& x) const override;
  glm::dvec4 TexelDistanceForm(const glm::dvec3& omega, int columns) const override;
  RectifiedRayForm RayForm(int columns) const override;
  double TexelDistanceOf(const glm::dvec4& form, double u) const override;
  glm::dvec3 ReferenceRay(double row) const override;

  /// The angular form's t(u) (0 for u <= 0; 1e30 where the ray never reaches column u).
  static double AngularTexelDistance(const glm::dvec4& form, double u);

  const EpipolarFrame& Frame() const { return this->Slices.Frame(); }
  const ReprojectionBounds& Bounds() const { return this->Slices.Bounds(); }
  const glm::dvec3& LightPosition() const { return this->Position; }
  /// D = |E - P|.
  double LightDistance() const { return this->Distance; }
  /// beta of normalised column 1: the largest angle the view reaches up to the far plane.
  double BetaMax() const { return this->ColumnRange; }
  double DepthOfTheta(double theta) const { return this->Slices.DepthOfTheta(theta); }
  double ThetaOfDepth(double depth) const { return this->Slices.ThetaOfDepth(depth); }

private:
  /// The slices, rows and depths of a directional light along L.
  ReprojectionRectification Slices;
  glm::dvec3 Position{ 0.0 };
  double Distance = 0.0;
  double ColumnRange = 0.0;
};

} // namespace pss

#endif
