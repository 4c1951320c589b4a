/**
 * @file Stages/LightPatternTexture.h
 * @brief A light's projected pattern on the GPU (Sec. 6.2; pss::LightPattern in the core):
 * from the user's vtkImageData to the core's pattern, its texture, and the uniforms of
 * pssLightPattern.glsl. One per light: every stage of a light reads the same texture. Internal
 * to the passes.
 */
#ifndef pssStagesLightPatternTexture_h
#define pssStagesLightPatternTexture_h

#include "LightPattern.h"
#include "SceneLight.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <memory>
#include <string>

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;

namespace pss
{
namespace gl
{
class ComputeProgram;

class LightPatternTexture
{
public:
  /**
   * The core's pattern of @p image: a 2D image of 1 to 4 components of any scalar type
   * (unsigned char read as value / 255, unsigned short as value / 65535, others as they are;
   * one component is grey; a fourth, alpha, is ignored). Cached on the image and its MTime.
   * nullptr with @p error for an image it cannot use (empty, 3D, no scalars, a value that is
   * not finite); negative values are clamped to 0, with @p warning.
   */
  std::shared_ptr<const LightPattern> FromImage(vtkImageData* image, std::string& error, std::string& warning);

  /**
   * Makes the texture of @p light's pattern (uploaded when the pattern changed; repeating for
   * a directional light, clamped for a spot), activates it and returns its texture unit.
   */
  int Activate(vtkOpenGLRenderWindow* context, const SceneLight& light);
  void Deactivate();
  void Release();

  /// pssLightPattern.glsl's uniforms for @p light, relative to @p eye.
  struct Uniforms
  {
    float Origin[3] = { 0, 0, 0 };
    float Axis[3] = { 0, 0, -1 };
    float Right[3] = { 1, 0, 0 };
    float Up[3] = { 0, 1, 0 };
    int Spot = 0;
  };
  static Uniforms MakeUniforms(const SceneLight& light, const glm::dvec3& eye);
  static void Set(vtkShaderProgram* program, const Uniforms& u, int unit);
  static void Set(ComputeProgram& program, const Uniforms& u, int unit);
  /// What the texture's values are divided by (the largest value where that is above 1):
  /// the filtered basis is stored in [-1, 1]; the composite multiplies it back.
  static double TextureScale(const LightPattern& pattern);
  /// The channels the stages carry for @p pattern: 1 for a grey one, else 3.
  static int Channels(const LightPattern& pattern);
  /// "#define PSS_PATTERNED\n" (and PSS_PATTERN_GREY for a grey pattern) where @p light has a pattern, else "".
  static std::string Define(const SceneLight& light);

private:
  vtkImageData* Source = nullptr; ///< not held: compared with the next image only
  vtkMTimeType SourceTime = 0;
  std::shared_ptr<const LightPattern> Pattern;
  vtkSmartPointer<vtkTextureObject> Texture;
  std::shared_ptr<const LightPattern> Uploaded; ///< held, so that its address is not reused
  bool UploadedRepeat = false;
};

} // namespace gl
} // namespace pss

#endif
