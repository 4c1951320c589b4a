#include "ParallelRectification.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pss
{

ParallelRectification::ParallelRectification(
  const CameraFrustum& camera, const glm::dvec3& lightDirection, double margin)
{
  this->View = camera;
  this->Light = glm::normalize(lightDirection);
  this->Margin = margin;
  const glm::dvec3 w = camera.Forward, L = this->Light;
  const glm::dvec3 cross = glm::cross(w, L);
  if (!camera.Parallel || !(glm::length(cross) > std::sin(MinAngle)))
  {
    this->Valid = false;
    return;
  }
  const glm::dvec3 n = glm::normalize(cross);
  // Columns of the basis are n, w, L: its inverse gives the oblique coordinates (r, u, z).
  this->FromOblique = glm::dmat3(n, w, L);
  this->ToOblique = glm::inverse(this->FromOblique);

  const double inf = std::numeric_limits<double>::infinity();
  this->RMin = this->UMin = this->ZMin = inf;
  this->RMax = this->UMax = this->ZMax = -inf;
  // From the camera plane (where the rays start) to the far plane.
  for (const glm::dvec3& p : camera.CornerPoints(0.0, camera.Far))
  {
    const glm::dvec3 c = this->ToOblique * (p - camera.Eye);
    this->RMin = std::min(this->RMin, c.x);
    this->RMax = std::max(this->RMax, c.x);
    this->UMin = std::min(this->UMin, c.y);
    this->UMax = std::max(this->UMax, c.y);
    this->ZMin = std::min(this->ZMin, c.z);
    this->ZMax = std::max(this->ZMax, c.z);
  }
  if (!(this->RMax > this->RMin) || !(this->UMax > this->UMin) || !(this->ZMax > this->ZMin))
  {
    this->Valid = false;
    return;
  }
  // Clip = A (x - eye) + b: column, row and depth (with its margin) to [-1, 1].
  const double zScale = 1.0 - 2.0 * margin;
  glm::dmat4 toClip(1.0);
  const double scale[3] = { 2.0 / (this->UMax - this->UMin), 2.0 / (this->RMax - this->RMin),
    2.0 * zScale / (this->ZMax - this->ZMin) };
  const double offset[3] = { -1.0 - scale[0] * this->UMin, -1.0 - scale[1] * this->RMin,
    2.0 * margin - 1.0 - scale[2] * this->ZMin };
  const int from[3] = { 1, 0, 2 }; // clip x = u, clip y = r, clip z = z
  for (int i = 0; i < 3; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      toClip[c][i] = scale[i] * this->ToOblique[c][from[i]];
    }
    toClip[3][i] = offset[i] - glm::dot(glm::dvec3(toClip[0][i], toClip[1][i], toClip[2][i]), camera.Eye);
  }
  this->WorldToClip = toClip;
  this->Valid = true;
}

RectifiedCoordinates ParallelRectification::ToRectified(const glm::dvec3& x) const
{
  const glm::dvec4 c = this->WorldToClip * glm::dvec4(x, 1.0);
  return { 0.5 * (c.x + 1.0), 0.5 * (c.y + 1.0), 0.5 * (c.z + 1.0) };
}

glm::dvec4 ParallelRectification::TexelDistanceForm(const glm::dvec3&, int columns) const
{
  return { 0.0, this->ColumnLength() / columns, 1.0, 0.0 };
}

glm::dvec3 ParallelRectification::RowOrigin(double row) const
{
  const double r = this->RMin + row * (this->RMax - this->RMin);
  return this->View.Eye + this->FromOblique * glm::dvec3(r, this->UMin, 0.0);
}

glm::dvec3 ParallelRectification::ReferenceRay(double) const
{
  return this->View.Forward;
}

RectifiedRayForm ParallelRectification::RayForm(int columns) const
{
  RectifiedRayForm form = this->RenderedForm();
  form.TexelLength = this->ColumnLength() / columns;
  return form;
}

} // namespace pss
