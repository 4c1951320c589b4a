#include "vtkPrefilteredScatteringPass.h"

#include "vtkPrefilteredLightStages.h"
#include "vtkScatteringFrameInput.h"
#include "vtkScatteringGL.h"

#include "vtkObjectFactory.h"

#include "AdaptiveQuality.h"
#include "FourierBasis.h"

vtkStandardNewMacro(vtkPrefilteredScatteringPass);

// The adaptive mode's levels are the presets.
static_assert(int(pss::QualityLevel::Fast) == vtkPrefilteredScatteringPass::PRESET_FAST &&
    int(pss::QualityLevel::Balanced) == vtkPrefilteredScatteringPass::PRESET_BALANCED &&
    int(pss::QualityLevel::Accurate) == vtkPrefilteredScatteringPass::PRESET_ACCURATE,
  "QualityLevel and Presets must agree");


vtkPrefilteredScatteringPass::vtkPrefilteredScatteringPass() = default;

vtkPrefilteredScatteringPass::~vtkPrefilteredScatteringPass() = default;

void vtkPrefilteredScatteringPass::SetNumberOfCoefficients(int m)
{
  if (!pss::IsSupportedCoefficientCount(m))
  {
    vtkErrorMacro("NumberOfCoefficients must be 8, 16, 32 or 64, not " << m);
    return;
  }
  if (m != this->NumberOfCoefficients)
  {
    this->NumberOfCoefficients = m;
    this->Modified();
  }
}

void vtkPrefilteredScatteringPass::SetStoragePrecision(int bits)
{
  if (bits != 8 && bits != 16 && bits != 32)
  {
    vtkErrorMacro("StoragePrecision must be 8, 16 or 32 bits, not " << bits);
    return;
  }
  if (bits != this->StoragePrecision)
  {
    this->StoragePrecision = bits;
    this->Modified();
  }
}

void vtkPrefilteredScatteringPass::SetShadowMapSize(int columns, int rows)
{
  this->SetParameter("ShadowMapSize[0]", columns, 0, 8192, this->ShadowMapSize[0]);
  this->SetParameter("ShadowMapSize[1]", rows, 0, 8192, this->ShadowMapSize[1]);
}

void vtkPrefilteredScatteringPass::SetNumberOfRegions(int regions)
{
  this->SetParameter("NumberOfRegions", regions, 1, 3, this->NumberOfRegions);
}

void vtkPrefilteredScatteringPass::SetDepthOffset(double offset)
{
  this->SetParameter("DepthOffset", offset, 0.0, 2.0, this->DepthOffset);
}

void vtkPrefilteredScatteringPass::SetMaximumPieces(int pieces)
{
  this->SetParameter("MaximumPieces", pieces, 1, 16, this->MaximumPieces);
}

pss::Reconstruction vtkPrefilteredScatteringPass::GetReconstruction() const
{
  const LightStages* light = this->FirstLight();
  return this->ReconstructionFor(light && light->Parallel);
}

pss::Reconstruction vtkPrefilteredScatteringPass::ReconstructionFor(bool parallelCamera) const
{
  pss::Reconstruction how;
  how.RingingSuppression = this->RingingSuppression;
  if (parallelCamera)
  {
    // The parallel camera keeps the paper's reconstruction: its affine rectification spreads
    // the depth range over the whole camera plane, and the offset and Lanczos' wider ramp
    // then leak light a long way behind blockers (docs/accuracy.md: the colonnade at 0.148
    // against 0.034 with ringing suppression). LanczosSigma there selects the paper's
    // remedy for the ripple, ringing suppression, so that the default is the paper's (and an
    // unshadowed view is exact); its rays share their row's weights (no pieces).
    how.RingingSuppression = this->RingingSuppression || this->LanczosSigma;
    return how;
  }
  how.Lanczos = this->LanczosSigma;
  how.DepthOffset = this->DepthOffset;
  how.MaximumPieces = this->MaximumPieces;
  return how;
}

void vtkPrefilteredScatteringPass::SetEpipoleDiscRadius(double degrees)
{
  this->SetParameter("EpipoleDiscRadius", degrees, 0.0, 20.0, this->EpipoleDiscRadius);
}

void vtkPrefilteredScatteringPass::SetEpipoleDiscSteps(int steps)
{
  this->SetParameter("EpipoleDiscSteps", steps, 8, 1024, this->EpipoleDiscSteps);
}

void vtkPrefilteredScatteringPass::SetRectification(int mode)
{
  this->SetParameter("Rectification", mode, int(RECTIFICATION_AUTO),
    int(RECTIFICATION_REPROJECTION), this->Rectification);
}

void vtkPrefilteredScatteringPass::ApplyPreset(int preset)
{
  if (preset != PRESET_FAST && preset != PRESET_BALANCED && preset != PRESET_ACCURATE)
  {
    vtkErrorMacro("unknown preset " << preset << " (PRESET_FAST, PRESET_BALANCED, PRESET_ACCURATE)");
    return;
  }
  // Every preset reconstructs the visibility the same way (the defaults: docs/accuracy.md).
  this->SetRingingSuppression(false);
  this->SetLanczosSigma(true);
  this->SetDepthOffset(0.375);
  this->SetMaximumPieces(8);
  this->SetNumberOfRegions(1);
  // The adaptive mode's levels are the presets (AdaptiveQuality.h).
  const FrameQuality q = LevelQuality(preset);
  this->SetNumberOfCoefficients(q.Coefficients);
  this->SetStoragePrecision(q.StoragePrecision);
  this->SetShadowMapSize(q.Columns, q.Rows);
  this->SetRectification(q.Rectification);
  this->SetQualityModeToFixed();
}

void vtkPrefilteredScatteringPass::SetQualityMode(int mode)
{
  this->SetParameter("QualityMode", mode, int(QUALITY_FIXED), int(QUALITY_ADAPTIVE), this->QualityMode);
}

std::unique_ptr<vtkScatteringPass::MethodState> vtkPrefilteredScatteringPass::NewMethodState() const
{
  return std::make_unique<LightStages>();
}

vtkPrefilteredScatteringPass::LightStages& vtkPrefilteredScatteringPass::L()
{
  return static_cast<LightStages&>(*this->GetMethodState());
}

const vtkPrefilteredScatteringPass::LightStages* vtkPrefilteredScatteringPass::FirstLight() const
{
  return static_cast<const LightStages*>(this->GetMethodStateOf(0));
}

std::string vtkPrefilteredScatteringPass::RayMarchedBecause(const FrameInput& frame) const
{
  // The rectification around a light's position assumes rays from one eye (Sec. 6.2): the
  // reference renders a parallel camera's view of these lights, at its cost.
  return frame.Light.IsPositional() && frame.Camera.Parallel
    ? "the prefiltered method handles positional (spot and point) lights for perspective "
      "cameras only"
    : "";
}

bool vtkPrefilteredScatteringPass::PrepareScattering(const vtkRenderState*, const FrameInput& frame)
{
  // A light the method cannot scatter is ray-marched, as vtkRayMarchedScatteringPass does at
  // its defaults: a method switch of this light's stages.
  const pss::gl::Capabilities gl = pss::gl::QueryCapabilities();
  const std::string because = gl.HasComputeShaders() ? this->RayMarchedBecause(frame) : "";
  this->L().RayMarched = !gl.HasComputeShaders() || !because.empty();
  if (this->L().RayMarched)
  {
    if (!gl.HasComputeShaders())
    {
      this->WarnOnce("OpenGL " + gl.VersionString() +
          " has no compute shaders (4.3 and later have them), which the prefilter needs: "
          "ray marching instead (vtkRayMarchedScatteringPass, 256 steps)",
        "no compute");
    }
    else
    {
      this->WarnOnce(because + ": ray marching instead (vtkRayMarchedScatteringPass, 256 steps)",
        "ray marched light");
    }
    return this->PrepareRayMarch(frame, StandInRayMarch());
  }
  // Stages 1 and 2 depend on what the frame key holds only: when it did not change, the
  // filtered-basis textures (and the rectification they were made with) are still right.
  if (!this->L().PrefilterKey.empty() && frame.Key == this->L().PrefilterKey)
  {
    return true;
  }
  const bool adaptive = this->QualityMode == QUALITY_ADAPTIVE;
  FrameQuality quality = adaptive ? this->LevelQuality(this->L().AdaptiveLevel) : this->FixedQuality();
  std::vector<float> rowRays;
  if (!this->RenderRectifiedMap(frame, quality, rowRays))
  {
    return false;
  }
  if (adaptive)
  {
    // The adaptive mode (AdaptiveQuality.h): the level for what this map contains. Another
    // level renders the map again at its settings (its size, or the rectification, differ);
    // the level is kept between frames, so that happens when the scene changes, not each frame.
    this->BeginStage("adaptive");
    const pss::SceneComplexity scene = this->MeasureScene(frame, rowRays);
    this->EndStage();
    this->L().ShadowEdges = scene.ShadowEdges;
    const pss::QualityLevel level =
      pss::ChooseQualityLevel(scene, pss::QualityLevel(this->L().AdaptiveLevel));
    if (int(level) != this->L().AdaptiveLevel)
    {
      this->L().AdaptiveLevel = int(level);
      quality = this->LevelQuality(this->L().AdaptiveLevel);
      if (!this->RenderRectifiedMap(frame, quality, rowRays))
      {
        return false;
      }
    }
  }
  this->L().Coefficients = quality.Coefficients;
  this->L().StoragePrecision = quality.StoragePrecision;
  return this->FinishPrefilter(frame, rowRays);
}

vtkPrefilteredScatteringPass::FrameQuality vtkPrefilteredScatteringPass::FixedQuality() const
{
  return { this->NumberOfCoefficients, this->StoragePrecision, this->ShadowMapSize[0],
    this->ShadowMapSize[1], this->Rectification };
}

vtkPrefilteredScatteringPass::FrameQuality vtkPrefilteredScatteringPass::LevelQuality(int level)
{
  const pss::QualitySettings s = pss::QualityLevelSettings(pss::QualityLevel(level));
  return { s.Coefficients, s.StoragePrecision, s.Columns, s.Rows,
    s.Reprojection ? RECTIFICATION_REPROJECTION : RECTIFICATION_AUTO };
}

long long vtkPrefilteredScatteringPass::LightStages::Bytes() const
{
  return this->FilteredBasis.Bytes() +
    (this->RectifiedShadowMap ? 4LL * this->ShadowMapSize[0] * this->ShadowMapSize[1] : 0LL);
}

void vtkPrefilteredScatteringPass::LightStages::Release(bool contextCurrent)
{
  this->RectifiedShadowMap = nullptr; // these two free themselves through their resource callbacks
  this->RowFormsTexture = nullptr;
  for (pss::gl::ComputeProgram* program : { &this->RectifyProgram, &this->RectifyPositionalProgram,
         &this->PrefilterProgram, &this->MeasureEdgesProgram })
  {
    contextCurrent ? program->Release() : program->Abandon();
  }
  for (pss::gl::StorageBuffer* buffer : { &this->RowRays, &this->RowLines, &this->RowEdges })
  {
    contextCurrent ? buffer->Release() : buffer->Abandon();
  }
  contextCurrent ? this->FilteredBasis.Release() : this->FilteredBasis.Abandon();
  this->PrefilterKey.clear();
}

int vtkPrefilteredScatteringPass::GetLastFrameQualityLevel() const
{
  const LightStages* light = this->FirstLight();
  return this->QualityMode == QUALITY_ADAPTIVE ? (light ? light->AdaptiveLevel : PRESET_BALANCED) : -1;
}

int vtkPrefilteredScatteringPass::GetLastFrameCoefficients() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->Coefficients : this->NumberOfCoefficients;
}

double vtkPrefilteredScatteringPass::GetLastFrameShadowEdges() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->ShadowEdges : 0.0;
}

bool vtkPrefilteredScatteringPass::GetLastFrameLinear() const
{
  const LightStages* light = this->FirstLight();
  return light && light->Linear;
}

bool vtkPrefilteredScatteringPass::GetLastFrameParallel() const
{
  const LightStages* light = this->FirstLight();
  return light && light->Parallel;
}

bool vtkPrefilteredScatteringPass::GetLastFrameEpipoleDisc() const
{
  const LightStages* light = this->FirstLight();
  return light && light->EpipoleDisc;
}

bool vtkPrefilteredScatteringPass::GetLastFramePositional() const
{
  const LightStages* light = this->FirstLight();
  return light && light->Positional;
}

bool vtkPrefilteredScatteringPass::GetLastFrameRayMarched() const
{
  const LightStages* light = this->FirstLight();
  return light && light->RayMarched;
}

int* vtkPrefilteredScatteringPass::GetLastShadowMapSize()
{
  static int none[2] = { 0, 0 };
  const LightStages* light = this->FirstLight();
  return light ? const_cast<int*>(light->ShadowMapSize) : none;
}

int vtkPrefilteredScatteringPass::GetPrefilterCount() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->PrefilterCount : 0;
}

const pss::Rectification* vtkPrefilteredScatteringPass::GetLastRectification() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->Rectification.get() : nullptr;
}

const std::vector<double>& vtkPrefilteredScatteringPass::GetRowTexelDistanceForms() const
{
  static const std::vector<double> none;
  const LightStages* light = this->FirstLight();
  return light ? light->RowForms : none;
}

void vtkPrefilteredScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "QualityMode: " << (this->QualityMode == QUALITY_ADAPTIVE ? "Adaptive" : "Fixed");
  if (this->QualityMode == QUALITY_ADAPTIVE)
  {
    os << " (last frame: " << pss::QualityLevelName(pss::QualityLevel(this->GetLastFrameQualityLevel()))
       << ", M " << this->GetLastFrameCoefficients() << ", shadow edges per row "
       << this->GetLastFrameShadowEdges() << "; the parameters below apply in Fixed mode)";
  }
  os << "\n";
  os << indent << "NumberOfCoefficients: " << this->NumberOfCoefficients << "\n";
  os << indent << "ShadowMapSize: " << this->ShadowMapSize[0] << " x " << this->ShadowMapSize[1]
     << (this->ShadowMapSize[0] <= 0 || this->ShadowMapSize[1] <= 0 ? " (0: from the screen)" : "")
     << "\n";
  os << indent << "StoragePrecision: " << this->StoragePrecision << " bit\n";
  os << indent << "NumberOfRegions: " << this->NumberOfRegions << "\n";
  os << indent << "RingingSuppression: " << (this->RingingSuppression ? "On" : "Off") << "\n";
  os << indent << "Rectification: "
     << (this->Rectification == RECTIFICATION_AUTO ? "Auto"
                                                     : this->Rectification == RECTIFICATION_LINEAR ? "Linear"
                                                                                                  : "Reprojection")
     << (this->GetLastFrameParallel() ? " (last frame: parallel camera)"
          : this->GetLastFrameLinear() ? " (last frame: linear)"
                                  : " (last frame: reprojection)")
     << "\n";
  os << indent << "DepthOffset: " << this->DepthOffset << " / M\n";
  os << indent << "LanczosSigma: " << (this->LanczosSigma ? "On" : "Off") << "\n";
  os << indent << "MaximumPieces: " << this->MaximumPieces << "\n";
  os << indent << "EpipoleDiscRadius: " << this->EpipoleDiscRadius << " deg ("
     << this->EpipoleDiscSteps << " steps; last frame: "
     << (this->GetLastFrameEpipoleDisc() ? "on screen" : "not used") << ")\n";
  os << indent << "LastFrameRayMarched: " << (this->GetLastFrameRayMarched() ? "yes" : "no")
     << "\n";
  os << indent << "LastShadowMapSize: " << this->GetLastShadowMapSize()[0] << " x "
     << this->GetLastShadowMapSize()[1] << "\n";
}
