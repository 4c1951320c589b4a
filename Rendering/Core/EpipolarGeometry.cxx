#include "EpipolarGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pss
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// Any unit vector perpendicular to unit vector n.
glm::dvec3 AnyPerpendicular(const glm::dvec3& n)
{
  const glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(n, a));
}
}

CameraFrustum CameraFrustum::LookAt(const glm::dvec3& eye, const glm::dvec3& focalPoint,
  const glm::dvec3& viewUp, double viewAngle, double aspect, double nearDistance,
  double farDistance)
{
  CameraFrustum c;
  c.Eye = eye;
  c.Forward = glm::normalize(focalPoint - eye);
  glm::dvec3 up = viewUp - glm::dot(viewUp, c.Forward) * c.Forward;
  c.Up = glm::length(up) > 1e-12 * glm::length(viewUp) ? glm::normalize(up) : AnyPerpendicular(c.Forward);
  c.ViewAngle = viewAngle;
  c.Aspect = aspect;
  c.Near = nearDistance;
  c.Far = farDistance;
  return c;
}

glm::dvec3 CameraFrustum::Right() const
{
  return glm::cross(this->Forward, this->Up);
}

std::array<glm::dvec3, 4> CameraFrustum::CornerDirections() const
{
  const double ty = std::tan(0.5 * this->ViewAngle * Pi / 180.0);
  const double tx = ty * this->Aspect;
  const glm::dvec3 r = this->Right();
  const double x0 = (this->WindowCenter.x - 1.0) * tx, x1 = (this->WindowCenter.x + 1.0) * tx;
  const double y0 = (this->WindowCenter.y - 1.0) * ty, y1 = (this->WindowCenter.y + 1.0) * ty;
  return { this->Forward + x0 * r + y0 * this->Up, this->Forward + x1 * r + y0 * this->Up,
    this->Forward + x1 * r + y1 * this->Up, this->Forward + x0 * r + y1 * this->Up };
}

glm::dvec3 CameraFrustum::PixelDirection(double x, double y, int w, int h) const
{
  if (this->Parallel)
  {
    return this->Forward;
  }
  const double ty = std::tan(0.5 * this->ViewAngle * Pi / 180.0);
  const double tx = ty * this->Aspect;
  const double ndcX = 2.0 * x / w - 1.0 + this->WindowCenter.x;
  const double ndcY = 2.0 * y / h - 1.0 + this->WindowCenter.y;
  return glm::normalize(this->Forward + ndcX * tx * this->Right() + ndcY * ty * this->Up);
}

glm::dvec3 CameraFrustum::PixelOrigin(double x, double y, int w, int h) const
{
  if (!this->Parallel)
  {
    return this->Eye;
  }
  const double sy = this->ParallelScale, sx = sy * this->Aspect;
  const double ndcX = 2.0 * x / w - 1.0 + this->WindowCenter.x;
  const double ndcY = 2.0 * y / h - 1.0 + this->WindowCenter.y;
  return this->Eye + ndcX * sx * this->Right() + ndcY * sy * this->Up;
}

std::array<glm::dvec3, 8> CameraFrustum::CornerPoints(double nearDistance, double farDistance) const
{
  std::array<glm::dvec3, 8> points;
  if (this->Parallel)
  {
    const double sy = this->ParallelScale, sx = sy * this->Aspect;
    const glm::dvec3 r = this->Right();
    const double x[2] = { (this->WindowCenter.x - 1.0) * sx, (this->WindowCenter.x + 1.0) * sx };
    const double y[2] = { (this->WindowCenter.y - 1.0) * sy, (this->WindowCenter.y + 1.0) * sy };
    const int order[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (int i = 0; i < 4; ++i)
    {
      const glm::dvec3 c = this->Eye + x[order[i][0]] * r + y[order[i][1]] * this->Up;
      points[i] = c + nearDistance * this->Forward;
      points[4 + i] = c + farDistance * this->Forward;
    }
    return points;
  }
  const auto dirs = this->CornerDirections();
  for (int i = 0; i < 4; ++i)
  {
    points[i] = this->Eye + nearDistance * dirs[i];
    points[4 + i] = this->Eye + farDistance * dirs[i];
  }
  return points;
}

double CameraFrustum::LongestRay() const
{
  if (this->Parallel)
  {
    return this->Far;
  }
  double longest = 0.0;
  for (const glm::dvec3& d : this->CornerDirections())
  {
    longest = std::max(longest, this->Far * glm::length(d));
  }
  return longest;
}

bool CameraFrustum::ConeContains(const glm::dvec3& d) const
{
  const double f = glm::dot(d, this->Forward);
  if (!(f > 0.0))
  {
    return false;
  }
  const double ty = std::tan(0.5 * this->ViewAngle * Pi / 180.0);
  const double tx = ty * this->Aspect;
  const double x = glm::dot(d, this->Right()) / f - this->WindowCenter.x * tx;
  const double y = glm::dot(d, this->Up) / f - this->WindowCenter.y * ty;
  return std::abs(x) <= tx && std::abs(y) <= ty;
}

EpipolarFrame EpipolarFrame::Make(const glm::dvec3& eye, const glm::dvec3& lightDirection)
{
  EpipolarFrame f;
  f.Origin = eye;
  f.Light = glm::normalize(lightDirection);
  f.E1 = AnyPerpendicular(f.Light);
  f.E2 = glm::cross(f.Light, f.E1);
  return f;
}

EpipolarPoint EpipolarFrame::ToEpipolar(const glm::dvec3& x) const
{
  const glm::dvec3 d = x - this->Origin;
  EpipolarPoint p;
  p.V = glm::dot(d, this->Light);
  const double a = glm::dot(d, this->E1);
  const double b = glm::dot(d, this->E2);
  p.R = std::hypot(a, b);
  p.Phi = std::atan2(b, a);
  p.Theta = std::atan2(p.R, p.V);
  return p;
}

glm::dvec3 EpipolarFrame::FromEpipolar(double phi, double r, double v) const
{
  return this->Origin + r * this->SliceDirection(phi) + v * this->Light;
}

glm::dvec3 EpipolarFrame::SliceDirection(double phi) const
{
  return std::cos(phi) * this->E1 + std::sin(phi) * this->E2;
}

double AngleToLight(const glm::dvec3& d, const glm::dvec3& light)
{
  // atan2 of |cross| and dot keeps full precision near 0 and pi, unlike acos.
  return std::atan2(glm::length(glm::cross(d, light)), glm::dot(d, light));
}

double WrapAngle(double a)
{
  a = std::remainder(a, 2.0 * Pi);
  return a <= -Pi ? a + 2.0 * Pi : a;
}

double ReprojectionBounds::MinAngleToLightAxis() const
{
  return std::min(this->ThetaMin, Pi - this->ThetaMax);
}

ReprojectionBounds ComputeReprojectionBounds(
  const CameraFrustum& camera, const EpipolarFrame& frame)
{
  ReprojectionBounds b;
  const glm::dvec3 L = frame.Light;
  const auto dirs = camera.CornerDirections();
  b.LightAlongView = camera.ConeContains(L);
  b.LightAgainstView = camera.ConeContains(-L);

  // r: a convex function, largest at a far-plane corner (the eye itself has r = 0).
  b.RMax = 0.0;
  for (const auto& d : dirs)
  {
    b.RMax = std::max(b.RMax, frame.ToEpipolar(camera.Eye + camera.Far * d).R);
  }

  // phi: the cone's projection along L is a wedge of angle < pi unless the axis pierces it.
  if (b.FullCircle())
  {
    b.PhiMin = -Pi;
    b.PhiMax = Pi;
  }
  else
  {
    glm::dvec3 mid(0.0);
    for (const auto& d : dirs)
    {
      const glm::dvec3 p = d - glm::dot(d, L) * L;
      mid += p / glm::length(p);
    }
    const double phiMid = std::atan2(glm::dot(mid, frame.E2), glm::dot(mid, frame.E1));
    double lo = std::numeric_limits<double>::max();
    double hi = -lo;
    for (const auto& d : dirs)
    {
      const double phi = std::atan2(glm::dot(d, frame.E2), glm::dot(d, frame.E1));
      const double rel = WrapAngle(phi - phiMid);
      lo = std::min(lo, rel);
      hi = std::max(hi, rel);
    }
    b.PhiMin = phiMid + lo;
    b.PhiMax = phiMid + hi;
  }

  // theta: extremes at corners, or inside a face where the face's plane comes closest to +-L,
  // or at 0 / pi when the axis is inside the cone.
  double lo = Pi;
  double hi = 0.0;
  for (const auto& d : dirs)
  {
    const double t = AngleToLight(d, L);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  for (int i = 0; i < 4; ++i)
  {
    const glm::dvec3 a = dirs[i];
    const glm::dvec3 c = dirs[(i + 1) % 4];
    const glm::dvec3 n = glm::normalize(glm::cross(a, c));
    for (double sign : { 1.0, -1.0 })
    {
      // Closest direction in the face's plane to sign*L; inside the face if it is a positive
      // combination of the face's two edges.
      const glm::dvec3 target = sign * L;
      const glm::dvec3 p = target - glm::dot(target, n) * n;
      if (glm::dot(glm::cross(a, p), n) >= 0.0 && glm::dot(glm::cross(p, c), n) >= 0.0 &&
        glm::length(p) > 0.0)
      {
        const double t = AngleToLight(p, L);
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
    }
  }
  b.ThetaMin = b.LightAlongView ? 0.0 : lo;
  b.ThetaMax = b.LightAgainstView ? Pi : hi;
  return b;
}

bool SliceLimitAngles(const CameraFrustum& camera, const glm::dvec3& light,
  const glm::dvec3& sliceDirection, double& thetaLow, double& thetaHigh)
{
  const auto dirs = camera.CornerDirections();
  const glm::dvec3 n = glm::cross(light, sliceDirection); // normal of the slice's plane
  thetaLow = Pi;
  thetaHigh = 0.0;
  bool found = false;
  auto consider = [&](const glm::dvec3& w) {
    // Only the half-plane on the slice's side of the axis (r >= 0).
    const double u = glm::dot(w, sliceDirection);
    if (u < -1e-12 * glm::length(w))
    {
      return;
    }
    const double t = std::atan2(std::max(u, 0.0), glm::dot(w, light));
    thetaLow = std::min(thetaLow, t);
    thetaHigh = std::max(thetaHigh, t);
    found = true;
  };
  for (int i = 0; i < 4; ++i)
  {
    const glm::dvec3 a = dirs[i];
    const glm::dvec3 c = dirs[(i + 1) % 4];
    const double na = glm::dot(n, a);
    const double nc = glm::dot(n, c);
    if (na == nc)
    {
      if (na == 0.0)
      {
        consider(a);
        consider(c);
      }
      continue;
    }
    const double s = na / (na - nc);
    if (s >= 0.0 && s <= 1.0)
    {
      consider((1.0 - s) * a + s * c);
    }
  }
  if (camera.ConeContains(light))
  {
    thetaLow = 0.0;
    found = true;
  }
  if (camera.ConeContains(-light))
  {
    thetaHigh = Pi;
    found = true;
  }
  if (!found)
  {
    thetaLow = thetaHigh = 0.5 * Pi;
  }
  return found;
}

glm::dvec3 SliceRayDirection(const glm::dvec3& light, const glm::dvec3& sliceDirection, double theta)
{
  return std::cos(theta) * light + std::sin(theta) * sliceDirection;
}

} // namespace pss
