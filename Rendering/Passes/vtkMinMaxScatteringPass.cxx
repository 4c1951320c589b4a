#include "vtkMinMaxScatteringPass.h"

#include "MinMax/MinMaxTrees.h"
#include "vtkRectifiedMapSettings.h"
#include "Rectified/RectifiedStages.h"
#include "Frame/FrameInput.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMinMaxScatteringPass);

/// One light's stages: the rectified map of stage 1 and its rows' min-max trees.
struct vtkMinMaxScatteringPass::MinMaxStages : vtkRectifiedScatteringPass::RectifiedStages
{
  pss::gl::MinMaxTrees Trees;

  long long Bytes() const override { return RectifiedStages::Bytes() + this->Trees.Bytes(); }
  void Release(bool contextCurrent) override
  {
    this->Trees.Release(contextCurrent);
    RectifiedStages::Release(contextCurrent);
  }
};

std::unique_ptr<vtkScatteringPass::MethodState> vtkMinMaxScatteringPass::NewMethodState() const
{
  return std::make_unique<MinMaxStages>();
}

vtkMinMaxScatteringPass::MinMaxStages& vtkMinMaxScatteringPass::Tree()
{
  return static_cast<MinMaxStages&>(this->MapState());
}

vtkMinMaxScatteringPass::vtkMinMaxScatteringPass() = default;

vtkMinMaxScatteringPass::~vtkMinMaxScatteringPass() = default;

void vtkMinMaxScatteringPass::SetSettings(const pss::RectifiedMapSettings& settings)
{
  if (vtkRectifiedMapSettings::CheckInto(this, settings, this->Settings))
  {
    this->Modified();
  }
}

void vtkMinMaxScatteringPass::SetSettings(vtkRectifiedMapSettings* settings)
{
  if (!settings)
  {
    vtkErrorMacro("SetSettings: no settings given");
    return;
  }
  this->SetSettings(settings->Get());
}

void vtkMinMaxScatteringPass::GetSettings(vtkRectifiedMapSettings* settings)
{
  if (!settings)
  {
    vtkErrorMacro("GetSettings: no settings given");
    return;
  }
  settings->Set(this->Settings);
}

std::string vtkMinMaxScatteringPass::RayMarchedBecause(const FrameInput& frame) const
{
  if (frame.Density)
  {
    return "the min-max pass does not render a density volume medium (it sums whole lit "
           "intervals of a homogeneous medium)";
  }
  if (frame.HeightFog)
  {
    return "the min-max pass does not render a height fog (it sums whole lit intervals of a "
           "homogeneous medium)";
  }
  if (frame.Light.IsPositional())
  {
    return "the min-max pass handles directional lights only (a spot's or point light's "
           "falloff varies along each interval it sums)";
  }
  if (frame.Light.HasPattern())
  {
    return "the min-max pass does not project light textures (the pattern varies along each "
           "interval it sums)";
  }
  return "";
}

bool vtkMinMaxScatteringPass::ProcessRows(const FrameInput&)
{
  MinMaxStages& light = this->Tree();
  return light.Trees.Build(this->GetStageHost(), light.Map(this->GetShadowMaps()),
    light.ShadowMapSize[0], light.ShadowMapSize[1]);
}

std::string vtkMinMaxScatteringPass::GetRowCompositeDefines()
{
  // The march reads the rectified map directly: no Fourier settings enter its program.
  return this->GetRectificationKindDefine();
}

std::string vtkMinMaxScatteringPass::GetRowCompositeSource()
{
  return this->GetRectifiedRayDefines() + pss::gl::MinMaxTrees::Source(this->OutputMode == OUTPUT_HIERARCHY_STEPS);
}

void vtkMinMaxScatteringPass::SetRowCompositeUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  this->SetRectifiedRayUniforms(program, frame);
  this->Tree().Trees.SetUniforms(program);
}

void vtkMinMaxScatteringPass::FinishRowComposite()
{
  this->Tree().Trees.Finish();
  this->FinishRectifiedRay();
}

bool vtkMinMaxScatteringPass::ReadMinMaxHierarchy(pss::MinMaxHierarchy& out)
{
  const auto* first = static_cast<const MinMaxStages*>(this->FirstMapState());
  if (!first || !first->Trees.Read(out))
  {
    vtkErrorMacro("no min-max mipmap: render a frame with scattering first");
    return false;
  }
  return true;
}

void vtkMinMaxScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
