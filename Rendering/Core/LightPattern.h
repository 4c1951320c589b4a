#ifndef pss_LightPattern_h
#define pss_LightPattern_h
/**
 * @file LightPattern.h
 * @brief A light's projected pattern (a gobo, Sec. 6.2): an RGB image that weights the light
 * along each light ray, one factor per colour channel.
 *
 * The image is sampled as OpenGL samples it (GL_LINEAR, texel centres at (i + 0.5) / Width),
 * so that the core's reference and the shaders agree. Outside [0, 1]^2 it repeats (a
 * directional light's tiling) or takes its edge's value (GL_CLAMP_TO_EDGE: a spot's image
 * covers its cone, and outside the cone the falloff is 0; an edge without a step keeps the
 * prefix sums, which run through texels outside the cone too, free of one).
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
  /// IsGrey() and Max(), kept here (Summarize) so that a frame need not look at every texel.
  bool Grey = false;
  double Peak = 1.0;

  bool IsEmpty() const { return this->Width <= 0 || this->Height <= 0; }
  /// Height / Width: the image's v extent for a u extent of 1.
  double Aspect() const { return this->IsEmpty() ? 1.0 : double(this->Height) / this->Width; }
  /// Bilinear sample at normalised (u, v), repeating outside [0, 1]^2 or clamped to its edge.
  glm::dvec3 Sample(const glm::dvec2& uv, bool repeat) const;
  /// The mean of each channel over the image.
  glm::dvec3 Mean() const;
  /// The largest value of any channel (1 for an empty pattern).
  double Max() const;
  /// True if every texel has equal channels: one channel carries it.
  bool IsGrey() const;
  /// Sets Grey and Peak from the texels.
  void Summarize()
  {
    this->Grey = this->IsGrey();
    this->Peak = this->Max();
  }
};

} // namespace pss

#endif
