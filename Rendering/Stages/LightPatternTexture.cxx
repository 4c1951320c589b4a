#include "Stages/LightPatternTexture.h"

#include "GL/GLObjects.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pss
{
namespace gl
{

std::shared_ptr<const LightPattern> LightPatternTexture::FromImage(
  vtkImageData* image, std::string& error, std::string& warning)
{
  if (image == this->Source && image->GetMTime() == this->SourceTime && this->Pattern)
  {
    return this->Pattern;
  }
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr;
  if (dims[0] < 1 || dims[1] < 1 || dims[2] != 1)
  {
    error = "the light texture must be a 2D image (its dimensions are " + std::to_string(dims[0]) +
      " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + ")";
    return nullptr;
  }
  const int components = scalars ? scalars->GetNumberOfComponents() : 0;
  if (!scalars || components < 1 || components > 4 ||
    scalars->GetNumberOfTuples() != vtkIdType(dims[0]) * dims[1])
  {
    error = "the light texture has no point scalars of 1 to 4 components, one per pixel";
    return nullptr;
  }
  const double scale = scalars->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0
    : scalars->GetDataType() == VTK_UNSIGNED_SHORT                 ? 1.0 / 65535.0
                                                                   : 1.0;
  auto pattern = std::make_shared<LightPattern>();
  pattern->Width = dims[0];
  pattern->Height = dims[1];
  pattern->Rgb.resize(size_t(3) * dims[0] * dims[1]);
  bool negative = false;
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      // Grey (one or two components) to all three channels; alpha ignored.
      const double v = scale * scalars->GetComponent(i, components < 3 ? 0 : c);
      if (!std::isfinite(v))
      {
        error = "the light texture has a value that is not finite (pixel " + std::to_string(i) + ")";
        return nullptr;
      }
      negative = negative || v < 0.0;
      pattern->Rgb[3 * size_t(i) + c] = float(std::max(v, 0.0));
    }
  }
  if (negative)
  {
    warning = "the light texture has negative values: clamped to 0";
  }
  pattern->Summarize();
  this->Source = image;
  this->SourceTime = image->GetMTime();
  this->Pattern = pattern;
  return pattern;
}

int LightPatternTexture::Activate(vtkOpenGLRenderWindow* context, const SceneLight& light)
{
  const bool repeat = light.Type == LightType::Directional;
  if (!this->Texture || this->Texture->GetContext() != context)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(context);
    this->Uploaded = nullptr;
  }
  if (this->Uploaded != light.Pattern || this->UploadedRepeat != repeat)
  {
    const LightPattern& p = *light.Pattern;
    const float scale = float(TextureScale(p));
    std::vector<float> rgb(p.Rgb);
    for (float& v : rgb)
    {
      v /= scale;
    }
    this->Texture->Create2DFromRaw(p.Width, p.Height, 3, VTK_FLOAT, rgb.data());
    const int wrap = repeat ? vtkTextureObject::Repeat : vtkTextureObject::ClampToEdge;
    this->Texture->SetWrapS(wrap);
    this->Texture->SetWrapT(wrap);
    this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
    this->Uploaded = light.Pattern;
    this->UploadedRepeat = repeat;
  }
  this->Texture->Activate();
  return this->Texture->GetTextureUnit();
}

void LightPatternTexture::Deactivate()
{
  if (this->Texture)
  {
    this->Texture->Deactivate();
  }
}

void LightPatternTexture::Release()
{
  this->Texture = nullptr; // frees itself through its resource callback
  this->Uploaded = nullptr;
}

LightPatternTexture::Uniforms LightPatternTexture::MakeUniforms(const SceneLight& light, const glm::dvec3& eye)
{
  Uniforms u;
  glm::dvec3 right, up;
  light.PatternFrame(right, up);
  const double aspect = light.Pattern ? light.Pattern->Aspect() : 1.0;
  // SceneLight PatternCoordinates: uv - 0.5 = (q.right, q.up / aspect) / width, or
  // (q.right, q.up / aspect) / (side depth) for a spot (the shader divides by depth).
  const double scale = light.Type == LightType::Directional ? 1.0 / light.PatternWidth
                                                            : 1.0 /
      (2.0 * std::tan(light.ConeAngle * 3.14159265358979323846 / 180.0) * std::max(1.0, 1.0 / aspect));
  const glm::vec3 origin((light.Type == LightType::Directional ? light.PatternCenter : light.Position) - eye);
  const glm::vec3 axis(glm::normalize(light.Direction)), r(scale * right), v(scale / aspect * up);
  for (int k = 0; k < 3; ++k)
  {
    u.Origin[k] = origin[k];
    u.Axis[k] = axis[k];
    u.Right[k] = r[k];
    u.Up[k] = v[k];
  }
  u.Spot = light.Type == LightType::Spot ? 1 : 0;
  return u;
}

void LightPatternTexture::Set(vtkShaderProgram* program, const Uniforms& u, int unit)
{
  program->SetUniformi("pssLightPattern", unit);
  program->SetUniform3f("pssPatternOrigin", u.Origin);
  program->SetUniform3f("pssPatternAxis", u.Axis);
  program->SetUniform3f("pssPatternRight", u.Right);
  program->SetUniform3f("pssPatternUp", u.Up);
  program->SetUniformi("pssPatternSpot", u.Spot);
}

void LightPatternTexture::Set(ComputeProgram& program, const Uniforms& u, int unit)
{
  program.SetInt("pssLightPattern", unit);
  program.SetVec3("pssPatternOrigin", u.Origin);
  program.SetVec3("pssPatternAxis", u.Axis);
  program.SetVec3("pssPatternRight", u.Right);
  program.SetVec3("pssPatternUp", u.Up);
  program.SetInt("pssPatternSpot", u.Spot);
}

double LightPatternTexture::TextureScale(const LightPattern& pattern)
{
  return std::max(1.0, pattern.Peak);
}

std::string LightPatternTexture::Define(const SceneLight& light)
{
  if (!light.HasPattern())
  {
    return "";
  }
  return Channels(*light.Pattern) == 1 ? "#define PSS_PATTERNED\n#define PSS_PATTERN_GREY\n"
                                       : "#define PSS_PATTERNED\n";
}

int LightPatternTexture::Channels(const LightPattern& pattern)
{
  return pattern.Grey ? 1 : 3;
}

} // namespace gl
} // namespace pss
