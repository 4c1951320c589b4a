#ifndef pss_ReprojectionRectification_h
#define pss_ReprojectionRectification_h
/**
 * @file ReprojectionRectification.h
 * @brief The standard rectification (Sec. 3.2 and 6.1, Baran et al. 2010): a standard shadow map
 * resampled into epipolar coordinates.
 *
 * Row = slice angle phi over [PhiMin, PhiMax]; Column = r / RMax (uniform in the distance from
 * the light axis through the eye, so a view ray at angle theta steps by Delta_r / sin(theta));
 * Depth = Margin + (1 - 2 Margin) (ThetaMax - theta) / (ThetaMax - ThetaMin).
 * It works for every configuration, the light in view included (then rows cover the full
 * circle), and degrades only near the epipole and anti-epipole.
 */

#include "Rectification.h"

namespace pss
{

class ReprojectionRectification : public Rectification
{
public:
  RectificationKind Kind() const override { return RectificationKind::Reprojection; }
  /// @p lightDirection: the direction the light travels. @p margin in [0, 0.45].
  ReprojectionRectification(
    const CameraFrustum& camera, const glm::dvec3& lightDirection, double margin = 0.1);

  RectifiedCoordinates ToRectified(const glm::dvec3& x) const override;
  glm::dvec4 TexelDistanceForm(const glm::dvec3& omega, int columns) const override;
  RectifiedRayForm RayForm(int columns) const override;
  glm::dvec3 ReferenceRay(double row) const override;

  const EpipolarFrame& Frame() const { return this->EpiFrame; }
  const ReprojectionBounds& Bounds() const { return this->Extent; }
  /// Slice angle of normalised row coordinate @p row.
  double PhiOfRow(double row) const;
  /// Rectified depth of a view ray at angle theta to the light.
  double DepthOfTheta(double theta) const;
  /// Inverse of DepthOfTheta.
  double ThetaOfDepth(double depth) const;

private:
  EpipolarFrame EpiFrame;
  ReprojectionBounds Extent;
};

} // namespace pss

#endif
