#include "vtkRayMarchedScatteringPass.h"

#include "vtkObjectFactory.h"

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

vtkScatteringPass::RayMarchSettings vtkRayMarchedScatteringPass::GetSettings() const
{
  RayMarchSettings settings;
  settings.Steps = this->StepCount;
  settings.Shadows = this->Shadows;
  settings.ShadowMapSize[0] = this->ShadowMapSize[0];
  settings.ShadowMapSize[1] = this->ShadowMapSize[1];
  return settings;
}

bool vtkRayMarchedScatteringPass::PrepareScattering(const vtkRenderState*, const FrameInput& frame)
{
  return this->PrepareRayMarch(frame, this->GetSettings());
}

std::string vtkRayMarchedScatteringPass::GetScatteredFractionSource()
{
  return GetRayMarchSource();
}

void vtkRayMarchedScatteringPass::SetScatteredFractionUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  this->SetRayMarchUniforms(program, frame, this->GetSettings());
}

void vtkRayMarchedScatteringPass::FinishComposite()
{
  this->FinishRayMarch();
}

void vtkRayMarchedScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepCount: " << this->StepCount << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "On" : "Off") << "\n";
  os << indent << "ShadowMapSize: " << this->ShadowMapSize[0] << " x " << this->ShadowMapSize[1]
     << "\n";
}
