// The adaptive quality's timed choice for a spot light (vtkPrefilteredScatteringPass::
// TimedMethodChoice): one frame times the ray march at pss::PositionalMarchSteps against the
// prefiltered level, the image is the kept method's own to the last bit, the plan is kept for
// the view size (no second timing), and it is made only where it applies (the adaptive
// quality, a positional light, the option on). Which method wins depends on the renderer, so
// the test asserts what each outcome must look like, not the outcome.
#include "pssTestRendering.h"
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
  pass->ScatteringOnlyOn();
  return true;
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
  const double speedup = pass->GetLastFrameMarchSpeedup();
  const bool marched = pass->GetLastFrameRayMarched();
  const int level = pass->GetLastFrameQualityLevel();
  std::printf("the ray march (%d steps) timed %.3gx the prefiltered level %d's speed: %s\n",
    pass->GetLastFrameTimedMarchSteps(), speedup, level,
    marched ? "marched" : "prefiltered");
  Check(speedup > 0.0, "a plan was made on the first frame");
  Check(pass->GetLastFrameTimedMarchSteps() == pss::PositionalMarchSteps(pss::QualityLevel(level), false),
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
    Check(pass->GetLastFrameMarchSpeedup() == speedup, "the plan is kept for this size");
    Check(MaxDifference(again, timed) == 0.0, "the next frame's image is the same");
  }

  // A parallel camera's spot is ray-marched because the method cannot scatter it: no choice
  // is reported; back in perspective the kept plan applies again.
  v.Renderer->GetActiveCamera()->ParallelProjectionOn();
  v.Render();
  Check(pass->GetLastFrameRayMarched() && pass->GetLastFrameMarchSpeedup() == 0.0 &&
      pass->GetLastFrameTimedMarchSteps() == 0,
    "a parallel camera's fallback is no timed choice");
  v.Renderer->GetActiveCamera()->ParallelProjectionOff();
  vtkSmartPointer<vtkImageData> back = v.Render();
  Check(pass->GetLastFrameMarchSpeedup() == speedup && pass->GetLastFrameRayMarched() == marched &&
      MaxDifference(back, timed) == 0.0,
    "back in perspective, the kept plan and its image");

  // Where it does not apply, no plan: a preset, the option off, a directional light.
  pass->SetQualityToFast();
  v.Render();
  Check(pass->GetLastFrameMarchSpeedup() == 0.0 && !pass->GetLastFrameRayMarched(),
    "a preset prefilters");
  pass->SetQualityToAdaptive();
  pass->TimedMethodChoiceOff();
  v.Render();
  Check(pass->GetLastFrameMarchSpeedup() == 0.0 && !pass->GetLastFrameRayMarched(),
    "with the option off it prefilters");
  pass->TimedMethodChoiceOn();
  vtkScatteringGeometry::FindScatteringLight(v.Renderer)->PositionalOff();
  v.Render();
  Check(pass->GetLastFrameMarchSpeedup() == 0.0 && !pass->GetLastFrameRayMarched(),
    "a directional light prefilters");

  // A new context plans again.
  vtkScatteringGeometry::FindScatteringLight(v.Renderer)->PositionalOn();
  pass->ReleaseGraphicsResources(v.Window);
  v.Render();
  Check(pass->GetLastFrameMarchSpeedup() > 0.0, "planned again after the resources were released");
  return Failures() != 0;
}
