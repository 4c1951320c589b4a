// Several lights at once: every scene light that is on scatters, up to
// MAXIMUM_NUMBER_OF_LIGHTS, and their contributions add. For both passes, on the spheres:
//  - the scattering-only image of a directional light and a spot together equals the sum of
//    their images alone (each light's own stages, its in-scattering added by an additive
//    composite: the same arithmetic, so the sum holds to float rounding);
//  - a light that is off costs nothing: the frame has the one light's stages only;
//  - beyond the maximum, one warning, and the first lights scatter;
//  - the composited frame is finite, without a GL error;
//  - a method that cannot scatter a further light ray-marches that light (min-max and a spot):
//    its contribution is the ray-marched pass's, and one warning says so.
#include "pssTestRendering.h"
#include "vtkMinMaxScatteringPass.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include <cstdio>

using namespace pss::test;

namespace
{
double MaxDifference(vtkImageData* a, vtkImageData* b, vtkImageData* c)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  vtkDataArray* z = c->GetPointData()->GetScalars();
  double d = 0.0;
  for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
  {
    d = std::max(d,
      std::abs(x->GetVariantValue(i).ToDouble() - y->GetVariantValue(i).ToDouble() - z->GetVariantValue(i).ToDouble()));
  }
  return d;
}

bool Identical(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  if (x->GetNumberOfValues() != y->GetNumberOfValues())
  {
    return false;
  }
  for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
  {
    if (x->GetVariantValue(i).ToDouble() != y->GetVariantValue(i).ToDouble())
    {
      return false;
    }
  }
  return true;
}

/// Returns the spot's image alone; @p standInWarnings: the warnings of a method that
/// ray-marches the spot.
vtkSmartPointer<vtkImageData> Run(vtkScatteringPass* pass, const char* name, int standInWarnings = 0)
{
  vtkNew<EventCounter> events;
  events->Observe(pass);
  ScatteringView v;
  v.Setup("spheres", pass, 160, 90);
  pass->SetOutputModeToInScattering();
  vtkLight* sun = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->PositionalOn();
  spot->SetPosition(0.5, 4.5, 0.5);
  spot->SetFocalPoint(0.0, 0.0, 0.0);
  spot->SetConeAngle(30.0);
  spot->SetAttenuationValues(0.2, 0.0, 0.1);
  spot->SetIntensity(3.0);
  v.Renderer->AddLight(spot);

  vtkSmartPointer<vtkImageData> both = v.Render();
  Check(pass->GetLastFrame()->GetLightCount() == 2, "two lights scatter");
  spot->SwitchOff();
  pass->TimingOn();
  vtkSmartPointer<vtkImageData> sunAlone = v.Render();
  const int oneLightStages = pass->GetLastFrame()->GetNumberOfStages();
  Check(pass->GetLastFrame()->GetLightCount() == 1, "a light that is off does not scatter");
  spot->SwitchOn();
  pass->Modified(); // every stage again, timed
  v.Render();
  const int twoLightStages = pass->GetLastFrame()->GetNumberOfStages();
  pass->TimingOff();
  sun->SwitchOff();
  vtkSmartPointer<vtkImageData> spotAlone = v.Render();
  sun->SwitchOn();
  const double difference = MaxDifference(both, sunAlone, spotAlone);
  const double scale = std::max(MaxValue(sunAlone), MaxValue(spotAlone));
  std::printf("%s: max |both - sun - spot| %.3g of the brightest %.3g; stages %d with one light on, %d with two\n",
    name, difference, scale, oneLightStages, twoLightStages);
  Check(difference <= 1e-5 * scale, "the lights' contributions add");
  Check(twoLightStages > oneLightStages, "the second light's stages are timed");

  // Beyond the maximum: one warning; the first four scatter.
  std::vector<vtkSmartPointer<vtkLight>> more;
  for (int i = 0; i < 3; ++i)
  {
    auto light = vtkSmartPointer<vtkLight>::New();
    light->SetLightTypeToSceneLight();
    light->SetPosition(0.2 * i - 0.2, 1.0, 0.4);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetIntensity(0.2);
    v.Renderer->AddLight(light);
    more.push_back(light);
  }
  for (int i = 0; i < 2; ++i)
  {
    Check(Finite(v.Render()), "finite with five lights");
  }
  Check(pass->GetLastFrame()->GetLightCount() == vtkScatteringPass::MAXIMUM_NUMBER_OF_LIGHTS, "the first four scatter");
  Check(events->Warnings == 1 + standInWarnings && events->Last.find("lights are on") != std::string::npos,
    "one warning beyond the maximum");
  pass->SetOutputModeToImage();
  Check(Finite(v.Render()), "the composited frame is finite");
  Check(GLErrors(v.Window) == 0, "no GL error");
  Check(events->Errors == 0, "no VTK error");
  return spotAlone;
}
}

int main()
{
  vtkNew<vtkPrefilteredScatteringPass> prefiltered;
  Run(prefiltered, "prefiltered");
  vtkNew<vtkRayMarchedScatteringPass> raymarched;
  vtkSmartPointer<vtkImageData> marchedSpot = Run(raymarched, "ray marched");
  vtkNew<vtkMinMaxScatteringPass> minmax;
  // The stand-in warning, said again after each change of a parameter in Run (WarnOnce):
  // the first frame, after Modified, and after TimingOff.
  vtkSmartPointer<vtkImageData> minmaxSpot = Run(minmax, "min-max", 3);
  Check(Identical(minmaxSpot, marchedSpot), "min-max ray-marches a spot as the ray-marched pass does");
  return Failures() != 0;
}
