#include "vtkRayMarchedScatteringPass.h"

#include "vtkScatteringRayMarch.h"
#include "vtkScatteringStageHost.h"

#include "vtkMultiProcessController.h"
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
bool Parallel(vtkScatteringPass* pass)
{
  return pass->GetController() && pass->GetController()->GetNumberOfProcesses() > 1;
}

pss::gl::RayMarch::Settings SettingsOf(vtkRayMarchedScatteringPass* pass)
{
  pss::gl::RayMarch::Settings settings;
  settings.Steps = pass->GetStepCount();
  settings.Shadows = pass->GetShadows();
  settings.ShadowMapSize[0] = pass->GetShadowMapSize()[0];
  settings.ShadowMapSize[1] = pass->GetShadowMapSize()[1];
  settings.GradedVolumes = pass->GetVolumeShadowMode() == vtkScatteringPass::VOLUME_SHADOWS_GRADED &&
    pass->GetVolumeShadowThreshold() > 0.0 && !Parallel(pass);
  return settings;
}
}

bool vtkRayMarchedScatteringPass::PrepareScattering(const vtkRenderState*, const FrameInput& frame)
{
  if (this->VolumeShadowMode == VOLUME_SHADOWS_GRADED && Parallel(this))
  {
    // Each rank holds a piece of the volumes: their maps would need a product over the ranks.
    this->GetStageHost().WarnOnce("graded volume shadows are made in serial views only so far: "
                                  "in parallel the volumes cast VolumeShadowThreshold's binary shadow",
      "graded parallel");
  }
  this->GetRayMarch().Prepare(this->GetStageHost(), frame, SettingsOf(this));
  return true;
}

std::string vtkRayMarchedScatteringPass::GetScatteredFractionSource()
{
  return this->GetRayMarch().GradedSource();
}

void vtkRayMarchedScatteringPass::SetScatteredFractionUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  this->GetRayMarch().SetUniforms(program, frame, SettingsOf(this));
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
