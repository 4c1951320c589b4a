#ifndef pss_LightPattern_h
#define pss_LightPattern_h
/**
 * @file LightPattern.h
 * @brief A light's projected pattern (a gobo, Sec. 6.2): an RGB image that weights the light
 * along each light ray, one factor per colour channel.
 *
 * The image is sampled as OpenGL samples it (GL_LINEAR, texel centres at (i + 0.5) / Width),
 * so that the core's reference and the shaders agree. Outside [0, 1]^2 it repeats (Repeat,
 * a directional light's tiling) or is black (a spot's slide: no light outside the image).
 * Values are linear factors, not sRGB: 8-bit images are read as value / 255, as vtkTexture
 * reads them by default.
 */

#include <glm/glm.hpp>

#include <vector>

namespace pss
{

struct LightPattern
{
  int Width = 0;
  int Height = 0;
  /// Width * Height RGB triples, row by row from the bottom (VTK's image order).
  std::vector<float> Rgb;

  bool IsEmpty() const { return this->Width <= 0 || this->Height <= 0; }
  /// Height / Width: the image's v extent for a u extent of 1.
  double Aspect() const { return this->IsEmpty() ? 1.0 : double(this->Height) / this->Width; }
  /// Bilinear sample at normalised (u, v), repeating outside [0, 1]^2 or black there.
  glm::dvec3 Sample(const glm::dvec2& uv, bool repeat) const;
  /// The mean of each channel over the image.
  glm::dvec3 Mean() const;
};

} // namespace pss

#endif
