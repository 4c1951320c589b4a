// The ray march (pss::gl::RayMarch): stage 1 the light's standard shadow map or cube faces,
// the composite a march over them.
#include "Stages/RayMarch.h"

#include "Frame/FrameInput.h"
#include "Stages/ShadowMaps.h"
#include "Frame/StageHost.h"

#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "LightShadowProjection.h"

#include <glm/gtc/type_ptr.hpp>

namespace pss
{
namespace gl
{

void RayMarch::Prepare(StageHost& host, const FrameInput& frame, const Settings& settings)
{
  if (!settings.Shadows)
  {
    this->Volumes.Release();
    return; // no shadow map needed
  }
  const bool volumesBefore = this->Volumes.Active();
  if (this->Volumes.ReplacesCasters(host, frame, settings.GradedVolumes))
  {
    this->Maps.SkipVolumeCasters();
  }
  if (this->Volumes.Active() != volumesBefore)
  {
    this->Key.clear(); // the depth map draws the casters, or not
  }
  // The shadow map depends on what the frame key holds only.
  const bool mapsExist = frame.Light.IsPositional()
    ? this->Maps.FaceCount() == int(frame.Faces.size()) && !frame.Faces.empty()
    : this->Maps.Directional()->GetDepthTexture() != nullptr;
  if (frame.Key == this->Key && mapsExist)
  {
    return;
  }
  if (frame.Light.IsPositional())
  {
    host.BeginStage("shadow map");
    this->Maps.RenderFaces(frame, host.ClampTextureSize("a shadow face's size",
      settings.ShadowMapSize[0] > 0 ? settings.ShadowMapSize[0] : pss::StandardShadowMapSize(0, true), frame));
    host.EndStage();
    this->Key = frame.Key;
    return;
  }
  const int standard = pss::StandardShadowMapSize(0, false);
  const int width = host.ClampTextureSize("the shadow map's width",
    settings.ShadowMapSize[0] > 0 ? settings.ShadowMapSize[0] : standard, frame);
  const int height = host.ClampTextureSize("the shadow map's height",
    settings.ShadowMapSize[1] > 0 ? settings.ShadowMapSize[1] : standard, frame);
  host.BeginStage("shadow map");
  this->Maps.Directional()->Render(
    frame.Renderer, frame.Shadow.WorldToClip, width, height, frame.Shadow.HasBlockers);
  host.EndStage();
  this->Key = frame.Key;
}

void RayMarch::SetUniforms(vtkShaderProgram* program, const FrameInput& frame, const Settings& settings)
{
  program->SetUniformi("pssSteps", settings.Steps);
  program->SetUniformi("pssShadows", settings.Shadows ? 1 : 0);
  program->SetUniformi("pssPositional", frame.Light.IsPositional() ? 1 : 0);
  if (frame.Light.IsPositional())
  {
    SetPositionalLightUniforms(program, MakePositionalLightUniforms(frame));
    if (settings.Shadows)
    {
      const std::vector<int> units = this->Maps.BindFaces();
      for (size_t i = 0; i < units.size() && i < frame.Faces.size(); ++i)
      {
        program->SetUniformi(("pssFaceDepth" + std::to_string(i)).c_str(), units[i]);
      }
    }
    this->Volumes.SetUniforms(program, frame);
    return;
  }
  if (settings.Shadows && this->Maps.Directional()->GetDepthTexture())
  {
    program->SetUniformi("pssLightDepth", this->Maps.BindDirectional());
  }
  this->Volumes.SetUniforms(program, frame);
  glm::mat4 lightEyeToClip(frame.LightEyeToClip);
  program->SetUniformMatrix4x4("pssLightEyeToClip", glm::value_ptr(lightEyeToClip));
}

void RayMarch::Finish()
{
  this->Volumes.Finish();
  this->Maps.Unbind();
}

} // namespace gl
} // namespace pss
