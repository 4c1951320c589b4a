#include "vtkRayMarchedScatteringPass.h"

#include "vtkLightDepthMap.h"
#include "vtkScatteringFrameInput.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "pssCompositeRayMarched.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

vtkStandardNewMacro(vtkRayMarchedScatteringPass);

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
  if (frame.Key == this->ShadowMapKey && this->GetLightDepthMap()->GetDepthTexture())
  {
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
  return pssCompositeRayMarched;
}

void vtkRayMarchedScatteringPass::SetScatteredFractionUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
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
  if (this->Shadows)
  {
    this->GetLightDepthMap()->GetDepthTexture()->Deactivate();
  }
}

void vtkRayMarchedScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepCount: " << this->StepCount << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "On" : "Off") << "\n";
  os << indent << "ShadowMapSize: " << this->ShadowMapSize[0] << " x " << this->ShadowMapSize[1]
     << "\n";
}
