#include "vtkRayMarchedScatteringPass.h"

#include "Stages/RayMarch.h"
#include "Frame/StageHost.h"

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

namespace
{
pss::gl::RayMarch::Settings SettingsOf(vtkRayMarchedScatteringPass* pass, bool gradedVolumes)
{
  pss::gl::RayMarch::Settings settings;
  settings.Steps = pass->GetStepCount();
  settings.Shadows = pass->GetShadows();
  settings.ShadowMapSize[0] = pass->GetShadowMapSize()[0];
  settings.ShadowMapSize[1] = pass->GetShadowMapSize()[1];
  settings.GradedVolumes = gradedVolumes;
  return settings;
}
}

bool vtkRayMarchedScatteringPass::PrepareScattering(const vtkRenderState*, const FrameInput& frame)
{
  this->GetRayMarch().Prepare(this->GetStageHost(), frame, SettingsOf(this, this->GradesVolumeShadows()));
  return true;
}

std::string vtkRayMarchedScatteringPass::GetScatteredFractionSource()
{
  return this->GetRayMarch().GradedSource();
}

void vtkRayMarchedScatteringPass::SetScatteredFractionUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  this->GetRayMarch().SetUniforms(program, frame, SettingsOf(this, this->GradesVolumeShadows()));
}

void vtkRayMarchedScatteringPass::FinishComposite()
{
  this->GetRayMarch().Finish();
}

void vtkRayMarchedScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepCount: " << this->StepCount << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "On" : "Off") << "\n";
  os << indent << "ShadowMapSize: " << this->ShadowMapSize[0] << " x " << this->ShadowMapSize[1]
     << "\n";
}
