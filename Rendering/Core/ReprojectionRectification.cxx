#include "ReprojectionRectification.h"

#include <algorithm>
#include <cmath>

namespace pss
{

ReprojectionRectification::ReprojectionRectification(
  const CameraFrustum& camera, const glm::dvec3& lightDirection, double margin)
{
  this->View = camera;
  this->Light = glm::normalize(lightDirection);
  this->Margin = std::clamp(margin, 0.0, 0.45);
  this->EpiFrame = EpipolarFrame::Make(camera.Eye, this->Light);
  this->Extent = ComputeReprojectionBounds(camera, this->EpiFrame);
  this->Valid = std::isfinite(this->Extent.RMax) && this->Extent.RMax > 0.0 &&
    this->Extent.ThetaMax > this->Extent.ThetaMin && this->Extent.PhiMax > this->Extent.PhiMin;
}

double ReprojectionRectification::PhiOfRow(double row) const
{
  return this->Extent.PhiMin + row * (this->Extent.PhiMax - this->Extent.PhiMin);
}

double ReprojectionRectification::DepthOfTheta(double theta) const
{
  const double span = this->Extent.ThetaMax - this->Extent.ThetaMin;
  return this->Margin + (1.0 - 2.0 * this->Margin) * (this->Extent.ThetaMax - theta) / span;
}

double ReprojectionRectification::ThetaOfDepth(double depth) const
{
  const double span = this->Extent.ThetaMax - this->Extent.ThetaMin;
  return this->Extent.ThetaMax - (depth - this->Margin) / (1.0 - 2.0 * this->Margin) * span;
}

RectifiedCoordinates ReprojectionRectification::ToRectified(const glm::dvec3& x) const
{
  const EpipolarPoint p = this->EpiFrame.ToEpipolar(x);
  const double range = this->Extent.PhiMax - this->Extent.PhiMin;
  const double mid = 0.5 * (this->Extent.PhiMin + this->Extent.PhiMax);
  RectifiedCoordinates c;
  c.Column = p.R / this->Extent.RMax;
  c.Row = (WrapAngle(p.Phi - mid) + 0.5 * range) / range;
  c.Depth = this->DepthOfTheta(p.Theta);
  return c;
}

glm::dvec4 ReprojectionRectification::TexelDistanceForm(const glm::dvec3& omega, int columns) const
{
  // r = t sin(theta): uniform columns in r are uniform steps Delta_r / sin(theta) along the ray.
  const double sinTheta = std::sin(AngleToLight(omega, this->Light));
  const double deltaR = this->Extent.RMax / columns;
  // A ray along the axis never leaves column 0: its texels are (nearly) infinitely long.
  return { 0.0, sinTheta > 0.0 ? std::min(deltaR / sinTheta, 1e30) : 1e30, 1.0, 0.0 };
}

glm::dvec3 ReprojectionRectification::ReferenceRay(double row) const
{
  const glm::dvec3 u = this->EpiFrame.SliceDirection(this->PhiOfRow(row));
  double lo = this->Extent.ThetaMin, hi = this->Extent.ThetaMax;
  if (!SliceLimitAngles(this->View, this->Light, u, lo, hi))
  {
    // A row centre just outside the cone (rounding at the border): the middle angle.
    lo = this->Extent.ThetaMin;
    hi = this->Extent.ThetaMax;
  }
  return SliceRayDirection(this->Light, u, 0.5 * (lo + hi));
}

RectifiedRayForm ReprojectionRectification::RayForm(int) const
{
  RectifiedRayForm form = SliceForm(this->EpiFrame, this->Extent, this->Margin);
  form.EpipoleAngle = this->Extent.MinAngleToLightAxis();
  form.AngleToLightAxis = form.EpipoleAngle;
  return form;
}

} // namespace pss
