#include "RectificationSelection.h"

#include <algorithm>

#include "LinearRectification.h"
#include "ParallelRectification.h"
#include "ReprojectionRectification.h"

namespace pss
{

bool LinearRectificationSuitable(const CameraFrustum& camera, const glm::dvec3& lightDirection)
{
  const EpipolarFrame frame = EpipolarFrame::Make(camera.Eye, glm::normalize(lightDirection));
  const ReprojectionBounds b = ComputeReprojectionBounds(camera, frame);
  return !b.FullCircle() && b.ThetaMin >= LinearMinAngleAlongLight &&
    3.14159265358979323846 - b.ThetaMax >= LinearMinAngleAgainstLight;
}

int DefaultRectifiedColumns(int width, int height, int coefficients)
{
  return std::min(std::max(width, height), 1024) * (coefficients >= 32 ? 2 : 1);
}

RectificationChoice SelectRectification(const CameraFrustum& camera,
  const glm::dvec3& lightDirection, RectificationMode mode, const double* sceneBounds,
  double margin)
{
  RectificationChoice choice;
  if (camera.Parallel)
  {
    // Parallel rays: one affine rectification, whatever the mode (ParallelRectification.h).
    choice.Chosen = std::make_unique<ParallelRectification>(camera, lightDirection, margin);
    return choice;
  }
  if (mode != RectificationMode::Reprojection)
  {
    auto linear =
      std::make_unique<LinearRectification>(camera, lightDirection, margin, LinearNearRatio, sceneBounds);
    const bool usable = linear->IsValid() &&
      (mode == RectificationMode::Linear || LinearRectificationSuitable(camera, lightDirection));
    if (usable)
    {
      choice.Chosen = std::move(linear);
      choice.Linear = true;
      return choice;
    }
    choice.FellBack = mode == RectificationMode::Linear;
  }
  choice.Chosen =
    std::make_unique<ReprojectionRectification>(camera, lightDirection, margin);
  return choice;
}

} // namespace pss
