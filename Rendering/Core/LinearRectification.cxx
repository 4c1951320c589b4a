#include "LinearRectification.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pss
{

LinearRectification::LinearRectification(
  const CameraFrustum& camera, const glm::dvec3& lightDirection, double margin, double nearRatio)
{
  this->View = camera;
  this->Light = glm::normalize(lightDirection);
  this->Margin = std::clamp(margin, 0.0, 0.45);
  const glm::dvec3 L = this->Light;

  // Fig. 6, top right: the bisectrix of the frustum projected along the light.
  const EpipolarFrame frame = EpipolarFrame::Make(camera.Eye, L);
  const ReprojectionBounds bounds = ComputeReprojectionBounds(camera, frame);
  this->MinAngle = bounds.MinAngleToLightAxis();
  if (bounds.FullCircle())
  {
    this->Valid = false; // the light axis pierces the view cone: no frustum can hold it
    return;
  }
  const double phiMid = 0.5 * (bounds.PhiMin + bounds.PhiMax);
  this->B = frame.SliceDirection(phiMid);
  this->S = glm::cross(L, this->B);

  // Fig. 6, bottom left: side and top planes around the near and far plane corners. q and h
  // are ratios of linear functions, so their extremes over the cone lie on its corner rays.
  const auto dirs = camera.CornerDirections();
  const double inf = std::numeric_limits<double>::infinity();
  this->QMin = this->HMin = this->N = inf;
  this->QMax = this->HMax = this->F = -inf;
  bool positive = true;
  for (const auto& d : dirs)
  {
    const double w = glm::dot(d, this->B);
    positive = positive && w > 0.0;
    const double q = glm::dot(d, this->S) / w;
    const double h = glm::dot(d, L) / w;
    this->QMin = std::min(this->QMin, q);
    this->QMax = std::max(this->QMax, q);
    this->HMin = std::min(this->HMin, h);
    this->HMax = std::max(this->HMax, h);
    this->N = std::min(this->N, camera.Near * w);
    this->F = std::max(this->F, camera.Far * w);
  }
  this->N = std::max(this->N, std::clamp(nearRatio, 0.0, 0.9) * this->F);
  this->Valid = positive && std::isfinite(this->HMax - this->HMin) &&
    this->QMax > this->QMin && this->HMax > this->HMin && this->F > this->N && this->N > 0.0;
  if (!this->Valid)
  {
    return;
  }

  // The matrix on p = x - eye, then the translation. Rows of the 4x4 (x, y, z, w clip).
  const double n = this->N, f = this->F, m = this->Margin;
  const double qs = 2.0 / (this->QMax - this->QMin);
  const double qo = (this->QMax + this->QMin) / (this->QMax - this->QMin);
  const double hs = 2.0 * (1.0 - 2.0 * m) / (this->HMax - this->HMin);
  const glm::dvec4 rowX(((f + n) / (f - n)) * this->B, -2.0 * f * n / (f - n));
  const glm::dvec4 rowY(qs * this->S - qo * this->B, 0.0);
  const glm::dvec4 rowZ(hs * L + ((2.0 * m - 1.0) - hs * this->HMin) * this->B, 0.0);
  const glm::dvec4 rowW(this->B, 0.0);
  const glm::dmat4 onP = glm::transpose(glm::dmat4(rowX, rowY, rowZ, rowW));
  glm::dmat4 translate(1.0);
  translate[3] = glm::dvec4(-camera.Eye, 1.0);
  this->WorldToClip = onP * translate;
}

double LinearRectification::DepthAtColumn(double column, double n, double f)
{
  const double x = 2.0 * column - 1.0;
  return 2.0 * f * n / ((f + n) - x * (f - n));
}

bool LinearRectification::IsDegenerate(double minAngle) const
{
  return !this->Valid || this->MinAngle < minAngle;
}

RectifiedCoordinates LinearRectification::ToRectified(const glm::dvec3& x) const
{
  const glm::dvec4 c = this->WorldToClip * glm::dvec4(x, 1.0);
  RectifiedCoordinates r;
  r.Column = 0.5 * (c.x / c.w + 1.0);
  r.Row = 0.5 * (c.y / c.w + 1.0);
  r.Depth = 0.5 * (c.z / c.w + 1.0);
  return r;
}

glm::dvec4 LinearRectification::TexelDistanceForm(const glm::dvec3& omega, int columns) const
{
  // t = DepthAtColumn(u / columns) / (omega . b) = (f n / wb) / (f - (f - n) u / columns).
  const double n = this->N, f = this->F;
  const double wb = glm::dot(omega, this->B);
  if (!(wb > 0.0))
  {
    return { 1e30, 0.0, 1.0, 0.0 }; // a ray that never crosses the light frustum
  }
  return { f * n / wb, 0.0, f, -(f - n) / columns };
}

std::vector<double> LinearRectification::RayTexelBoundaries(
  const glm::dvec3& omega, int columns) const
{
  // Boundary 0 is the eye: the stretch from it to w = n belongs to the first column.
  const glm::dvec4 form = this->TexelDistanceForm(omega, columns);
  std::vector<double> t(static_cast<size_t>(columns) + 1);
  for (int i = 0; i <= columns; ++i)
  {
    t[i] = TexelDistance(form, i);
  }
  return t;
}

glm::dvec3 LinearRectification::ReferenceRay(double row) const
{
  const double q = this->QMin + row * (this->QMax - this->QMin);
  const glm::dvec3 u = glm::normalize(this->B + q * this->S);
  double lo, hi;
  SliceLimitAngles(this->View, this->Light, u, lo, hi);
  return SliceRayDirection(this->Light, u, 0.5 * (lo + hi));
}

} // namespace pss
