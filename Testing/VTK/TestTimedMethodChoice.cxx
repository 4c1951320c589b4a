// The adaptive quality's timed choice (vtkPrefilteredScatteringPass::TimedMethodChoice): for
// a spot light one frame times the ray march at pss::PositionalMarchSteps against the
// prefiltered level, for the colonnade's sun at Accurate the min-max march over the same
// rectified map; the image is the kept method's own to the last bit, the plan is kept for
// the view size (no second timing), and it is made only where it applies (the adaptive
// quality, the option on). Which method wins depends on the renderer, so the test asserts
// what each outcome must look like, not the outcome.
#include "pssTestRendering.h"
#include "vtkMinMaxScatteringPass.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "AdaptiveQuality.h"

#include <cstdio>

using namespace pss::test;

namespace
{
const int Width = 320, Height = 180;

/// The spheres under a spot light (the bench's spot scene).
bool SetupSpot(ScatteringView& v, vtkScatteringPass* pass)
{
  v.Adaptive = true;
  if (!v.Setup("spheres", pass, Width, Height))
  {
    return false;
  }
  vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  light->PositionalOn();
  light->SetPosition(0.5, 4.5, 0.5);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetConeAngle(30.0);
  light->SetExponent(2.0);
  light->SetAttenuationValues(0.0, 0.0, 1.0);
  light->SetIntensity(20.0);
  pass->SetOutputModeToInScattering();
  return true;
}

/// The colonnade under its sun, which the adaptive quality renders at Accurate.
bool SetupColonnade(ScatteringView& v, vtkScatteringPass* pass)
{
  v.Adaptive = true;
  if (!v.Setup("colonnade", pass, Width, Height))
  {
    return false;
  }
  pass->SetOutputModeToInScattering();
  return true;
}

/// A directional light at Accurate: the min-max march over Accurate's own map, or M 32.
void CheckMinMaxChoice()
{
  vtkNew<vtkPrefilteredScatteringPass> pass;
  ScatteringView v;
  if (!SetupColonnade(v, pass))
  {
    Check(false, "set up the colonnade");
    return;
  }
  vtkSmartPointer<vtkImageData> timed = v.Render();
  const double speedup = pass->GetLastFrame()->GetMarchSpeedup();
  const bool minMax = pass->GetLastFrame()->GetMinMax();
  std::printf("the min-max march timed %.3gx the speed of Accurate's M 32: %s\n", speedup,
    minMax ? "min-max" : "prefiltered");
  Check(pass->GetLastFrame()->GetQualityLevel() == vtkPrefilteredScatteringPass::QUALITY_ACCURATE,
    "the colonnade is at Accurate");
  Check(speedup > 0.0 && pass->GetLastFrame()->GetTimedMarchSteps() == 0, "a plan of the min-max march");
  Check(minMax == pss::MarchIsFaster(speedup, 1.0) && !pass->GetLastFrame()->GetRayMarched(),
    "it keeps the min-max march only when clearly faster");
  Check(Finite(timed) && MeanValue(timed) > 0.0, "a finite, lit image");

  vtkSmartPointer<vtkImageData> own;
  long long ownBytes = 0;
  if (minMax)
  {
    // Accurate's map: M 32's doubled columns, the rows from the screen, the reprojection.
    vtkNew<vtkMinMaxScatteringPass> reference;
    pss::RectifiedMapSettings map = reference->GetSettings();
    map.ShadowMapSize[0] = pss::DefaultRectifiedColumns(Width, Height, 32);
    map.Rectification = pss::RectificationMode::Reprojection;
    reference->SetSettings(map);
    ScatteringView r;
    SetupColonnade(r, reference);
    own = r.Render();
    ownBytes = reference->GetTextureMemoryBytes();
  }
  else
  {
    vtkNew<vtkPrefilteredScatteringPass> prefiltered;
    prefiltered->TimedMethodChoiceOff();
    ScatteringView p;
    SetupColonnade(p, prefiltered);
    own = p.Render();
    ownBytes = prefiltered->GetTextureMemoryBytes();
  }
  const double difference = MaxDifference(timed, own);
  std::printf("largest difference from the kept method's own image: %g\n", difference);
  Check(difference <= 1e-6, "the image is the kept method's");
  // The other method's stage 2 is released: the frame holds what the kept method holds, and
  // the prefiltered pass's scene and upsampling targets (the min-max pass has the same).
  std::printf("texture memory %lld bytes, the kept method's own %lld\n",
    pass->GetTextureMemoryBytes(), ownBytes);
  Check(pass->GetTextureMemoryBytes() == ownBytes, "what the other method built is released");

  for (int i = 0; i < 2; ++i)
  {
    pass->Modified(); // stages 1 and 2 run again, from the plan
    vtkSmartPointer<vtkImageData> again = v.Render();
    Check(pass->GetLastFrame()->GetMarchSpeedup() == speedup && pass->GetLastFrame()->GetMinMax() == minMax,
      "the plan is kept for this size");
    Check(MaxDifference(again, timed) == 0.0, "the next frame's image is the same");
  }
  pass->TimedMethodChoiceOff();
  v.Render();
  Check(pass->GetLastFrame()->GetMarchSpeedup() == 0.0 && !pass->GetLastFrame()->GetMinMax(),
    "with the option off it prefilters");
}
}

int main()
{
  vtkNew<vtkPrefilteredScatteringPass> pass;
  ScatteringView v;
  if (!SetupSpot(v, pass))
  {
    Check(false, "set up the spot scene");
    return 1;
  }
  Check(pass->GetTimedMethodChoice(), "on by default");
  vtkSmartPointer<vtkImageData> timed = v.Render();
  const double speedup = pass->GetLastFrame()->GetMarchSpeedup();
  const bool marched = pass->GetLastFrame()->GetRayMarched();
  const int level = pass->GetLastFrame()->GetQualityLevel();
  std::printf("the ray march (%d steps) timed %.3gx the prefiltered level %d's speed: %s\n",
    pass->GetLastFrame()->GetTimedMarchSteps(), speedup, level,
    marched ? "marched" : "prefiltered");
  Check(speedup > 0.0, "a plan was made on the first frame");
  Check(pass->GetLastFrame()->GetTimedMarchSteps() == pss::PositionalMarchSteps(pss::QualityLevel(level), false),
    "the spot's steps at its level");
  Check(marched == pss::MarchIsFaster(speedup, 1.0), "it keeps the march only when clearly faster");
  Check(Finite(timed) && MeanValue(timed) > 0.0, "a finite, lit image");

  // The image is the kept method's own.
  vtkSmartPointer<vtkImageData> own;
  if (marched)
  {
    vtkNew<vtkRayMarchedScatteringPass> reference;
    reference->SetStepCount(pss::PositionalMarchSteps(pss::QualityLevel(level), false));
    ScatteringView r;
    SetupSpot(r, reference);
    own = r.Render();
  }
  else
  {
    vtkNew<vtkPrefilteredScatteringPass> prefiltered;
    prefiltered->TimedMethodChoiceOff();
    ScatteringView p;
    SetupSpot(p, prefiltered);
    own = p.Render();
  }
  const double difference = MaxDifference(timed, own);
  std::printf("largest difference from the kept method's own image: %g\n", difference);
  Check(difference <= 1e-6, "the image is the kept method's");

  // The plan is kept: the next frames time nothing and look the same.
  for (int i = 0; i < 2; ++i)
  {
    vtkSmartPointer<vtkImageData> again = v.Render();
    Check(pass->GetLastFrame()->GetMarchSpeedup() == speedup, "the plan is kept for this size");
    Check(MaxDifference(again, timed) == 0.0, "the next frame's image is the same");
  }

  // A parallel camera's spot is ray-marched because the method cannot scatter it: no choice
  // is reported; back in perspective the kept plan applies again.
  v.Renderer->GetActiveCamera()->ParallelProjectionOn();
  v.Render();
  Check(pass->GetLastFrame()->GetRayMarched() && pass->GetLastFrame()->GetMarchSpeedup() == 0.0 &&
      pass->GetLastFrame()->GetTimedMarchSteps() == 0,
    "a parallel camera's fallback is no timed choice");
  v.Renderer->GetActiveCamera()->ParallelProjectionOff();
  vtkSmartPointer<vtkImageData> back = v.Render();
  Check(pass->GetLastFrame()->GetMarchSpeedup() == speedup && pass->GetLastFrame()->GetRayMarched() == marched &&
      MaxDifference(back, timed) == 0.0,
    "back in perspective, the kept plan and its image");

  // Where it does not apply, no plan: a preset, the option off, a directional light.
  pass->SetQualityToFast();
  v.Render();
  Check(pass->GetLastFrame()->GetMarchSpeedup() == 0.0 && !pass->GetLastFrame()->GetRayMarched(),
    "a preset prefilters");
  pass->SetQualityToAdaptive();
  pass->TimedMethodChoiceOff();
  v.Render();
  Check(pass->GetLastFrame()->GetMarchSpeedup() == 0.0 && !pass->GetLastFrame()->GetRayMarched(),
    "with the option off it prefilters");
  pass->TimedMethodChoiceOn();
  vtkScatteringGeometry::FindScatteringLight(v.Renderer)->PositionalOff();
  v.Render();
  Check(pass->GetLastFrame()->GetMarchSpeedup() == 0.0 && !pass->GetLastFrame()->GetRayMarched(),
    "a directional light prefilters");

  // A new context plans again.
  vtkScatteringGeometry::FindScatteringLight(v.Renderer)->PositionalOn();
  pass->ReleaseGraphicsResources(v.Window);
  v.Render();
  Check(pass->GetLastFrame()->GetMarchSpeedup() > 0.0, "planned again after the resources were released");

  CheckMinMaxChoice();
  return Failures() != 0;
}
