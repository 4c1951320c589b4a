// Stage 1 on its own: does the GPU's rectified shadow map hold the scene's shadows? The
// oracle's brute-force march over the read-back map (ScatteringOracle MarchRay: exact
// visibility from the map, each pixel's own texel distances, no Fourier series) against the
// ray-marched pass (its own standard shadow map, 1024 steps). What is left is the map's
// resolution: TestRectifiedShadowMap SCENE [reprojection|linear|positional] BOUND.
// "positional": a point light at (0.5, 3.5, 2) without falloff, in a thin medium
// (sigma_t 1e-4), where the ray-marched image divided by E albedo f is the same visibility
// integral as the march over the map to 3e-3 (the medium between the light and each point,
// exp(-sigma_t d) with d < 30, is what differs): the GPU's resampling of the cube faces into
// the rectification around the light (pssRectifyPositional) on its own.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkScatteringReadBack.h"
#include "vtkRayMarchedScatteringPass.h"

#include "ScatteringPhysics.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace pss::test;

int main(int argc, char* argv[])
{
  const std::string scene = argc > 1 ? argv[1] : "spheres";
  const bool linear = argc > 2 && std::string(argv[2]) == "linear";
  const bool positional = argc > 2 && std::string(argv[2]) == "positional";
  const double bound = argc > 3 ? std::atof(argv[3]) : 0.05;
  const int width = 240, height = 135, columns = 512, rows = 512;
  const double sigma = positional ? 1e-4 : 0.08;
  const auto placeLight = [positional](ScatteringView& view) {
    if (positional)
    {
      vtkLight* light = vtkScatteringGeometry::FindScatteringLight(view.Renderer);
      light->PositionalOn();
      light->SetPosition(0.5, 3.5, 2.0);
      light->SetConeAngle(180.0);
    }
  };

  vtkNew<vtkRayMarchedScatteringPass> reference;
  reference->SetStepCount(1024);
  reference->SetShadowMapSize(4096, 4096);
  reference->GetMedium()->SetExtinctionModeToAbsolute();
  reference->GetMedium()->SetExtinction(sigma);
  reference->SetOutputModeToInScattering();
  ScatteringView r;
  if (!r.Setup(scene, reference, width, height))
  {
    return 1;
  }
  placeLight(r);
  vtkSmartPointer<vtkImageData> ref = r.Render();

  vtkNew<vtkPrefilteredScatteringPass> pass;
  Tune(pass, [&](pss::PrefilterSettings& s) {
    s.Rectification = linear ? pss::RectificationMode::Linear : pss::RectificationMode::Reprojection;
    s.ShadowMapSize[0] = columns;
    s.ShadowMapSize[1] = rows;
  });
  pass->GetMedium()->SetExtinctionModeToAbsolute();
  pass->GetMedium()->SetExtinction(sigma);
  pass->SetOutputModeToInScattering();
  ScatteringView v;
  if (!v.Setup(scene, pass, width, height))
  {
    return 1;
  }
  placeLight(v);
  v.Render();
  Check(pass->GetLastFrame()->GetLinear() == linear && pass->GetLastFrame()->GetPositional() == positional,
    "the rectification asked for");
  v.Window->MakeCurrent();
  pss::RectifiedShadowMap map;
  if (!vtkScatteringReadBack::RectifiedShadowMap(pass, map))
  {
    return 1;
  }
  const double radiance = pass->GetMedium()->GetAlbedo() * pss::IsotropicPhase();
  vtkFloatArray* rgb = vtkFloatArray::SafeDownCast(ref->GetPointData()->GetScalars());
  double se = 0.0, sr = 0.0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const pss::OracleRay o = PixelOracleRay(v, *vtkScatteringReadBack::LastRectification(pass), columns, rows, x, y);
      const double march = pss::MarchRay(map, o, sigma);
      const double expected = rgb->GetComponent(vtkIdType(y) * width + x, 0) / radiance;
      se += (march - expected) * (march - expected);
      sr += expected * expected;
    }
  }
  const double error = std::sqrt(se / sr);
  std::printf("%s, %s map %dx%d: march over the map against ray marching: relative RMSE %.4f (bound %.3f)\n",
    scene.c_str(), positional ? "positional" : linear ? "linear" : "reprojection", columns, rows, error, bound);
  Check(error < bound, "the rectified map holds the scene's shadows");
  return Failures() != 0;
}
