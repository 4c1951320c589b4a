// Parallel projection (issue 10): every view ray runs along the view direction from its own
// point on the camera plane, the epipolar slices are parallel planes and the shadow map is
// rendered rectified through one affine matrix (pss::ParallelRectification).
//   TestParallelProjection SCENE BOUND
// - without occluders both passes give the closed form (every ray is Far long);
// - on the scene, the prefiltered pass converges to the ray-marched reference as M and the map
//   grow, and the defaults stay within BOUND (relative RMSE of the scattering-only image).
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "ScatteringPhysics.h"
#include "vtkMath.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace pss::test;

namespace
{
const int Width = 320, Height = 180;
const double Extinction = 0.08;

/// The scene's own camera turned to parallel projection, the window as high as the
/// perspective view is at its focal point.
void MakeParallel(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double halfHeight =
    camera->GetDistance() * std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle()));
  camera->ParallelProjectionOn();
  camera->SetParallelScale(halfHeight);
}

vtkSmartPointer<vtkImageData> Render(const std::string& scene, vtkScatteringPass* pass)
{
  ScatteringView v;
  if (!v.Setup(scene, pass, Width, Height))
  {
    return nullptr;
  }
  MakeParallel(v.Renderer);
  pass->SetExtinctionModeToAbsolute();
  pass->SetExtinction(Extinction);
  pass->ScatteringOnlyOn();
  vtkSmartPointer<vtkImageData> image = v.Render();
  Check(pass->GetLastFrameScattered(), "the frame has scattering");
  Check(GLErrors(v.Window) == 0, "no GL error");
  if (auto* prefiltered = vtkPrefilteredScatteringPass::SafeDownCast(pass))
  {
    Check(prefiltered->GetLastFrameParallel(), "the parallel camera's rectification");
  }
  return image;
}

/// Largest relative error against E f (1 - exp(-sigma_t Far)) over the image.
double ClosedFormError(vtkScatteringPass* pass)
{
  ScatteringView v;
  v.Setup("", pass, 96, 54);
  MakeParallel(v.Renderer);
  pass->SetExtinctionModeToAbsolute();
  pass->SetExtinction(Extinction);
  pass->ScatteringOnlyOn();
  vtkSmartPointer<vtkImageData> image = v.Render();
  Check(pass->GetLastFrameScattered(), "the frame has scattering");
  double range[2];
  v.Renderer->GetActiveCamera()->GetClippingRange(range);
  const double expected = pss::IsotropicPhase() * pss::OneMinusExp(Extinction * range[1]);
  vtkDataArray* rgb = image->GetPointData()->GetScalars();
  double worst = 0.0;
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    worst = std::max(worst, std::abs(rgb->GetComponent(i, 0) - expected) / expected);
  }
  return worst;
}
}

int main(int argc, char* argv[])
{
  const std::string scene = argc > 1 ? argv[1] : "spheres";
  const double bound = argc > 2 ? std::atof(argv[2]) : 0.05;

  vtkNew<vtkPrefilteredScatteringPass> open;
  vtkNew<vtkRayMarchedScatteringPass> openMarch;
  const double prefilteredClosed = ClosedFormError(open);
  const double marchedClosed = ClosedFormError(openMarch);
  std::printf("no occluders, parallel camera: max relative error prefiltered %.2e, ray-marched %.2e\n",
    prefilteredClosed, marchedClosed);
  Check(prefilteredClosed < 1e-3 && marchedClosed < 1e-3, "closed form to 1e-3");

  vtkNew<vtkRayMarchedScatteringPass> reference;
  reference->SetStepCount(1024);
  reference->SetShadowMapSize(4096, 4096);
  vtkSmartPointer<vtkImageData> ref = Render(scene, reference);
  if (!ref)
  {
    return 1;
  }
  std::printf("scene %s, parallel camera, %dx%d, sigma_t %g, against ray marching (1024 steps, "
              "4096^2 map):\n", scene.c_str(), Width, Height, Extinction);
  double previous = 1e30;
  for (int m : { 8, 16, 32, 64 })
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    pass->SetNumberOfCoefficients(m);
    pass->SetShadowMapSize(1024, 1024);
    pass->SetStoragePrecision(32);
    pass->RingingSuppressionOff();
    const double error = RelativeError(Render(scene, pass), ref);
    std::printf("  M %2d, map 1024x1024: relative RMSE %.4f\n", m, error);
    Check(error < previous, "the error falls as M grows");
    previous = error;
  }
  vtkNew<vtkPrefilteredScatteringPass> defaults;
  const double defaultError = RelativeError(Render(scene, defaults), ref);
  std::printf("  defaults (M 16, map from the screen, 16 bit, suppression on): %.4f (bound %.3f)\n",
    defaultError, bound);
  Check(defaultError < bound, "default configuration within its bound");
  return Failures() != 0;
}
