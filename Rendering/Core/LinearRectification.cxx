#include "LinearRectification.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace pss
{

LinearRectification::LinearRectification(const CameraFrustum& camera,
  const glm::dvec3& lightDirection, double margin, double nearRatio, const double* sceneBounds)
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
  if (sceneBounds && positive)
  {
    // Nothing nearer than this can cast or receive a shadow; keep a small distance to it.
    const double nearest = NearestShadowingDepth(camera, L, this->B, sceneBounds);
    if (std::isfinite(nearest))
    {
      this->N = std::max(this->N, std::min(0.99 * nearest, 0.5 * this->F));
    }
  }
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

double LinearRectification::NearestShadowingDepth(const CameraFrustum& camera,
  const glm::dvec3& light, const glm::dvec3& b, const double sceneBounds[6])
{
  // Constraints a . (x, lambda) >= c on z = (x - eye, lambda).
  std::vector<std::pair<glm::dvec4, double>> constraints;
  const auto dirs = camera.CornerDirections();
  constraints.push_back({ glm::dvec4(camera.Forward, 0.0), camera.Near });
  constraints.push_back({ glm::dvec4(-camera.Forward, 0.0), -camera.Far });
  // The cone's own centre, not Forward: an off-axis frustum (a tile) need not contain Forward.
  const glm::dvec3 centre = dirs[0] + dirs[1] + dirs[2] + dirs[3];
  for (int i = 0; i < 4; ++i)
  {
    glm::dvec3 n = glm::cross(dirs[i], dirs[(i + 1) % 4]);
    if (glm::dot(n, centre) < 0.0)
    {
      n = -n; // inward
    }
    constraints.push_back({ glm::dvec4(n, 0.0), 0.0 });
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    // bmin <= eye + p - lambda L <= bmax on this axis.
    glm::dvec4 row(0.0);
    row[axis] = 1.0;
    row.w = -light[axis];
    constraints.push_back({ row, sceneBounds[2 * axis] - camera.Eye[axis] });
    constraints.push_back({ -row, camera.Eye[axis] - sceneBounds[2 * axis + 1] });
  }
  constraints.push_back({ glm::dvec4(0.0, 0.0, 0.0, 1.0), 0.0 }); // lambda >= 0

  const double scale = std::max(1.0, camera.Far);
  double best = std::numeric_limits<double>::infinity();
  const size_t m = constraints.size();
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i + 1; j < m; ++j)
      for (size_t k = j + 1; k < m; ++k)
        for (size_t l = k + 1; l < m; ++l)
        {
          // The vertex where four constraints hold with equality.
          const glm::dmat4 a = glm::transpose(glm::dmat4(constraints[i].first,
            constraints[j].first, constraints[k].first, constraints[l].first));
          if (std::abs(glm::determinant(a)) < 1e-12)
          {
            continue;
          }
          const glm::dvec4 z = glm::inverse(a) *
            glm::dvec4(constraints[i].second, constraints[j].second, constraints[k].second,
              constraints[l].second);
          bool feasible = true;
          for (const auto& con : constraints)
          {
            feasible = feasible && glm::dot(con.first, z) >= con.second - 1e-9 * scale;
          }
          if (feasible)
          {
            best = std::min(best, glm::dot(glm::dvec3(z), b));
          }
        }
  return std::isfinite(best) ? best : -std::numeric_limits<double>::infinity();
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

glm::dvec3 LinearRectification::ReferenceRay(double row) const
{
  const double q = this->QMin + row * (this->QMax - this->QMin);
  const glm::dvec3 u = glm::normalize(this->B + q * this->S);
  double lo, hi;
  SliceLimitAngles(this->View, this->Light, u, lo, hi);
  return SliceRayDirection(this->Light, u, 0.5 * (lo + hi));
}

RectifiedRayForm LinearRectification::RayForm(int) const
{
  RectifiedRayForm form = this->RenderedForm();
  form.Near = this->N;
  form.Far = this->F;
  form.AngleToLightAxis = this->MinAngle;
  return form;
}

} // namespace pss
