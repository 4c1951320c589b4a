#include "vtkPrefilteredScatteringPass.h"
#include "vtkScatteringFrameReport.h"

#include "Prefiltered/PrefilteredLightStages.h"
#include "Frame/FrameInput.h"
#include "Frame/MethodState.h"
#include "Frame/StageHost.h"
#include "GL/GLObjects.h"

#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPrefilterSettings.h"

#include "AdaptiveQuality.h"
#include "FourierBasis.h"
#include "PrefilterSettings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

vtkStandardNewMacro(vtkPrefilteredScatteringPass);

// The adaptive quality's levels are the presets.
static_assert(int(pss::QualityLevel::Fast) == vtkPrefilteredScatteringPass::QUALITY_FAST &&
    int(pss::QualityLevel::Balanced) == vtkPrefilteredScatteringPass::QUALITY_BALANCED &&
    int(pss::QualityLevel::Accurate) == vtkPrefilteredScatteringPass::QUALITY_ACCURATE,
  "QualityLevel and Qualities must agree");


struct vtkPrefilteredScatteringPass::MethodPlans
{
  /// (width, height, level, light type) -> prefiltered seconds over marched seconds.
  std::map<std::array<int, 4>, double> Speedups;
};

vtkPrefilteredScatteringPass::vtkPrefilteredScatteringPass()
  : Plans(new MethodPlans)
{
}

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
    const pss::QualityLevel current = pss::QualityLevel(light.AdaptiveLevel);
    const pss::QualityLevel level = pss::ChooseQualityLevel(scene, current);
    if (level == current)
    {
      light.Refused = pss::RefusedLevelChange();
    }
    else if (!light.Refused.Refuses(current, level, scene.ShadowEdges))
    {
      // The new level's map must ask for it too (pss::SettleQualityLevel); a change either
      // map refuses is remembered, so that the next frames render the map once.
      quality = LevelQuality(int(level));
      if (!this->RenderRectifiedMap(frame, quality, rowRays))
      {
        return false;
      }
      this->GetStageHost().BeginStage("adaptive");
      const pss::SceneComplexity again = this->MeasureScene(frame);
      this->GetStageHost().EndStage();
      const pss::QualityLevel asked = pss::ChooseQualityLevel(again, level);
      const pss::QualityLevel settled = pss::SettleQualityLevel(current, level, asked);
      light.AdaptiveLevel = int(settled);
      if (settled == level)
      {
        light.ShadowEdges = again.ShadowEdges;
        light.Refused = asked == level ? pss::RefusedLevelChange()
                                       : pss::RefusedLevelChange{ int(level), int(asked), again.ShadowEdges };
      }
      else
      {
        light.Refused = { int(current), int(level), scene.ShadowEdges };
        quality = LevelQuality(light.AdaptiveLevel);
        if (!this->RenderRectifiedMap(frame, quality, rowRays))
        {
          return false;
        }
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
  return RectifiedStages::Bytes() + this->FilteredBasis.Bytes() + this->Trees.Bytes();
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
  this->Trees.Release(contextCurrent);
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

namespace
{
using Technique = pss::gl::LightMethod::Technique;

std::array<int, 4> PlanKey(int width, int height, int level, pss::LightType type)
{
  return { width, height, level, int(type) };
}
}

std::string vtkPrefilteredScatteringPass::RayMarchedBecause(const FrameInput& frame) const
{
  // The composite carries a height fog or a density volume in its pieces (pssFractionInMedium)
  // for a directional light seen by a perspective camera in one region; the rest ray-marches
  // it. A density volume's light side is in the volumes' transmittance map, which the
  // composite reads in each segment's weight (Prefilter.cxx).
  if ((frame.HeightFog || frame.Density) && !frame.Light.IsPositional() && !frame.Camera.Parallel &&
    this->Settings.Regions == 1)
  {
    return "";
  }
  return this->Superclass::RayMarchedBecause(frame);
}

pss::gl::LightMethod vtkPrefilteredScatteringPass::ChooseMethod(const FrameInput& frame)
{
  LightStages& light = this->L();
  // Ranks that timed differently would each run their own method: parallel views keep theirs.
  const bool parallel = this->Controller && this->Controller->GetNumberOfProcesses() > 1;
  const pss::QualityLevel level = pss::QualityLevel(light.AdaptiveLevel);
  const pss::TimedAlternative alternative =
    this->Quality != QUALITY_ADAPTIVE || !this->TimedMethodChoice || parallel
    ? pss::TimedAlternative::None
    : pss::TimedAlternativeFor(
        level, frame.Light.IsPositional(),
        frame.Light.HasPattern() || light.Volumes.Active() || frame.HeightFog || frame.Density);
  if (alternative == pss::TimedAlternative::None)
  {
    return pss::gl::LightMethod();
  }
  const auto plan =
    this->Plans->Speedups.find(PlanKey(frame.Width, frame.Height, light.AdaptiveLevel, frame.Light.Type));
  const bool planned = plan != this->Plans->Speedups.end();
  // The min-max march changes stage 2 and the composite (stage 1 and its map stay the
  // level's); a positional light's ray march takes the level's steps.
  const bool minMax = alternative == pss::TimedAlternative::MinMaxMarch;
  const Technique technique = minMax ? Technique::MinMax : Technique::RayMarch;
  const int steps = minMax ? pss::gl::RayMarch::Settings().Steps
                           : pss::PositionalMarchSteps(level, frame.Light.Type == pss::LightType::Point);
  pss::gl::LightMethod method;
  if (!planned && frame.FirstLight) // only the first light's composite can be timed
  {
    method = pss::gl::LightMethod::Plan(technique, steps);
  }
  else if (planned && pss::MarchIsFaster(plan->second, 1.0))
  {
    method = pss::gl::LightMethod::Chosen(technique, steps);
  }
  method.TimedMarchSteps = minMax ? 0 : steps;
  method.Speedup = planned ? plan->second : 0.0;
  return method;
}

bool vtkPrefilteredScatteringPass::ProcessRows(const FrameInput& frame)
{
  LightStages& light = this->L();
  const auto trees = [&] {
    return light.Trees.Build(this->GetStageHost(), light.Map(this->GetShadowMaps()),
      light.ShadowMapSize[0], light.ShadowMapSize[1]);
  };
  // What the kept method does not read is released: the M 32 basis is the larger by far.
  if (light.Method.Draws(Technique::MinMax))
  {
    light.FilteredBasis.Release();
    return trees();
  }
  if (!light.Method.Planning())
  {
    light.Trees.Release(true);
    return this->Prefilter(frame);
  }
  // A plan weighs each method's stage 2 with its composite (GetCompositePlan), timed the
  // second time each runs, so that no program is timed compiling.
  const auto prefilter = [&] { return this->Prefilter(frame); };
  const bool minMax = light.Method.Times(Technique::MinMax);
  if (!prefilter() || (minMax && !trees()))
  {
    return false;
  }
  light.PlanRowsSeconds = pss::gl::FinishedSeconds(prefilter);
  light.PlanTreesSeconds = minMax ? pss::gl::FinishedSeconds(trees) : 0.0;
  return true;
}

const char* vtkPrefilteredScatteringPass::RowStageName()
{
  return this->L().Method.Draws(Technique::MinMax) ? "min-max mipmap" : "prefilter";
}

bool vtkPrefilteredScatteringPass::GetCompositePlan(const FrameInput& frame, CompositePlan& plan)
{
  LightStages& light = this->L();
  if (!light.Method.Planning())
  {
    return false;
  }
  // The alternative first: the prefiltered level, drawn last, need not be drawn again when kept.
  const Technique timed = light.Method.Timed;
  const bool minMax = timed == Technique::MinMax;
  const auto use = [&light, timed](bool alternative) {
    light.Method.Drawn = alternative ? timed : Technique::Own;
  };
  plan.Candidates = { [use] { use(true); }, [use] { use(false); } };
  const std::array<int, 4> key = PlanKey(frame.Width, frame.Height, light.AdaptiveLevel, frame.Light.Type);
  plan.Keep = [this, &light, key, minMax, use](const std::vector<double>& seconds) {
    light.Method.Timed = Technique::Own;
    const double prefiltered = light.PlanRowsSeconds + seconds[1];
    const double alternative =
      (minMax ? light.PlanTreesSeconds : light.PlanMarchMapsSeconds) + seconds[0];
    light.Method.Speedup = prefiltered / alternative;
    const bool kept = pss::MarchIsFaster(prefiltered, alternative);
    light.Method.ByChoice = kept && !minMax;
    use(kept);
    if (minMax)
    {
      kept ? light.FilteredBasis.Release() : light.Trees.Release(true);
    }
    // A failed measurement keeps the prefiltered level for this key, not a plan each frame.
    this->Plans->Speedups[key] = std::isfinite(light.Method.Speedup) ? light.Method.Speedup : 0.0;
    return kept ? 0 : 1;
  };
  return true;
}

void vtkPrefilteredScatteringPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Plans->Speedups.clear();
  this->Superclass::ReleaseGraphicsResources(w);
}

void vtkPrefilteredScatteringPass::ReportFrame(vtkScatteringFrameReport* report)
{
  this->Superclass::ReportFrame(report);
  const LightStages* light = this->FirstLight();
  report->QualityLevel =
    this->Quality == QUALITY_ADAPTIVE ? (light ? light->AdaptiveLevel : QUALITY_BALANCED) : -1;
  report->Coefficients = light ? light->Coefficients : this->Settings.Coefficients;
  if (!light)
  {
    return;
  }
  report->ShadowEdges = light->ShadowEdges;
  report->MinMax = light->Method.Draws(Technique::MinMax);
  // A light ray-marched because the method cannot scatter it made no choice.
  if (light->Method.ByChoice || !light->Method.Draws(Technique::RayMarch))
  {
    report->MarchSpeedup = light->Method.Speedup;
    report->TimedMarchSteps = light->Method.Speedup > 0.0 ? light->Method.TimedMarchSteps : 0;
  }
}

void vtkPrefilteredScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const qualities[] = { "Fast", "Balanced", "Accurate", "Adaptive", "Custom" };
  os << indent << "Quality: " << qualities[this->Quality] << "\n";
  os << indent << "TimedMethodChoice: " << (this->TimedMethodChoice ? "on" : "off") << "\n";
  os << indent << "Settings (the Fourier basis and the reconstruction):\n";
  vtkPrefilterSettings::PrintBasis(os, indent.GetNextIndent(), this->Settings);
}
