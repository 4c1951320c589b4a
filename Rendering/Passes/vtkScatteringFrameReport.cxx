#include "vtkScatteringFrameReport.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkScatteringFrameReport);

void vtkScatteringFrameReport::Clear()
{
  this->ShadowMapSize[0] = this->ShadowMapSize[1] = 0;
  this->Scattered = this->RayMarched = this->Linear = this->Parallel = this->Positional = false;
  this->EpipoleDisc = this->MinMax = false;
  this->LightCount = this->PrefilterCount = this->Coefficients = this->TimedMarchSteps = 0;
  this->EffectiveExtinction = this->ScaleHeight = this->ShadowEdges = this->MarchSpeedup = 0.0;
  this->ImageSampleDistance = 1;
  this->QualityLevel = -1;
  this->Stages.clear();
  this->StageTimerKind.clear();
}

const char* vtkScatteringFrameReport::GetStageName(int i) const
{
  return i >= 0 && i < this->GetNumberOfStages() ? this->Stages[i].Name.c_str() : nullptr;
}

double vtkScatteringFrameReport::GetStageMilliseconds(int i) const
{
  return i >= 0 && i < this->GetNumberOfStages() ? this->Stages[i].Milliseconds : 0.0;
}

double vtkScatteringFrameReport::GetStageWallMilliseconds(int i) const
{
  return i >= 0 && i < this->GetNumberOfStages() ? this->Stages[i].WallMilliseconds : 0.0;
}

double vtkScatteringFrameReport::GetStageQueryMilliseconds(int i) const
{
  return i >= 0 && i < this->GetNumberOfStages() ? this->Stages[i].QueryMilliseconds : 0.0;
}

void vtkScatteringFrameReport::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto yes = [](bool b) { return b ? "yes" : "no"; };
  os << indent << "Scattered: " << yes(this->Scattered) << "\n";
  os << indent << "LightCount: " << this->LightCount << "\n";
  os << indent << "EffectiveExtinction: " << this->EffectiveExtinction << "\n";
  os << indent << "ScaleHeight: " << this->ScaleHeight << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "RayMarched: " << yes(this->RayMarched) << "\n";
  os << indent << "Linear: " << yes(this->Linear) << ", Parallel: " << yes(this->Parallel)
     << ", Positional: " << yes(this->Positional) << "\n";
  os << indent << "EpipoleDisc: " << yes(this->EpipoleDisc) << "\n";
  os << indent << "ShadowMapSize: " << this->ShadowMapSize[0] << " x " << this->ShadowMapSize[1]
     << "\n";
  os << indent << "PrefilterCount: " << this->PrefilterCount << "\n";
  os << indent << "QualityLevel: " << this->QualityLevel << "\n";
  os << indent << "Coefficients: " << this->Coefficients << "\n";
  os << indent << "ShadowEdges: " << this->ShadowEdges << "\n";
  os << indent << "MinMax: " << yes(this->MinMax) << "\n";
  os << indent << "MarchSpeedup: " << this->MarchSpeedup << " (" << this->TimedMarchSteps
     << " march steps)\n";
  os << indent << "Stages (" << this->StageTimerKind << "):\n";
  for (const Stage& stage : this->Stages)
  {
    os << indent.GetNextIndent() << stage.Name << ": " << stage.Milliseconds << " ms\n";
  }
}
