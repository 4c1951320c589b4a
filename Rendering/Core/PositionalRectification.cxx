#include "PositionalRectification.h"

#include <algorithm>
#include <cmath>

namespace pss
{
namespace
{
glm::dvec3 AxisOf(const CameraFrustum& camera, const glm::dvec3& lightPosition)
{
  const glm::dvec3 d = camera.Eye - lightPosition;
  const double length = glm::length(d);
  return length > 0.0 ? d / length : glm::dvec3(0.0, 0.0, -1.0);
}
}

PositionalRectification::PositionalRectification(
  const CameraFrustum& camera, const glm::dvec3& lightPosition, double margin)
  : Slices(camera, AxisOf(camera, lightPosition), margin)
  , Position(lightPosition)
  , Distance(glm::length(camera.Eye - lightPosition))
{
  this->View = camera;
  this->Light = AxisOf(camera, lightPosition);
  this->Margin = this->Slices.DepthMargin();
  // Columns cover the light-ray angles the view reaches up to the far plane: beta grows along
  // every view ray, so its largest value lies on the far plane, sampled on a grid with its
  // border (a light far away reaches only small angles; covering [0, ThetaMax] would leave
  // nearly every column unused). 2% more for the samples between.
  double beta = 0.0;
  const int n = 32;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const glm::dvec3 d = camera.PixelDirection(double(i), double(j), n, n);
      const double t = camera.Far / std::max(glm::dot(d, camera.Forward), 1e-6);
      const glm::dvec3 q = camera.PixelOrigin(double(i), double(j), n, n) + t * d - lightPosition;
      const double length = glm::length(q);
      if (length > 0.0)
      {
        beta = std::max(beta, std::acos(std::clamp(glm::dot(q / length, this->Light), -1.0, 1.0)));
      }
    }
  }
  this->ColumnRange = std::min(1.02 * beta, 3.14159265358979323846);
  this->Valid = this->Slices.IsValid() && this->Distance > 0.0 && std::isfinite(this->Distance) &&
    this->ColumnRange > 0.0;
}

RectifiedCoordinates PositionalRectification::ToRectified(const glm::dvec3& x) const
{
  RectifiedCoordinates c = this->Slices.ToRectified(x);
  const glm::dvec3 q = x - this->Position;
  const double length = glm::length(q);
  const double beta = length > 0.0 ? std::acos(std::clamp(glm::dot(q / length, this->Light), -1.0, 1.0)) : 0.0;
  c.Column = beta / this->BetaMax();
  return c;
}

double PositionalRectification::AngularTexelDistance(const glm::dvec4& form, double u)
{
  if (u <= 0.0)
  {
    return 0.0;
  }
  const double beta = u * form.y;
  const double gap = std::sin(form.z - beta);
  return beta < form.z && gap > 0.0 ? std::min(form.x * std::sin(beta) / gap, 1e30) : 1e30;
}

double PositionalRectification::TexelDistanceOf(const glm::dvec4& form, double u) const
{
  return AngularTexelDistance(form, u);
}

glm::dvec4 PositionalRectification::TexelDistanceForm(const glm::dvec3& omega, int columns) const
{
  return { this->Distance, this->BetaMax() / columns, AngleToLight(omega, this->Light), 0.0 };
}

glm::dvec3 PositionalRectification::ReferenceRay(double row) const
{
  return this->Slices.ReferenceRay(row);
}

RectifiedRayForm PositionalRectification::RayForm(int columns) const
{
  RectifiedRayForm form = SliceForm(this->Frame(), this->Bounds(), this->Margin);
  form.SliceAxis = this->Light;
  form.BetaMax = this->ColumnRange;
  form.BetaStep = this->ColumnRange / columns;
  form.LightDistance = this->Distance;
  return form;
}

} // namespace pss
