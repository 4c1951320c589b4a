#include "vtkPrefilteredScatteringPass.h"

#include "vtkPrefilteredLightStages.h"
#include "vtkScatteringFrameInput.h"
#include "vtkScatteringStageHost.h"
#include "vtkScatteringGL.h"

#include "vtkObjectFactory.h"
#include "vtkPrefilterSettings.h"

#include "AdaptiveQuality.h"
#include "FourierBasis.h"
#include "PrefilterSettings.h"

#include <algorithm>

vtkStandardNewMacro(vtkPrefilteredScatteringPass);

// The adaptive quality's levels are the presets.
static_assert(int(pss::QualityLevel::Fast) == vtkPrefilteredScatteringPass::QUALITY_FAST &&
    int(pss::QualityLevel::Balanced) == vtkPrefilteredScatteringPass::QUALITY_BALANCED &&
    int(pss::QualityLevel::Accurate) == vtkPrefilteredScatteringPass::QUALITY_ACCURATE,
  "QualityLevel and Qualities must agree");


vtkPrefilteredScatteringPass::vtkPrefilteredScatteringPass() = default;

vtkPrefilteredScatteringPass::~vtkPrefilteredScatteringPass() = default;

void vtkPrefilteredScatteringPass::SetSettings(const pss::PrefilterSettings& settings)
{
  if (vtkRectifiedMapSettings::CheckInto(this, settings, this->Settings))
  {
    this->Modified();
  }
  this->SetQualityToCustom();
}

void vtkPrefilteredScatteringPass::SetSettings(vtkPrefilterSettings* settings)
{
  if (!settings)
  {
    vtkErrorMacro("SetSettings: no settings given");
    return;
  }
  this->SetSettings(settings->Get());
}

void vtkPrefilteredScatteringPass::GetSettings(vtkPrefilterSettings* settings)
{
  if (!settings)
  {
    vtkErrorMacro("GetSettings: no settings given");
    return;
  }
  settings->Set(this->Settings);
}

pss::Reconstruction vtkPrefilteredScatteringPass::GetReconstruction() const
{
  const LightStages* light = this->FirstLight();
  return this->ReconstructionFor(light && light->Is(pss::RectificationKind::Parallel));
}

pss::Reconstruction vtkPrefilteredScatteringPass::ReconstructionFor(bool parallelCamera) const
{
  pss::Reconstruction how;
  const pss::PrefilterSettings& s = this->Settings;
  how.RingingSuppression = s.RingingSuppression;
  if (parallelCamera)
  {
    // The parallel camera keeps the paper's reconstruction: its affine rectification spreads
    // the depth range over the whole camera plane, and the offset and Lanczos' wider ramp
    // then leak light a long way behind blockers (docs/accuracy.md: the colonnade at 0.148
    // against 0.034 with ringing suppression). LanczosSigma there selects the paper's
    // remedy for the ripple, ringing suppression, so that the default is the paper's (and an
    // unshadowed view is exact); its rays share their row's weights (no pieces).
    how.RingingSuppression = s.RingingSuppression || s.LanczosSigma;
    return how;
  }
  how.Lanczos = s.LanczosSigma;
  how.DepthOffset = s.DepthOffset;
  how.MaximumPieces = s.MaximumPieces;
  return how;
}

void vtkPrefilteredScatteringPass::SetQuality(int quality)
{
  this->SetParameter("Quality", quality, int(QUALITY_FAST), int(QUALITY_CUSTOM), this->Quality);
  if (this->Quality <= QUALITY_ACCURATE)
  {
    // A preset's settings are its adaptive level's (AdaptiveQuality.h), each with the default
    // reconstruction (docs/accuracy.md); the epipole disc stays as set.
    if (vtkRectifiedMapSettings::CheckInto(this,
          pss::PresetSettings(pss::QualityLevel(this->Quality), this->Settings), this->Settings))
    {
      this->Modified();
    }
  }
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

vtkRectifiedScatteringPass::MapQuality vtkPrefilteredScatteringPass::LevelQuality(int level)
{
  const pss::QualitySettings s = pss::QualityLevelSettings(pss::QualityLevel(level));
  return { s.Coefficients, s.Columns, s.Rows,
    int(s.Reprojection ? pss::RectificationMode::Reprojection : pss::RectificationMode::Auto) };
}

vtkRectifiedScatteringPass::MapQuality vtkPrefilteredScatteringPass::GetMapQuality()
{
  return this->Quality == QUALITY_ADAPTIVE
    ? LevelQuality(this->L().AdaptiveLevel)
    : MapQuality{ this->Settings.Coefficients, this->Settings.ShadowMapSize[0],
        this->Settings.ShadowMapSize[1], int(this->Settings.Rectification) };
}

bool vtkPrefilteredScatteringPass::RefineMapQuality(
  const FrameInput& frame, MapQuality& quality, std::vector<float>& rowRays)
{
  LightStages& light = this->L();
  const bool adaptive = this->Quality == QUALITY_ADAPTIVE;
  if (adaptive)
  {
    // The adaptive mode (AdaptiveQuality.h): the level for what this map contains. Another
    // level renders the map again at its settings (its size, or the rectification, differ);
    // the level is kept between frames, so that happens when the scene changes, not each frame.
    this->GetStageHost().BeginStage("adaptive");
    const pss::SceneComplexity scene = this->MeasureScene(frame);
    this->GetStageHost().EndStage();
    light.ShadowEdges = scene.ShadowEdges;
    const pss::QualityLevel level = pss::ChooseQualityLevel(scene, pss::QualityLevel(light.AdaptiveLevel));
    if (int(level) != light.AdaptiveLevel)
    {
      light.AdaptiveLevel = int(level);
      quality = LevelQuality(light.AdaptiveLevel);
      if (!this->RenderRectifiedMap(frame, quality, rowRays))
      {
        return false;
      }
    }
  }
  light.Coefficients = quality.Coefficients;
  light.StoragePrecision = adaptive
    ? pss::QualityLevelSettings(pss::QualityLevel(light.AdaptiveLevel)).StoragePrecision
    : this->Settings.StoragePrecision;
  return true;
}

long long vtkPrefilteredScatteringPass::LightStages::Bytes() const
{
  return RectifiedStages::Bytes() + this->FilteredBasis.Bytes();
}

void vtkPrefilteredScatteringPass::LightStages::Release(bool contextCurrent)
{
  for (pss::gl::ComputeProgram* program : { &this->PrefilterProgram, &this->MeasureEdgesProgram })
  {
    contextCurrent ? program->Release() : program->Abandon();
  }
  for (pss::gl::StorageBuffer* buffer : { &this->RowLines, &this->RowEdges })
  {
    contextCurrent ? buffer->Release() : buffer->Abandon();
  }
  contextCurrent ? this->FilteredBasis.Release() : this->FilteredBasis.Abandon();
  RectifiedStages::Release(contextCurrent);
}

int vtkPrefilteredScatteringPass::GetFrameSampleDistance(const FrameInput& frame)
{
  const int n = this->Superclass::GetFrameSampleDistance(frame);
  return this->Quality == QUALITY_ADAPTIVE
    ? std::max(n, pss::AdaptiveSampleDistance(pss::QualityLevel(this->L().AdaptiveLevel),
                    frame.Light.IsPositional(), frame.Width, frame.Height))
    : n;
}

int vtkPrefilteredScatteringPass::GetLastFrameQualityLevel() const
{
  const LightStages* light = this->FirstLight();
  return this->Quality == QUALITY_ADAPTIVE ? (light ? light->AdaptiveLevel : QUALITY_BALANCED) : -1;
}

int vtkPrefilteredScatteringPass::GetLastFrameCoefficients() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->Coefficients : this->Settings.Coefficients;
}

double vtkPrefilteredScatteringPass::GetLastFrameShadowEdges() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->ShadowEdges : 0.0;
}

void vtkPrefilteredScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const qualities[] = { "Fast", "Balanced", "Accurate", "Adaptive", "Custom" };
  os << indent << "Quality: " << qualities[this->Quality];
  if (this->Quality == QUALITY_ADAPTIVE)
  {
    os << " (last frame: " << pss::QualityLevelName(pss::QualityLevel(this->GetLastFrameQualityLevel()))
       << ", M " << this->GetLastFrameCoefficients() << ", shadow edges per row "
       << this->GetLastFrameShadowEdges() << "; it chooses M, the precision and the map)";
  }
  os << "\n";
  os << indent << "Settings (the Fourier basis and the reconstruction):\n";
  vtkPrefilterSettings::PrintBasis(os, indent.GetNextIndent(), this->Settings);
}
