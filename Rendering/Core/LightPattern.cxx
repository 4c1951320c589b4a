#include "LightPattern.h"

#include <algorithm>
#include <cmath>

namespace pss
{

glm::dvec3 LightPattern::Sample(const glm::dvec2& uv, bool repeat) const
{
  if (this->IsEmpty())
  {
    return glm::dvec3(1.0);
  }
  // GL_LINEAR: the four texels around (u W - 0.5, v H - 0.5); GL_REPEAT wraps their indices,
  // GL_CLAMP_TO_EDGE clamps them to the edge texels.
  const double x = std::clamp(uv.x, -1e6, 1e6) * this->Width - 0.5;
  const double y = std::clamp(uv.y, -1e6, 1e6) * this->Height - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  const auto texel = [this, repeat](double i, double j) {
    int ii = int(i), jj = int(j);
    if (repeat)
    {
      ii = ((ii % this->Width) + this->Width) % this->Width;
      jj = ((jj % this->Height) + this->Height) % this->Height;
    }
    else
    {
      ii = std::clamp(ii, 0, this->Width - 1);
      jj = std::clamp(jj, 0, this->Height - 1);
    }
    const float* p = &this->Rgb[3 * (size_t(jj) * this->Width + ii)];
    return glm::dvec3(p[0], p[1], p[2]);
  };
  return (1.0 - fy) * ((1.0 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
    fy * ((1.0 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

glm::dvec3 LightPattern::Mean() const
{
  glm::dvec3 sum(0.0);
  for (size_t i = 0; i + 2 < this->Rgb.size(); i += 3)
  {
    sum += glm::dvec3(this->Rgb[i], this->Rgb[i + 1], this->Rgb[i + 2]);
  }
  return this->IsEmpty() ? glm::dvec3(1.0) : sum / double(size_t(this->Width) * this->Height);
}

double LightPattern::Max() const
{
  return this->Rgb.empty() ? 1.0 : double(*std::max_element(this->Rgb.begin(), this->Rgb.end()));
}

bool LightPattern::IsGrey() const
{
  for (size_t i = 0; i + 2 < this->Rgb.size(); i += 3)
  {
    if (this->Rgb[i] != this->Rgb[i + 1] || this->Rgb[i] != this->Rgb[i + 2])
    {
      return false;
    }
  }
  return true;
}

} // namespace pss
