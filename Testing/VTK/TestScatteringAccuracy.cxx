// On a built-in scene: the prefiltered scattering-only image against the ray-marched one at a
// high step count and a fine shadow map. The error (RMSE relative to the reference's RMS)
// must stay under a bound and fall as M and the rectified map grow (with the default
// reconstruction: no ringing suppression, whose bias makes the error plateau,
// docs/accuracy.md, Numerics). The paper's reconstruction (suppression, no Lanczos factors,
// no offset) is measured beside the defaults at M = 16.
//   TestScatteringAccuracy SCENE BOUND [parallel] [--adaptive BOUND]
// "parallel": the scene's camera in parallel projection (pss::ParallelRectification).
// "Defaults" here are the Balanced preset's parameters (Custom quality); --adaptive also bounds
// the pass's true default, the adaptive quality mode, and prints the level it chose.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"
#include "vtkScatteringImageMetrics.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace pss::test;

namespace
{
const int Width = 320, Height = 180;
const double Extinction = 0.08;
bool Parallel = false;

vtkSmartPointer<vtkImageData> Render(const std::string& scene, vtkScatteringPass* pass, bool adaptive = false)
{
  ScatteringView v;
  v.Adaptive = adaptive;
  if (!v.Setup(scene, pass, Width, Height))
  {
    return nullptr;
  }
  if (Parallel)
  {
    MakeCameraParallel(v.Renderer);
  }
  pass->GetMedium()->SetExtinctionModeToAbsolute();
  pass->GetMedium()->SetExtinction(Extinction);
  pass->SetOutputModeToInScattering();
  vtkSmartPointer<vtkImageData> image = v.Render();
  Check(pass->GetLastFrame()->GetScattered(), "the frame has scattering");
  Check(GLErrors(v.Window) == 0, "no GL error");
  if (auto* prefiltered = vtkPrefilteredScatteringPass::SafeDownCast(pass))
  {
    Check(prefiltered->GetLastFrame()->GetParallel() == Parallel, "the camera's rectification");
  }
  return image;
}

}

int main(int argc, char* argv[])
{
  const std::string scene = argc > 1 ? argv[1] : "spheres";
  // Bound on the relative RMSE at M = 16 with the screen-derived map (the defaults): stated
  // per scene in docs/decisions.md from the measurements this test prints.
  const double bound = argc > 2 ? std::atof(argv[2]) : 0.05;
  double adaptiveBound = -1.0;
  for (int i = 3; i < argc; ++i)
  {
    const std::string a = argv[i];
    Parallel = Parallel || a == "parallel";
    if (a == "--adaptive" && i + 1 < argc)
    {
      adaptiveBound = std::atof(argv[++i]);
    }
  }

  vtkNew<vtkRayMarchedScatteringPass> reference;
  reference->SetStepCount(1024);
  reference->SetShadowMapSize(4096, 4096);
  vtkSmartPointer<vtkImageData> ref = Render(scene, reference);
  if (!ref)
  {
    return 1;
  }

  struct Config
  {
    int M, Columns, Rows;
  };
  double previous = 1e30;
  std::printf("scene %s, %s camera, %dx%d, sigma_t %g, against ray marching (1024 steps, "
              "4096^2 map):\n",
    scene.c_str(), Parallel ? "parallel" : "perspective", Width, Height, Extinction);
  for (const Config c : { Config{ 8, 128, 128 }, Config{ 16, 256, 256 }, Config{ 32, 512, 512 },
         Config{ 64, 1024, 1024 } })
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    Tune(pass, [&](pss::PrefilterSettings& s) {
      s.Coefficients = c.M;
      s.ShadowMapSize[0] = c.Columns;
      s.ShadowMapSize[1] = c.Rows;
      s.StoragePrecision = 32;
    });
    if (Parallel)
    {
      // The plain series: suppression's bias would stop the fall.
      Tune(pass, [](pss::PrefilterSettings& s) { s.LanczosSigma = false; });
    }
    const double error = RelativeError(Render(scene, pass), ref);
    std::printf("  M %2d, map %4dx%-4d: relative RMSE %.4f\n", c.M, c.Columns, c.Rows, error);
    Check(error < previous, "the error falls as M and the map grow");
    previous = error;
  }

  vtkNew<vtkPrefilteredScatteringPass> defaults;
  const double defaultError = RelativeError(Render(scene, defaults), ref);
  vtkNew<vtkPrefilteredScatteringPass> paper;
  Tune(paper, [](pss::PrefilterSettings& s) {
    s.RingingSuppression = true;
    s.LanczosSigma = false;
    s.DepthOffset = 0.0;
    s.MaximumPieces = 1;
  });
  const double paperError = RelativeError(Render(scene, paper), ref);
  std::printf("  defaults (M 16, map from the screen, 16 bit): %.4f (bound %.3f); the paper's "
              "reconstruction (ringing suppression, one lookup): %.4f\n",
    defaultError, bound, paperError);
  Check(defaultError < bound, "default configuration within its bound");
  if (!Parallel) // a parallel camera's default is the paper's reconstruction
  {
    Check(std::abs(defaultError - paperError) > 1e-4, "the reconstruction changes the image");
  }
  else
  {
    // The same shader and inputs; llvmpipe's rasterisation of two passes' frames may differ in
    // the last bits under load (seen once in 3 runs of -j2): equal to 1e-5.
    Check(std::abs(defaultError - paperError) < 1e-5,
      "a parallel camera's default is the paper's reconstruction");
  }
  if (adaptiveBound > 0.0)
  {
    vtkNew<vtkPrefilteredScatteringPass> adaptive;
    const double adaptiveError = RelativeError(Render(scene, adaptive, true), ref);
    const char* levels[] = { "Fast", "Balanced", "Accurate" };
    const int level = adaptive->GetLastFrame()->GetQualityLevel();
    std::printf("  adaptive (the default): %s, %.4f (bound %.3f)\n",
      level >= 0 ? levels[level] : "none", adaptiveError, adaptiveBound);
    Check(adaptiveError < adaptiveBound, "the adaptive default within its bound");
  }
  return Failures() != 0;
}
