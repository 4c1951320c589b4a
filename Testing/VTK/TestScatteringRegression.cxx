// Regression images of the passes as users chain them, at the pass's defaults:
//   TestScatteringRegression CASE -V BASELINE.png -T TEMPDIR
// CASE is a built-in scene (prefiltered pass), "spheres-raymarch" (the reference pass),
// "spheres-spot" and "spheres-point" (VTK's positional lights), "spheres-gobo" (the spot
// projecting Testing/Data/gobo-window.png), "plume-volume" (the plume drawn as a GPU volume,
// casting its shadows through vtkScatteringVolumeShadow), or "chain" (the spheres scene
// with vtkSSAOPass as the pass's delegate). FXAA after the pass is
// tested in TestPassRobustness without an image: vtkOpenGLFXAAPass renders black on Mesa
// llvmpipe with both VTKs, with or without our pass (docs/decisions.md). Two verdicts, both
// required: VTK's own (vtkRegressionTestImage, with the -V baseline and -T output folder that
// vtk_add_test_cxx passes), and pssTestBaseline.h's per-pixel one on top; a missing baseline
// fails.
#include "pssScenes.h"
#include "pssTestBaseline.h"
#include "pssTestCheck.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkInformation.h"
#include "vtkScatteringGeometry.h"
#include "vtkScatteringImageIO.h"
#include "vtkRayMarchedScatteringPass.h"

#include "vtkNew.h"
#include "vtkOpenGLRenderer.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderStepsPass.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkRenderWindow.h"
#include "vtkSSAOPass.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  vtkNew<vtkTesting> arguments; // reads -V and -T as VTK's test drivers do
  arguments->AddArguments(argc, argv);
  // vtkTesting falls back to a temporary folder of its own without -T: ask for it.
  const bool hasTemp = std::find_if(argv, argv + argc,
                         [](const char* a) { return std::string(a) == "-T"; }) != argv + argc;
  if (argc < 6 || !arguments->IsValidImageSpecified() || !hasTemp)
  {
    std::fprintf(stderr, "usage: %s CASE -V BASELINE.png -T TEMPDIR\n", argv[0]);
    return 1;
  }
  const std::string name = argv[1], baseline = arguments->GetValidImageFileName(),
                    tempDir = arguments->GetTempDirectory();
  const bool chain = name == "chain";
  const bool gobo = name == "spheres-gobo";
  const bool spot = name == "spheres-spot" || gobo, point = name == "spheres-point";
  const std::string scene = chain || spot || point || name == "spheres-raymarch" ? "spheres" : name;

  vtkNew<vtkOpenGLRenderer> renderer;
  renderer->SetBackground(0.02, 0.02, 0.03);
  pss::scenes::SceneDefaults view;
  std::string error;
  pss::scenes::VdbSceneOptions volume;
  volume.File = pss::scenes::DataDirectory() + "/plume.vdb";
  volume.Volume = true;
  if (!(name == "plume-volume" ? pss::scenes::BuildVdbScene(volume, renderer, view, error)
                               : pss::scenes::BuildScene(scene, renderer, view, error)))
  {
    std::fprintf(stderr, "FAILED: %s\n", error.c_str());
    return 1;
  }
  pss::scenes::ApplyCamera(view, renderer);
  if (spot || point)
  {
    // VTK's positional lights, which light the surfaces too: a spot above the
    // spheres, or a point light among them, with inverse-square falloff.
    vtkLight* light = vtkScatteringGeometry::FindScatteringLight(renderer);
    light->PositionalOn();
    light->SetPosition(spot ? 0.5 : 1.0, spot ? 4.5 : 3.2, spot ? 0.5 : 1.2);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetConeAngle(spot ? 30.0 : 180.0);
    light->SetExponent(2.0);
    light->SetAttenuationValues(0.2, 0.0, 0.1);
    light->SetIntensity(spot ? 3.0 : 1.0);
  }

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
    auto prefiltered = vtkSmartPointer<vtkPrefilteredScatteringPass>::New();
    // The baseline is the prefiltered method's: the timed choice of the ray march for a
    // positional light depends on the renderer (TestTimedMethodChoice).
    prefiltered->TimedMethodChoiceOff();
    scattering = prefiltered;
  }
  if (gobo)
  {
    vtkNew<vtkImageData> pattern;
    vtkNew<vtkScatteringImageIO> io;
    if (!io->Read(PSS_TEST_DATA "/gobo-window.png", pattern))
    {
      std::fprintf(stderr, "FAILED: cannot read the light pattern\n");
      return 1;
    }
    vtkScatteringGeometry::FindScatteringLight(renderer)->GetInformation()->Set(
      vtkScatteringPass::LIGHT_TEXTURE(), pattern);
  }
  // The pass's defaults: the medium relative to the scene, the composite on VTK's
  // shading scale. These images are what a user sees first.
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
  pss::test::Check(scattering->GetLastFrame()->GetScattered(), "the frame has scattering");


  pss::test::BaselineTolerance tolerance;
  if (chain)
  {
    // vtkSSAOPass itself differs between VTK 9.1 and ParaView 5.11's VTK: measured 1.47 levels
    // mean, max 17, 0.001% of pixels over 16, with the same pass on top.
    tolerance.MeanLevels = 2.0;
  }
  pss::test::Check(vtkRegressionTestImage(window) == vtkTesting::PASSED,
    "VTK's regression test passes");
  pss::test::Check(pss::test::MatchesBaseline(
                     window, baseline, tempDir, "TestScatteringRegression-" + name, tolerance),
    "image matches its baseline per pixel");
  return pss::test::Failures() != 0;
}
