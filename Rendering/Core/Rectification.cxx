#include "Rectification.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace pss
{

double Rectification::DeltaOpt(double row, int columns) const
{
  const std::vector<double> t = this->RayTexelBoundaries(this->ReferenceRay(row), columns);
  return t[1] - t[0];
}

std::vector<double> Rectification::RayTexelBoundaries(const glm::dvec3& omega, int columns) const
{
  const glm::dvec4 form = this->TexelDistanceForm(omega, columns);
  std::vector<double> t(static_cast<size_t>(columns) + 1);
  for (int i = 0; i <= columns; ++i)
  {
    t[i] = this->TexelDistanceOf(form, i);
  }
  return t;
}

double Rectification::TexelDistance(const glm::dvec4& form, double u)
{
  return u <= 0.0 ? 0.0 : (form.x + form.y * u) / (form.z + form.w * u);
}

double Rectification::ClampBlockerDepth(double z)
{
  return std::clamp(z, 0.0, 1.0);
}

int Rectification::SliceCount(int width, int height, int maxSlices) const
{
  if (!this->Valid || width <= 0 || height <= 0)
  {
    return 1;
  }
  auto rowAt = [&](double x, double y) {
    return this->ToRectified(this->View.PixelOrigin(x, y, width, height) +
                             this->View.PixelDirection(x, y, width, height))
      .Row;
  };
  double minGradient = 1e300;
  auto sample = [&](double x, double y) {
    // Central differences over one pixel; a full-circle row range wraps from 1 to 0, so whole
    // turns are removed from each difference.
    double gx = rowAt(x + 0.5, y) - rowAt(x - 0.5, y);
    double gy = rowAt(x, y + 0.5) - rowAt(x, y - 0.5);
    gx -= std::round(gx);
    gy -= std::round(gy);
    minGradient = std::min(minGradient, std::hypot(gx, gy));
  };
  const int border = 64;
  for (int i = 0; i <= border; ++i)
  {
    const double fx = 0.5 + (width - 1.0) * i / border;
    const double fy = 0.5 + (height - 1.0) * i / border;
    sample(fx, 0.5);
    sample(fx, height - 0.5);
    sample(0.5, fy);
    sample(width - 0.5, fy);
  }
  const int grid = 16;
  for (int j = 1; j < grid; ++j)
  {
    for (int i = 1; i < grid; ++i)
    {
      sample(width * double(i) / grid, height * double(j) / grid);
    }
  }
  if (!(minGradient > 0.0))
  {
    return maxSlices;
  }
  const double n = std::ceil(1.0 / minGradient);
  return static_cast<int>(std::clamp(n, 1.0, double(maxSlices)));
}

RectifiedRayForm Rectification::SliceForm(
  const EpipolarFrame& frame, const ReprojectionBounds& b, double margin)
{
  RectifiedRayForm form;
  form.FrameE1 = frame.E1;
  form.FrameE2 = frame.E2;
  form.PhiMin = b.PhiMin;
  form.PhiMid = 0.5 * (b.PhiMin + b.PhiMax);
  form.PhiRange = b.PhiMax - b.PhiMin;
  form.RMax = b.RMax;
  form.ThetaMax = b.ThetaMax;
  form.ThetaSpan = b.ThetaMax - b.ThetaMin;
  form.Margin = margin;
  return form;
}

RectifiedRayForm Rectification::RenderedForm() const
{
  // Eye-relative, so that the composite's single-precision positions stay small.
  RectifiedRayForm form;
  form.EyeToClip = *this->RenderMatrix() * glm::translate(glm::dmat4(1.0), this->View.Eye);
  return form;
}

} // namespace pss
