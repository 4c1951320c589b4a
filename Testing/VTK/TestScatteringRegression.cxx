// Regression images of the passes as users chain them (vtkRegressionTestImageThreshold):
//   TestScatteringRegression CASE BASELINE.png TEMPDIR
// CASE is a built-in scene (prefiltered pass), "spheres-raymarch" (the reference pass), or
// "chain" (the spheres scene with vtkSSAOPass as the pass's delegate). FXAA after the pass is
// tested in TestPassRobustness without an image: vtkOpenGLFXAAPass renders black on Mesa
// llvmpipe with both VTKs, with or without our pass (docs/decisions.md). A missing
// baseline fails: only vtkTesting::PASSED passes (vtkTesting returns NOT_RUN without one).
#include "pssScenes.h"
#include "pssTestCheck.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "vtkNew.h"
#include "vtkOpenGLRenderer.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkSSAOPass.h"
#include "vtkSmartPointer.h"
#include "vtkTesting.h"

#include <cstdio>
#include <fstream>
#include <string>

int main(int argc0, char* argv0[])
{
  if (argc0 != 4)
  {
    std::fprintf(stderr, "usage: %s CASE BASELINE.png TEMPDIR\n", argv0[0]);
    return 1;
  }
  const std::string name = argv0[1], baseline = argv0[2], tempDir = argv0[3];
  if (!std::ifstream(baseline).good())
  {
    std::fprintf(stderr, "FAILED: baseline %s is missing (the test image goes to %s)\n",
      baseline.c_str(), tempDir.c_str());
  }
  const bool chain = name == "chain";
  const std::string scene = chain || name == "spheres-raymarch" ? "spheres" : name;

  vtkNew<vtkOpenGLRenderer> renderer;
  renderer->SetBackground(0.02, 0.02, 0.03);
  pss::scenes::SceneDefaults view;
  std::string error;
  if (!pss::scenes::BuildScene(scene, renderer, view, error))
  {
    std::fprintf(stderr, "FAILED: %s\n", error.c_str());
    return 1;
  }
  pss::scenes::ApplyCamera(view, renderer);

  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkScatteringPass> scattering;
  if (name == "spheres-raymarch")
  {
    auto raymarched = vtkSmartPointer<vtkRayMarchedScatteringPass>::New();
    raymarched->SetStepCount(256);
    scattering = raymarched;
  }
  else
  {
    scattering = vtkSmartPointer<vtkPrefilteredScatteringPass>::New();
  }
  scattering->SetExtinction(0.08);
  scattering->SetScatteringScale(5.0); // shafts bright enough to see in 8 bits
  vtkNew<vtkSSAOPass> ssao;
  if (chain)
  {
    ssao->SetDelegatePass(steps);
    ssao->SetRadius(0.4);
    ssao->SetKernelSize(32);
    scattering->SetDelegatePass(ssao);
    renderer->SetPass(scattering);
  }
  else
  {
    scattering->SetDelegatePass(steps);
    renderer->SetPass(scattering);
  }

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 225);
  window->AddRenderer(renderer);
  window->Render();
  pss::test::Check(scattering->GetLastFrameScattered(), "the frame has scattering");


  // vtkRegressionTestImageThreshold reads -V (baseline) and -T (where it writes the image).
  std::string args[] = { argv0[0], "-V", baseline, "-T", tempDir };
  char* argv[] = { &args[0][0], &args[1][0], &args[2][0], &args[3][0], &args[4][0] };
  int argc = 5;
  // Threshold 2: the same stack renders these images identically (error 0, VTK 9.1 against
  // ParaView 5.11), while a different camera on the hazy scaffold scored only 12.7; 2 leaves
  // room for another driver's rounding and still fails a changed view.
  const int result = vtkRegressionTestImageThreshold(window, 2);
  pss::test::Check(result == vtkTesting::PASSED, "image matches its baseline");
  return pss::test::Failures() != 0;
}
