// The ray march of vtkScatteringPass (RayMarchSettings): the reference method, and the stand-in
// of the others for a light they cannot scatter. Its stage 1 is the current light's standard
// shadow map (or cube faces); its composite marches them.
#include "vtkScatteringPass.h"

#include "vtkLightDepthMap.h"
#include "vtkScatteringFrameInput.h"
#include "vtkScatteringLightState.h"

#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "LightShadowProjection.h"

#include <glm/gtc/type_ptr.hpp>

bool vtkScatteringPass::PrepareRayMarch(const FrameInput& frame, const RayMarchSettings& settings)
{
  if (!settings.Shadows)
  {
    return true; // no shadow map needed
  }
  // The shadow map depends on what the frame key holds only.
  LightState& light = this->Current();
  const bool mapsExist = frame.Light.IsPositional()
    ? light.ShadowFaces.size() == frame.Faces.size() && !frame.Faces.empty()
    : light.DepthMap->GetDepthTexture() != nullptr;
  if (frame.Key == light.RayMarchKey && mapsExist)
  {
    return true;
  }
  if (frame.Light.IsPositional())
  {
    this->BeginStage("shadow map");
    this->RenderShadowFaces(frame,
      settings.ShadowMapSize[0] > 0 ? settings.ShadowMapSize[0] : pss::StandardShadowMapSize(0, true));
    this->EndStage();
    light.RayMarchKey = frame.Key;
    return true;
  }
  const int standard = pss::StandardShadowMapSize(0, false);
  const int width = this->ClampTextureSize("the shadow map's width",
    settings.ShadowMapSize[0] > 0 ? settings.ShadowMapSize[0] : standard, frame);
  const int height = this->ClampTextureSize("the shadow map's height",
    settings.ShadowMapSize[1] > 0 ? settings.ShadowMapSize[1] : standard, frame);
  this->BeginStage("shadow map");
  this->GetLightDepthMap()->Render(
    frame.Renderer, frame.Shadow.WorldToClip, width, height, frame.Shadow.HasBlockers);
  this->EndStage();
  light.RayMarchKey = frame.Key;
  return true;
}

std::string vtkScatteringPass::GetRayMarchSource()
{
  return "#include \"pssCompositeRayMarched.glsl\"\n";
}

void vtkScatteringPass::SetRayMarchUniforms(
  vtkShaderProgram* program, const FrameInput& frame, const RayMarchSettings& settings)
{
  LightState& state = this->Current();
  program->SetUniformi("pssSteps", settings.Steps);
  program->SetUniformi("pssShadows", settings.Shadows ? 1 : 0);
  program->SetUniformi("pssPositional", frame.Light.IsPositional() ? 1 : 0);
  state.RayMarchBoundFaces = 0;
  state.RayMarchBoundDepth = false;
  if (frame.Light.IsPositional())
  {
    SetPositionalLightUniforms(program, MakePositionalLightUniforms(frame));
    for (size_t i = 0; i < frame.Faces.size() && settings.Shadows; ++i)
    {
      vtkTextureObject* depth = state.ShadowFaces[i]->GetDepthTexture();
      depth->Activate();
      program->SetUniformi(("pssFaceDepth" + std::to_string(i)).c_str(), depth->GetTextureUnit());
      ++state.RayMarchBoundFaces;
    }
    return;
  }
  if (vtkTextureObject* lightDepth = settings.Shadows ? state.DepthMap->GetDepthTexture() : nullptr)
  {
    lightDepth->Activate();
    program->SetUniformi("pssLightDepth", lightDepth->GetTextureUnit());
    state.RayMarchBoundDepth = true;
  }
  glm::mat4 lightEyeToClip(frame.LightEyeToClip);
  program->SetUniformMatrix4x4("pssLightEyeToClip", glm::value_ptr(lightEyeToClip));
}

void vtkScatteringPass::FinishRayMarch()
{
  LightState& state = this->Current();
  for (int i = 0; i < state.RayMarchBoundFaces; ++i)
  {
    state.ShadowFaces[i]->GetDepthTexture()->Deactivate();
  }
  if (state.RayMarchBoundDepth)
  {
    state.DepthMap->GetDepthTexture()->Deactivate();
  }
  state.RayMarchBoundFaces = 0;
  state.RayMarchBoundDepth = false;
}
