// The min-max march (vtkMinMaxScatteringPass, Chen et al. 2011) on a built-in scene:
//   TestMinMaxScattering SCENE BOUND [linear]
// - its min-max mipmap equals the core's build (pss::BuildMinMaxHierarchy) of the read-back
//   rectified map, node by node;
// - its image equals the core's brute-force march over that map (MarchRayBetweenRows: the
//   two rows around each ray, the receiver's own column), pixel by pixel, to fp32 (relative
//   RMSE under 2e-3: measured 9e-6 to 9.7e-4 through the reprojection, whose per-pixel angle
//   in fp32 moves a ray's depth across a blocker's now and then, 2e-7 through the linear map);
// - against ray marching (1024 steps, a 4096^2 map) it is within BOUND (the map's resolution,
//   as Rendering.RectifiedMap.* measures for the same map);
// - its hierarchy steps per pixel (OutputMode OUTPUT_HIERARCHY_STEPS) stay well under the columns;
// - a spot light is ray-marched (GetLastFrame()->GetRayMarched()), with a warning.
#include "pssTestRendering.h"
#include "vtkMinMaxScatteringPass.h"
#include "vtkScatteringReadBack.h"
#include "vtkRayMarchedScatteringPass.h"

#include "MinMaxHierarchy.h"
#include "ScatteringPhysics.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace pss::test;

namespace
{
const int Width = 240, Height = 135, Columns = 512, Rows = 512;
const double Sigma = 0.08;

void Configure(vtkScatteringPass* pass)
{
  pass->GetMedium()->SetExtinctionModeToAbsolute();
  pass->GetMedium()->SetExtinction(Sigma);
  pass->SetOutputModeToInScattering();
}
}

int main(int argc, char* argv[])
{
  const std::string scene = argc > 1 ? argv[1] : "spheres";
  const double bound = argc > 2 ? std::atof(argv[2]) : 0.05;
  const bool linear = argc > 3 && std::string(argv[3]) == "linear";

  vtkNew<vtkRayMarchedScatteringPass> reference;
  reference->SetStepCount(1024);
  reference->SetShadowMapSize(4096, 4096);
  Configure(reference);
  ScatteringView r;
  if (!r.Setup(scene, reference, Width, Height))
  {
    return 1;
  }
  vtkSmartPointer<vtkImageData> ref = r.Render();

  vtkNew<vtkMinMaxScatteringPass> pass;
  Tune(pass, [&](pss::RectifiedMapSettings& s) {
    s.Rectification = linear ? pss::RectificationMode::Linear : pss::RectificationMode::Reprojection;
    s.ShadowMapSize[0] = Columns;
    s.ShadowMapSize[1] = Rows;
  });
  Configure(pass);
  ScatteringView v;
  if (!v.Setup(scene, pass, Width, Height))
  {
    return 1;
  }
  vtkSmartPointer<vtkImageData> image = v.Render();
  Check(pass->GetLastFrame()->GetScattered() && !pass->GetLastFrame()->GetRayMarched(), "the min-max march ran");
  Check(pass->GetLastFrame()->GetLinear() == linear, "the rectification asked for");
  Check(GLErrors(v.Window) == 0, "no GL error");

  // The GPU's tree against the core's build of the same map.
  v.Window->MakeCurrent();
  pss::RectifiedShadowMap map;
  pss::MinMaxHierarchy gpu;
  if (!vtkScatteringReadBack::RectifiedShadowMap(pass, map) || !vtkScatteringReadBack::MinMaxHierarchy(pass, gpu))
  {
    return 1;
  }
  const pss::MinMaxHierarchy core = pss::BuildMinMaxHierarchy(map);
  size_t differ = 0;
  for (size_t i = 0; i < core.Nodes.size(); ++i)
  {
    differ += core.Nodes[i] != gpu.Nodes[i] ? 1 : 0;
  }
  std::printf("%s: min-max mipmap %d x %d, %zu of %zu nodes differ from the core's\n",
    scene.c_str(), gpu.Width, gpu.Rows, differ, core.Nodes.size());
  Check(gpu.Width == core.Width && differ == 0, "the GPU's min-max mipmap equals the core's");

  // The image against the brute force over the same map (between the two rows around each
  // ray, MarchRayBetweenRows), and against ray marching.
  const double radiance = pass->GetMedium()->GetAlbedo() * pss::IsotropicPhase();
  vtkFloatArray* rgb = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  double se = 0.0, sr = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const pss::OracleRay o = PixelOracleRay(v, *vtkScatteringReadBack::LastRectification(pass), Columns, Rows, x, y);
      const double march = pss::MarchRayBetweenRows(map, o, Sigma);
      const double got = rgb->GetComponent(vtkIdType(y) * Width + x, 0) / radiance;
      se += (got - march) * (got - march);
      sr += march * march;
    }
  }
  const double oracleError = std::sqrt(se / std::max(sr, 1e-300));
  const double error = RelativeError(image, ref);
  std::printf("%s, %s: against the brute force over the map %.2e; against ray marching %.4f "
              "(bound %.3f)\n",
    scene.c_str(), linear ? "linear" : "reprojection", oracleError, error, bound);
  Check(oracleError < 2e-3, "the min-max march equals the brute force over the same map");
  Check(error < bound, "the min-max march converges to ray marching");

  // Hierarchy steps: far fewer than the columns a brute-force march visits.
  pass->SetOutputModeToHierarchySteps();
  vtkSmartPointer<vtkImageData> steps = v.Render();
  vtkDataArray* s = steps->GetPointData()->GetScalars();
  double sum = 0.0, most = 0.0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    sum += s->GetComponent(i, 0);
    most = std::max(most, s->GetComponent(i, 0));
  }
  const double mean = sum / s->GetNumberOfTuples();
  std::printf("%s: hierarchy steps per pixel: mean %.1f, max %.0f (%d columns)\n", scene.c_str(),
    mean, most, Columns);
  Check(mean > 0.0 && mean < Columns / 4.0, "the hierarchy skips most of the columns");
  Check(most <= 2 * Columns + 2, "no march visits a node more than twice");

  // A spot light: ray-marched, with a warning.
  pass->SetOutputModeToInScattering();
  vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  light->PositionalOn();
  light->SetPosition(0.5, 3.5, 2.0);
  light->SetConeAngle(40.0);
  vtkNew<EventCounter> events;
  events->Observe(pass);
  v.Render();
  Check(pass->GetLastFrame()->GetRayMarched() && pass->GetLastFrame()->GetScattered(), "a spot light is ray-marched");
  Check(events->Warnings == 1 && events->Errors == 0, "with one warning");
  std::printf("spot light: %s\n", events->Last.c_str());
  return Failures() != 0;
}
