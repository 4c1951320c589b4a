#include "vtkRayMarchedScatteringPass.h"

#include "vtkLightDepthMap.h"
#include "vtkScatteringFrameInput.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "pssCompositeRayMarched.h"
#include "pssShadowMarch.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkRayMarchedScatteringPass);

void vtkRayMarchedScatteringPass::CopyParametersTo(vtkScatteringPass* other) const
{
  this->CopyMediumTo(other);
  if (auto* to = vtkRayMarchedScatteringPass::SafeDownCast(other))
  {
    to->SetStepCount(this->StepCount);
    to->SetShadows(this->Shadows);
    to->SetShadowMapSize(this->ShadowMapSize[0], this->ShadowMapSize[1]);
  }
}

void vtkRayMarchedScatteringPass::SetStepCount(int steps)
{
  this->SetParameter("StepCount", steps, 1, 65536, this->StepCount);
}

void vtkRayMarchedScatteringPass::SetShadowMapSize(int width, int height)
{
  this->SetParameter("ShadowMapSize[0]", width, 0, 16384, this->ShadowMapSize[0]);
  this->SetParameter("ShadowMapSize[1]", height, 0, 16384, this->ShadowMapSize[1]);
}

bool vtkRayMarchedScatteringPass::PrepareScattering(const vtkRenderState*, const FrameInput& frame)
{
  if (!this->Shadows)
  {
    return true; // no shadow map needed
  }
  // The shadow map depends on what the frame key holds only.
  const bool mapsExist = frame.Light.IsPositional()
    ? this->GetNumberOfShadowFaces() == int(frame.Faces.size()) && !frame.Faces.empty()
    : this->GetLightDepthMap()->GetDepthTexture() != nullptr;
  if (frame.Key == this->ShadowMapKey && mapsExist)
  {
    return true;
  }
  if (frame.Light.IsPositional())
  {
    this->BeginStage("shadow map");
    this->RenderShadowFaces(frame, this->ShadowMapSize[0] > 0 ? this->ShadowMapSize[0] : 1024);
    this->EndStage();
    this->ShadowMapKey = frame.Key;
    return true;
  }
  const int width = this->ClampTextureSize(
    "the shadow map's width", this->ShadowMapSize[0] > 0 ? this->ShadowMapSize[0] : 2048, frame);
  const int height = this->ClampTextureSize(
    "the shadow map's height", this->ShadowMapSize[1] > 0 ? this->ShadowMapSize[1] : 2048, frame);
  this->BeginStage("shadow map");
  this->GetLightDepthMap()->Render(
    frame.Renderer, frame.Shadow.WorldToClip, width, height, frame.Shadow.HasBlockers);
  this->EndStage();
  this->ShadowMapKey = frame.Key;
  return true;
}

std::string vtkRayMarchedScatteringPass::GetScatteredFractionSource()
{
  return std::string(pssShadowMarch) + pssCompositeRayMarched;
}

void vtkRayMarchedScatteringPass::SetScatteredFractionUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  const pss::SceneLight& light = frame.Light;
  program->SetUniformi("pssPositional", light.IsPositional() ? 1 : 0);
  if (light.IsPositional())
  {
    const PositionalLightUniforms u = MakePositionalLightUniforms(frame);
    SetPositionalLightUniforms(program, u);
    this->BoundFaces = 0;
    for (size_t i = 0; i < frame.Faces.size() && this->Shadows; ++i)
    {
      vtkTextureObject* depth = this->GetShadowFace(int(i))->GetDepthTexture();
      depth->Activate();
      program->SetUniformi(("pssFaceDepth" + std::to_string(i)).c_str(), depth->GetTextureUnit());
      ++this->BoundFaces;
    }
    program->SetUniformi("pssSteps", this->StepCount);
    program->SetUniformi("pssShadows", this->Shadows ? 1 : 0);
    return;
  }
  if (vtkTextureObject* lightDepth = this->Shadows ? this->GetLightDepthMap()->GetDepthTexture() : nullptr)
  {
    lightDepth->Activate();
    program->SetUniformi("pssLightDepth", lightDepth->GetTextureUnit());
  }
  glm::mat4 lightEyeToClip(frame.LightEyeToClip);
  program->SetUniformMatrix4x4("pssLightEyeToClip", glm::value_ptr(lightEyeToClip));
  program->SetUniformi("pssSteps", this->StepCount);
  program->SetUniformi("pssShadows", this->Shadows ? 1 : 0);
}

void vtkRayMarchedScatteringPass::FinishComposite()
{
  for (int i = 0; i < this->BoundFaces; ++i)
  {
    this->GetShadowFace(i)->GetDepthTexture()->Deactivate();
  }
  if (this->BoundFaces > 0)
  {
    this->BoundFaces = 0;
    return;
  }
  if (this->Shadows)
  {
    this->GetLightDepthMap()->GetDepthTexture()->Deactivate();
  }
}

void vtkRayMarchedScatteringPass::ReleaseScatteringResources(vtkWindow*, bool)
{
  this->ShadowMapKey.clear();
}

void vtkRayMarchedScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepCount: " << this->StepCount << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "On" : "Off") << "\n";
  os << indent << "ShadowMapSize: " << this->ShadowMapSize[0] << " x " << this->ShadowMapSize[1]
     << "\n";
}
