#include "LightShadowProjection.h"

#include <algorithm>
#include <array>
#include <limits>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace pss
{
namespace
{
struct Extent3
{
  glm::dvec3 Min{ std::numeric_limits<double>::max() };
  glm::dvec3 Max{ -std::numeric_limits<double>::max() };
  void Add(const glm::dvec3& p)
  {
    this->Min = glm::min(this->Min, p);
    this->Max = glm::max(this->Max, p);
  }
};

/// Coordinates (E1, E2, L) of x relative to the eye.
glm::dvec3 InFrame(const EpipolarFrame& f, const glm::dvec3& x)
{
  const glm::dvec3 p = x - f.Origin;
  return { glm::dot(p, f.E1), glm::dot(p, f.E2), glm::dot(p, f.Light) };
}
}

DirectionalShadowProjection MakeDirectionalShadowProjection(const CameraFrustum& camera,
  const glm::dvec3& lightDirection, const double* sceneBounds, double pad)
{
  DirectionalShadowProjection s;
  s.Frame = EpipolarFrame::Make(camera.Eye, glm::normalize(lightDirection));

  Extent3 frustum;
  // Every view ray from its origin (the eye, or a parallel camera's plane) to the far plane.
  for (const glm::dvec3& p : camera.CornerPoints(0.0, camera.Far))
  {
    frustum.Add(InFrame(s.Frame, p));
  }
  Extent3 box = frustum;
  double vUpstream = frustum.Min.z;
  if (sceneBounds)
  {
    Extent3 scene;
    for (int i = 0; i < 8; ++i)
    {
      scene.Add(InFrame(s.Frame,
        { sceneBounds[(i & 1) ? 1 : 0], sceneBounds[(i & 2) ? 3 : 2], sceneBounds[(i & 4) ? 5 : 4] }));
    }
    box.Min = glm::max(frustum.Min, scene.Min);
    box.Max = glm::min(frustum.Max, scene.Max);
    s.HasBlockers = box.Min.x < box.Max.x && box.Min.y < box.Max.y && scene.Min.z < frustum.Max.z;
    vUpstream = std::min(vUpstream, scene.Min.z);
  }
  if (!s.HasBlockers)
  {
    box = frustum; // any valid projection; the map is cleared to "no blocker"
  }
  const glm::dvec3 size = glm::max(box.Max - box.Min, glm::dvec3(1e-12));
  const double vSize = std::max(frustum.Max.z - vUpstream, 1e-12);
  s.UMin = box.Min.x - pad * size.x;
  s.UMax = box.Max.x + pad * size.x;
  s.WMin = box.Min.y - pad * size.y;
  s.WMax = box.Max.y + pad * size.y;
  s.VNear = vUpstream - pad * vSize;
  s.VFar = frustum.Max.z + pad * vSize;

  // Rows of the matrix: clip = 2 (coordinate - min) / (max - min) - 1 on each frame axis.
  const auto row = [&](const glm::dvec3& axis, double lo, double hi) {
    const double k = 2.0 / (hi - lo);
    return glm::dvec4(k * axis, -k * glm::dot(axis, camera.Eye) - k * lo - 1.0);
  };
  const glm::dvec4 rx = row(s.Frame.E1, s.UMin, s.UMax);
  const glm::dvec4 ry = row(s.Frame.E2, s.WMin, s.WMax);
  const glm::dvec4 rz = row(s.Frame.Light, s.VNear, s.VFar);
  // glm is column-major: element [column][row].
  s.WorldToClip = glm::transpose(glm::dmat4(rx, ry, rz, glm::dvec4(0, 0, 0, 1)));
  return s;
}

int CubeFaceOf(const glm::dvec3& q)
{
  const glm::dvec3 a = glm::abs(q);
  if (a.x >= a.y && a.x >= a.z)
  {
    return q.x >= 0.0 ? 0 : 1;
  }
  if (a.y >= a.z)
  {
    return q.y >= 0.0 ? 2 : 3;
  }
  return q.z >= 0.0 ? 4 : 5;
}

std::vector<PositionalShadowFace> MakePositionalShadowFaces(
  const SceneLight& light, const CameraFrustum& camera, const double* sceneBounds)
{
  // The points whose distance from the light bounds the depth range.
  std::vector<glm::dvec3> points;
  for (const glm::dvec3& c : camera.CornerPoints(camera.Near, camera.Far))
  {
    points.push_back(c);
  }
  if (sceneBounds)
  {
    for (int i = 0; i < 8; ++i)
    {
      points.push_back({ sceneBounds[i & 1], sceneBounds[2 + ((i >> 1) & 1)], sceneBounds[4 + ((i >> 2) & 1)] });
    }
  }
  double farthest = 0.0;
  for (const glm::dvec3& p : points)
  {
    farthest = std::max(farthest, glm::length(p - light.Position));
  }
  const double far = 1.01 * std::max(farthest, 1e-12);
  const double near = 1e-4 * far;

  const std::array<glm::dvec3, 6> axes = { glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0),
    glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1) };
  const std::array<glm::dvec3, 6> ups = { glm::dvec3(0, -1, 0), glm::dvec3(0, -1, 0),
    glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(0, -1, 0), glm::dvec3(0, -1, 0) };
  // A cube face spans up to acos(1 / sqrt(3)) = 54.7 degrees from its axis.
  const double faceHalfAngle = std::acos(1.0 / std::sqrt(3.0));
  const double cone = light.Type == LightType::Spot ? light.ConeAngle * 3.14159265358979323846 / 180.0 : 10.0;
  std::vector<PositionalShadowFace> faces;
  for (int f = 0; f < 6; ++f)
  {
    const double angle = std::acos(std::clamp(glm::dot(axes[f], light.Direction), -1.0, 1.0));
    if (light.Type == LightType::Spot && angle > cone + faceHalfAngle)
    {
      continue; // the cone does not reach this face
    }
    PositionalShadowFace face;
    face.Face = f;
    face.WorldToClip = glm::perspective(glm::half_pi<double>(), 1.0, near, far) *
      glm::lookAt(light.Position, light.Position + axes[f], ups[f]);
    faces.push_back(face);
  }
  return faces;
}

void PlaceDirectionalPattern(SceneLight& light, const CameraFrustum& camera, const double* bounds, double width)
{
  double diagonal = camera.Far - camera.Near;
  light.PatternCenter = camera.Eye + 0.5 * (camera.Near + camera.Far) * camera.Forward;
  if (bounds)
  {
    const glm::dvec3 lo(bounds[0], bounds[2], bounds[4]), hi(bounds[1], bounds[3], bounds[5]);
    light.PatternCenter = 0.5 * (lo + hi);
    diagonal = glm::length(hi - lo);
  }
  light.PatternWidth = width > 0.0 ? width : diagonal > 0.0 ? diagonal : 1.0;
}

int StandardShadowMapSize(int rectifiedSide, bool cubeFace)
{
  const int maximum = cubeFace ? MaximumShadowFaceSize : MaximumStandardShadowMapSize;
  return rectifiedSide > 0 ? std::clamp(2 * rectifiedSide, 512, maximum) : maximum / 2;
}

} // namespace pss
