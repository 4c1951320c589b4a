#include "vtkRectifiedScatteringPass.h"
#include "vtkScatteringFrameReport.h"

#include "Rectified/RectifiedStages.h"
#include "Frame/FrameInput.h"
#include "Stages/RayMarch.h"
#include "Frame/StageHost.h"
#include "GL/GLObjects.h"

#include "vtkObjectFactory.h"
#include "vtkRectifiedMapSettings.h"

#include "EpipoleDisc.h"
#include "Rectification.h"

#include <glm/glm.hpp>

#include <cstdlib>

namespace
{
using Technique = pss::gl::LightMethod::Technique;
pss::gl::RayMarch::Settings MarchSettings(int steps, bool gradedVolumes)
{
  pss::gl::RayMarch::Settings settings;
  settings.Steps = steps;
  settings.GradedVolumes = gradedVolumes;
  return settings;
}
}

vtkRectifiedScatteringPass::vtkRectifiedScatteringPass() = default;

vtkRectifiedScatteringPass::~vtkRectifiedScatteringPass() = default;

std::string vtkRectifiedScatteringPass::RayMarchedBecause(const FrameInput& frame) const
{
  // The map's sums weight a ray by a homogeneous medium's transmittance: a height fog is
  // ray-marched through, exactly, where the method does not weight it itself (docs/physics.md,
  // "Height fog").
  if (frame.HeightFog || frame.Density)
  {
    return std::string(this->GetClassName()) + " renders a " +
      (frame.Density ? "density volume" : "height fog") +
      " for a directional light, a perspective camera and one region only";
  }
  // The rectification around a light's position assumes rays from one eye (Sec. 6.2): the
  // reference renders a parallel camera's view of these lights, at its cost.
  return frame.Light.IsPositional() && frame.Camera.Parallel
    ? std::string(this->GetClassName()) + " handles positional (spot and point) lights for "
      "perspective cameras only"
    : "";
}

pss::gl::LightMethod vtkRectifiedScatteringPass::ChooseMethod(const FrameInput&)
{
  return pss::gl::LightMethod();
}

std::unique_ptr<vtkScatteringPass::MethodState> vtkRectifiedScatteringPass::NewMethodState() const
{
  return std::make_unique<RectifiedStages>();
}

vtkRectifiedScatteringPass::RectifiedStages& vtkRectifiedScatteringPass::MapState()
{
  return static_cast<RectifiedStages&>(*this->GetMethodState());
}

const vtkRectifiedScatteringPass::RectifiedStages* vtkRectifiedScatteringPass::FirstMapState() const
{
  return static_cast<const RectifiedStages*>(this->GetMethodStateOf(0));
}

vtkRectifiedScatteringPass::MapQuality vtkRectifiedScatteringPass::GetMapQuality()
{
  const pss::RectifiedMapSettings& s = this->GetMapSettings();
  return { 16, s.ShadowMapSize[0], s.ShadowMapSize[1], int(s.Rectification) };
}

bool vtkRectifiedScatteringPass::PrepareScattering(const vtkRenderState*, const FrameInput& frame)
{
  // A light the method cannot scatter is ray-marched, as vtkRayMarchedScatteringPass does at
  // its defaults: a method switch of this light's stages.
  RectifiedStages& light = this->MapState();
  const pss::gl::Capabilities gl = pss::gl::QueryCapabilities();
  const std::string because = gl.HasComputeShaders() ? this->RayMarchedBecause(frame) : "";
  if (!gl.HasComputeShaders() || !because.empty())
  {
    if (!gl.HasComputeShaders())
    {
      this->GetStageHost().WarnOnce("OpenGL " + gl.VersionString() +
          " has no compute shaders (4.3 and later have them), which the prefilter needs: "
          "ray marching instead (vtkRayMarchedScatteringPass, 256 steps)",
        "no compute");
    }
    else
    {
      this->GetStageHost().WarnOnce(because + ": ray marching instead (vtkRayMarchedScatteringPass, 256 steps)",
        "ray marched light");
    }
    // Stage 1 and the method's choice are made again when the light can be scattered again.
    light.PrefilterKey.clear();
    light.Method = pss::gl::LightMethod::NeededMarch();
    this->GetRayMarch().Prepare(
      this->GetStageHost(), frame, MarchSettings(light.Method.MarchSteps, this->GradesVolumeShadows()));
    return true;
  }
  // Stages 1 and 2 depend on what the frame key holds only: when it did not change, their
  // textures (and the rectification they were made with, and the choice of method) are right.
  if (light.PrefilterKey.empty() || frame.Key != light.PrefilterKey)
  {
    // Graded volume shadows: the volumes' transmittance map stands for their casters.
    light.VolumeCastersSkipped =
      light.Volumes.ReplacesCasters(this->GetStageHost(), frame, this->GradesVolumeShadows());
    MapQuality quality = this->GetMapQuality();
    std::vector<float> rowRays;
    if (!this->RenderRectifiedMap(frame, quality, rowRays) ||
      !this->RefineMapQuality(frame, quality, rowRays))
    {
      return false;
    }
    light.Method = this->ChooseMethod(frame);
    if (light.Method.ByChoice)
    {
      light.PrefilterKey = frame.Key; // stage 2 is not needed
    }
    else
    {
      // A plan weighs what each method does beyond stage 1: stage 2 (timed by ProcessRows),
      // the march's own shadow maps below, and the composites (timed in its frame only).
      if (!this->FinishRows(frame, rowRays))
      {
        return false;
      }
    }
  }
  if (light.Method.Draws(Technique::RayMarch) && !light.Method.ByChoice)
  {
    light.Method.Drawn = Technique::Own; // a plan's candidate, whose frame kept none
  }
  // The epipole disc (EpipoleDisc.h) where the light's axis comes within its radius of the
  // view (the reprojection's), for this frame's settings.
  light.EpipoleDisc = light.Rectification &&
    pss::EpipoleDiscOnScreen(light.Rectification->RayForm(light.ShadowMapSize[0]).EpipoleAngle,
      glm::radians(this->GetMapSettings().EpipoleDiscRadius));
  const auto maps = [&] {
    this->GetRayMarch().Prepare(
      this->GetStageHost(), frame, MarchSettings(light.Method.MarchSteps, this->GradesVolumeShadows()));
  };
  if (light.Method.Times(Technique::RayMarch))
  {
    // Timed the second time, as stage 2 is: the first renders through new shaders.
    maps();
    this->GetRayMarch().Invalidate();
    light.PlanMarchMapsSeconds = pss::gl::FinishedSeconds(maps);
  }
  else if (light.Method.Draws(Technique::RayMarch))
  {
    maps();
  }
  return true;
}

bool vtkRectifiedScatteringPass::FinishRows(const FrameInput& frame, const std::vector<float>& rowRays)
{
  // The composite reads each row's reference form: its pieces (pssFractionInPieces, and
  // around a positional light pssPrefixSums).
  RectifiedStages& light = this->MapState();
  if (!light.RowFormsTexture)
  {
    light.RowFormsTexture = vtkSmartPointer<vtkTextureObject>::New();
    light.RowFormsTexture->SetContext(this->GetStageHost().Context());
  }
  light.RowFormsTexture->Create2DFromRaw(light.ShadowMapSize[1], 1, 4, VTK_FLOAT,
    const_cast<float*>(rowRays.data()));
  this->GetStageHost().BeginStage(this->RowStageName());
  const bool processed = this->ProcessRows(frame);
  this->GetStageHost().EndStage();
  if (!processed)
  {
    return false;
  }
  light.PrefilterKey = frame.Key;
  ++light.PrefilterCount;
  return true;
}

std::string vtkRectifiedScatteringPass::GetCompositeDefines()
{
  return this->MapState().Method.Draws(Technique::RayMarch) ? std::string() : this->GetRowCompositeDefines();
}

std::string vtkRectifiedScatteringPass::GetScatteredFractionSource()
{
  return this->MapState().Method.Draws(Technique::RayMarch) ? this->GetRayMarch().GradedSource()
                                                           : this->GetRowCompositeSource();
}

void vtkRectifiedScatteringPass::SetScatteredFractionUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  if (this->MapState().Method.Draws(Technique::RayMarch))
  {
    this->GetRayMarch().SetUniforms(
      program, frame, MarchSettings(this->MapState().Method.MarchSteps, this->GradesVolumeShadows()));
  }
  else
  {
    this->SetRowCompositeUniforms(program, frame);
  }
}

void vtkRectifiedScatteringPass::FinishComposite()
{
  if (this->MapState().Method.Draws(Technique::RayMarch))
  {
    this->GetRayMarch().Finish();
  }
  else
  {
    this->FinishRowComposite();
  }
}

long long vtkRectifiedScatteringPass::RectifiedStages::Bytes() const
{
  return (this->RectifiedShadowMap ? 4LL * this->ShadowMapSize[0] * this->ShadowMapSize[1] : 0LL) +
    this->Volumes.Bytes();
}

void vtkRectifiedScatteringPass::RectifiedStages::Release(bool contextCurrent)
{
  this->RectifiedShadowMap = nullptr; // these two free themselves through their resource callbacks
  this->RowFormsTexture = nullptr;
  for (pss::gl::ComputeProgram* program : { &this->RectifyProgram, &this->RectifyPositionalProgram })
  {
    contextCurrent ? program->Release() : program->Abandon();
  }
  contextCurrent ? this->RowRays.Release() : this->RowRays.Abandon();
  this->Volumes.Release();
  this->PrefilterKey.clear();
}

void vtkRectifiedScatteringPass::ReportFrame(vtkScatteringFrameReport* report)
{
  const RectifiedStages* light = this->FirstMapState();
  if (!light)
  {
    return;
  }
  report->Linear = light->Is(pss::RectificationKind::Linear);
  report->Parallel = light->Is(pss::RectificationKind::Parallel);
  report->Positional = light->Is(pss::RectificationKind::Positional);
  report->EpipoleDisc = light->EpipoleDisc;
  report->RayMarched = light->Method.Draws(Technique::RayMarch);
  report->ShadowMapSize[0] = light->ShadowMapSize[0];
  report->ShadowMapSize[1] = light->ShadowMapSize[1];
  report->PrefilterCount = light->PrefilterCount;
}

const pss::Rectification* vtkRectifiedScatteringPass::GetLastRectification() const
{
  const RectifiedStages* light = this->FirstMapState();
  return light ? light->Rectification.get() : nullptr;
}

const pss::LightTransmittanceMap* vtkRectifiedScatteringPass::GetVolumeTransmittance() const
{
  const RectifiedStages* light = this->FirstMapState();
  return light ? light->Volumes.Light() : nullptr;
}

const std::vector<double>& vtkRectifiedScatteringPass::GetRowTexelDistanceForms() const
{
  static const std::vector<double> none;
  const RectifiedStages* light = this->FirstMapState();
  return light ? light->RowForms : none;
}

void vtkRectifiedScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Settings (the rectified map):\n";
  vtkRectifiedMapSettings::PrintMap(os, indent.GetNextIndent(), this->GetMapSettings());
}
