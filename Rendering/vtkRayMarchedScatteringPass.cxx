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
  const int width = this->ShadowMapSize[0] > 0 ? std::min(this->ShadowMapSize[0], 16384) : 2048;
  const int height = this->ShadowMapSize[1] > 0 ? std::min(this->ShadowMapSize[1], 16384) : 2048;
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
