#include "VolumeVisibility.h"

#include "FourierBasis.h"
#include "Rectification.h"

#include <algorithm>
#include <cmath>

namespace pss
{

TransmittanceColumn ColumnThrough(const LightTransmittanceMap& map, const glm::dvec3& point)
{
  TransmittanceColumn column;
  glm::dvec3 r;
  if (map.Empty() || !map.MapCoordinates(point, r))
  {
    return column;
  }
  column.UV = glm::dvec2(r);
  // Outside (0, 1) the lookup clamps to the margin's texels, which hold T 1.
  column.Crosses = r.x > 0.0 && r.x < 1.0 && r.y > 0.0 && r.y < 1.0;
  if (map.Positional)
  {
    const glm::dvec3 direction = glm::normalize(point - map.Light);
    column.Near = map.Light + map.Distances.x * direction;
    column.Far = map.Light + map.Distances.y * direction;
  }
  else
  {
    const glm::dmat4 mapToWorld = glm::inverse(map.WorldToMap);
    column.Near = glm::dvec3(mapToWorld * glm::dvec4(r.x, r.y, 0.0, 1.0));
    column.Far = glm::dvec3(mapToWorld * glm::dvec4(r.x, r.y, 1.0, 1.0));
  }
  return column;
}

int VolumeStepCount(double depthSpan, int m)
{
  const double most = VolumeStepsPerFrequency * m;
  const double steps = std::ceil(most * std::abs(depthSpan));
  return std::isfinite(steps) ? int(std::clamp(steps, 1.0, most)) : 1;
}

std::vector<VisibilityStep> TexelVisibilitySteps(const LightTransmittanceMap& map,
  const Rectification& rect, const glm::dvec3& texelPoint, double surfaceDepth, int m)
{
  const auto depthAt = [&rect](const glm::dvec3& x) {
    return Rectification::ClampBlockerDepth(rect.ToRectified(x).Depth);
  };
  std::vector<VisibilityStep> steps;
  double rest = 1.0;
  const TransmittanceColumn column = ColumnThrough(map, texelPoint);
  const double zNear = column.Crosses ? depthAt(column.Near) : 1.0;
  if (column.Crosses && surfaceDepth > zNear)
  {
    const int count = VolumeStepCount(depthAt(column.Far) - zNear, m);
    for (int j = 0; j < count; ++j)
    {
      const double middle = depthAt(glm::mix(column.Near, column.Far, (j + 0.5) / count));
      if (middle >= surfaceDepth)
      {
        break; // the surface holds back what is left
      }
      const double t = map.At(glm::mix(column.Near, column.Far, (j + 1.0) / count));
      steps.push_back({ middle, rest - t });
      rest = t;
    }
  }
  steps.push_back({ surfaceDepth, rest });
  return steps;
}

void FourierBasisOfSteps(const std::vector<VisibilityStep>& steps, int m, std::vector<double>& out)
{
  out.assign(size_t(BasisValueCount(m)), 0.0);
  std::vector<double> basis;
  for (const VisibilityStep& step : steps)
  {
    FourierBasis(step.Depth, m, basis);
    for (size_t k = 0; k < out.size(); ++k)
    {
      out[k] += step.Weight * basis[k];
    }
  }
}

glm::dvec3 TexelLightRayPoint(const Rectification& rect, int columns, int column, double row)
{
  const glm::dvec3 direction = rect.ReferenceRay(row);
  const glm::dvec4 form = rect.TexelDistanceForm(direction, columns);
  const double t =
    0.5 * (rect.TexelDistanceOf(form, double(column)) + rect.TexelDistanceOf(form, column + 1.0));
  return rect.RowOrigin(row) + t * direction;
}

TexelBasis GradedTexelBasis(
  const LightTransmittanceMap& map, const Rectification& rect, int columns, int rows, int m)
{
  return [&map, &rect, columns, rows, m](int column, int row, double depth, std::vector<double>& out) {
    const glm::dvec3 point = TexelLightRayPoint(rect, columns, column, (row + 0.5) / rows);
    FourierBasisOfSteps(TexelVisibilitySteps(map, rect, point, depth, m), m, out);
  };
}

} // namespace pss
