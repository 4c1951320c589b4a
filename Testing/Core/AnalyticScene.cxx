#include "AnalyticScene.h"

#include "PositionalRectification.h"

#include "ScatteringPhysics.h"

#include <cmath>
#include <limits>

namespace pss
{
namespace test
{
namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();
}

AnalyticScene AnalyticScene::SpheresOverPlane(double scale)
{
  AnalyticScene s;
  const double spheres[][4] = { { 0.0, 1.0, 0.0, 1.0 }, { -2.6, 0.7, 1.2, 0.7 },
    { 2.4, 0.8, -1.0, 0.8 }, { 0.8, 2.6, -2.4, 0.6 } };
  for (const auto& v : spheres)
  {
    s.Spheres.push_back({ scale * glm::dvec3(v[0], v[1], v[2]), scale * v[3] });
  }
  return s;
}

double AnalyticScene::Intersect(const glm::dvec3& o, const glm::dvec3& d) const
{
  double best = Inf;
  for (const auto& s : this->Spheres)
  {
    const glm::dvec3 oc = o - s.Center;
    const double b = glm::dot(oc, d);
    const double c = glm::dot(oc, oc) - s.Radius * s.Radius;
    const double disc = b * b - c;
    if (disc < 0.0)
    {
      continue;
    }
    const double root = std::sqrt(disc);
    const double t0 = -b - root;
    const double t1 = -b + root;
    if (t0 > 0.0)
    {
      best = std::min(best, t0);
    }
    else if (t1 > 0.0)
    {
      best = std::min(best, t1);
    }
  }
  if (this->HasGround && d.y != 0.0)
  {
    const double t = (this->GroundHeight - o.y) / d.y;
    if (t > 0.0)
    {
      best = std::min(best, t);
    }
  }
  return best;
}

namespace
{
/// The scattered fraction along a ray by a midpoint march of @p steps segments, each with its
/// exact weight, counted where @p lit says the midpoint sees the light.
template <typename Lit>
double MarchShadowRays(const glm::dvec3& eye, const glm::dvec3& direction, double hitDistance,
  double sigmaT, int steps, const Lit& lit)
{
  double sum = 0.0;
  const double dt = hitDistance / steps;
  for (int i = 0; i < steps; ++i)
  {
    if (lit(eye + (i + 0.5) * dt * direction))
    {
      sum += SegmentScatteringWeight(sigmaT, i * dt, (i + 1) * dt);
    }
  }
  return sum;
}
}

bool AnalyticScene::SphereBetween(const glm::dvec3& x, const glm::dvec3& toLight, double distance) const
{
  for (const auto& s : this->Spheres)
  {
    const glm::dvec3 oc = x - s.Center;
    const double b = glm::dot(oc, toLight);
    const double c = glm::dot(oc, oc) - s.Radius * s.Radius;
    if (c < 0.0)
    {
      return true; // inside a sphere
    }
    const double disc = b * b - c;
    const double entry = disc >= 0.0 ? -b - std::sqrt(disc) : -1.0;
    if (entry > 0.0 && entry < distance)
    {
      return true;
    }
  }
  return false;
}

bool AnalyticScene::Lit(const glm::dvec3& x, const glm::dvec3& lightDirection) const
{
  // Below the ground the plane blocks the light.
  if (this->HasGround && x.y < this->GroundHeight)
  {
    return false;
  }
  return !this->SphereBetween(x, -lightDirection, HUGE_VAL);
}

CameraFrustum SpheresCamera(double scale, double aspect)
{
  return CameraFrustum::LookAt(scale * glm::dvec3(0.0, 4.0, 11.0), scale * glm::dvec3(0.0, 1.0, 0.0),
    glm::dvec3(0, 1, 0), 40.0, aspect, scale * 0.5, scale * 30.0);
}

glm::dvec3 SpheresLight()
{
  return glm::normalize(glm::dvec3(-0.3, -0.85, -0.43));
}

bool AnalyticScene::LitFrom(const glm::dvec3& x, const glm::dvec3& lightPosition) const
{
  if (this->HasGround && (x.y < this->GroundHeight) != (lightPosition.y < this->GroundHeight))
  {
    return false;
  }
  const glm::dvec3 d = lightPosition - x;
  const double distance = glm::length(d);
  return !this->SphereBetween(x, d / distance, distance);
}

double ExactPositionalScatteredFraction(const AnalyticScene& scene, const glm::dvec3& eye,
  const glm::dvec3& direction, double hitDistance, const glm::dvec3& lightPosition, double sigmaT,
  int steps)
{
  return MarchShadowRays(eye, direction, hitDistance, sigmaT, steps,
    [&](const glm::dvec3& x) { return scene.LitFrom(x, lightPosition); });
}

RectifiedShadowMap RenderRectifiedShadowMap(
  const AnalyticScene& scene, const Rectification& rect, int columns, int rows)
{
  RectifiedShadowMap map(columns, rows, 1.0f);
  const glm::dvec3 L = rect.LightDirection();
  const auto* positional = dynamic_cast<const PositionalRectification*>(&rect);
  const glm::dvec3 eye = rect.Camera().Eye;
  for (int j = 0; j < rows; ++j)
  {
    const double row = (j + 0.5) / rows;
    const glm::dvec3 ref = rect.ReferenceRay(row);
    // Boundaries at half-texel steps: entry 2i + 1 is the centre of texel i, for either
    // column mapping (uniform or harmonic).
    const std::vector<double> half = rect.RayTexelBoundaries(ref, 2 * columns);
    for (int i = 0; i < columns; ++i)
    {
      // Every point of a texel lies on one light ray; take the reference ray's point at the
      // texel centre and trace that light ray from far up the light.
      const double tc = half[2 * i + 1];
      const glm::dvec3 x = eye + tc * ref;
      glm::dvec3 start, along = L;
      if (positional)
      {
        start = positional->LightPosition();
        along = glm::normalize(x - start);
      }
      else
      {
        const double back = 1e3 * glm::length(x - eye) + 1e3 * rect.Camera().Far;
        start = x - back * L;
      }
      const double hit = tc < 1e29 ? scene.Intersect(start, along) : HUGE_VAL;
      if (!std::isfinite(hit))
      {
        continue;
      }
      const double z = rect.ToRectified(start + hit * along).Depth;
      map.At(i, j) = float(Rectification::ClampBlockerDepth(z));
    }
  }
  return map;
}

bool MakeOracleRay(const AnalyticScene& scene, const Rectification& rect, int columns, int rows,
  const glm::dvec3& direction, OracleRay& ray)
{
  const glm::dvec3 eye = rect.Camera().Eye;
  double s = scene.Intersect(eye, direction);
  const double far = rect.Camera().Far / glm::dot(direction, rect.Camera().Forward);
  s = std::min(s, far);
  const RectifiedCoordinates hit = rect.ToRectified(eye + s * direction);
  ray.Row = hit.Row * rows;
  ray.HitColumn = hit.Column * columns;
  ray.Depth = hit.Depth;
  ray.HitDistance = s;
  ray.Boundaries = rect.RayTexelBoundaries(direction, columns);
  // Where the hit lies before the first column boundary of the linear map, t is still right.
  return std::isfinite(s);
}

double ExactScatteredFraction(const AnalyticScene& scene, const glm::dvec3& eye,
  const glm::dvec3& direction, double hitDistance, const glm::dvec3& light, double sigmaT,
  int steps)
{
  return MarchShadowRays(eye, direction, hitDistance, sigmaT, steps,
    [&](const glm::dvec3& x) { return scene.Lit(x, light); });
}

double RelativeRMSE(const std::vector<double>& values, const std::vector<double>& reference)
{
  double e = 0.0, r = 0.0;
  for (size_t i = 0; i < values.size(); ++i)
  {
    e += (values[i] - reference[i]) * (values[i] - reference[i]);
    r += reference[i] * reference[i];
  }
  return std::sqrt(e / r);
}

RandomConfiguration MakeRandomConfiguration(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto randomUnit = [&]() {
    glm::dvec3 v;
    do
    {
      v = glm::dvec3(u(rng), u(rng), u(rng));
    } while (glm::length(v) < 0.1 || glm::length(v) > 1.0);
    return glm::normalize(v);
  };
  RandomConfiguration c;
  const glm::dvec3 eye = 10.0 * glm::dvec3(u(rng), u(rng), u(rng));
  const glm::dvec3 forward = randomUnit();
  std::uniform_real_distribution<double> angle(20.0, 90.0);
  std::uniform_real_distribution<double> aspect(0.5, 2.5);
  std::uniform_real_distribution<double> nearD(0.05, 2.0);
  std::uniform_real_distribution<double> farMul(5.0, 500.0);
  const double n = nearD(rng);
  c.Camera = CameraFrustum::LookAt(
    eye, eye + forward, randomUnit(), angle(rng), aspect(rng), n, n * farMul(rng));
  c.Light = randomUnit();
  return c;
}

glm::dvec3 RandomViewDirection(const CameraFrustum& camera, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return camera.PixelDirection(u(rng), u(rng), 1, 1);
}

PipelineError RunPipeline(const Rectification& rect, int m, int columns, int rows, double sigma,
  const std::vector<glm::dvec3>& directions, const std::vector<double>& exact)
{
  const AnalyticScene scene = AnalyticScene::SpheresOverPlane();
  const RectifiedShadowMap map = RenderRectifiedShadowMap(scene, rect, columns, rows);
  const FilteredBasis basis = Prefilter(
    map, [&](int row) { return rect.RayTexelBoundaries(rect.ReferenceRay((row + 0.5) / rows), columns); },
    m, 1, sigma);
  std::vector<double> oracle, march;
  for (const auto& d : directions)
  {
    OracleRay ray;
    MakeOracleRay(scene, rect, columns, rows, d, ray);
    oracle.push_back(EvaluateRay(basis, ray, sigma, false));
    march.push_back(MarchRay(map, ray, sigma));
  }
  return { RelativeRMSE(oracle, exact), RelativeRMSE(march, exact) };
}

} // namespace test
} // namespace pss
