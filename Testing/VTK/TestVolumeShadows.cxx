// Volumes cast shafts: the plume drawn as a GPU volume whose opacity crosses 1/2 at
// the iso casts, through vtkScatteringVolumeShadow, the shadows its isosurface casts.
//
// The three images, scattering only, at the scene's defaults:
//   A  the isosurface (an opaque actor: it casts shadows and ends the view rays on it);
//   B  the volume, VolumeShadowThreshold 0.5 (the default);
//   C  the volume, VolumeShadowMode OFF (no volume shadows).
// The volume writes no depth, so its view rays run on through the plume: the three are compared
// where A's and B's depth agree (the plume is not in front). There, C - A is the shadow the plume
// casts into the medium, and B - A what the volume's shadow gets wrong. Both passes share the
// light depth maps; each is checked.
//
// Usage: TestVolumeShadows prefiltered|raymarch BOUND
#include "pssTestRendering.h"
#include "vtkOpenVDBReader.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"
#include "vtkScatteringCapturePass.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using pss::test::Check;

namespace
{
struct Frame
{
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkFloatArray> Depth;
  int Errors = 0, Warnings = 0;
};

Frame RenderPlume(const std::string& method, bool volume, double threshold)
{
  pss::test::ScatteringView view;
  vtkSmartPointer<vtkScatteringPass> pass;
  if (method == "raymarch")
  {
    pass = vtkSmartPointer<vtkRayMarchedScatteringPass>::New();
  }
  else
  {
    pass = vtkSmartPointer<vtkPrefilteredScatteringPass>::New();
  }
  pass->SetOutputModeToInScattering();
  // The binary casters are what this test checks; a threshold of 0 is no shadow at all.
  if (threshold > 0.0)
  {
    pass->GetMedium()->SetVolumeShadowThreshold(threshold);
    pass->GetMedium()->SetVolumeShadowModeToThreshold();
  }
  else
  {
    pass->GetMedium()->SetVolumeShadowModeToOff();
  }
  auto events = vtkSmartPointer<pss::test::EventCounter>::New();
  events->Observe(pass);
  Frame f;
  pss::scenes::VdbSceneOptions options;
  options.File = pss::scenes::DataDirectory() + "/plume.vdb";
  options.Volume = volume;
  std::string error;
  if (!pss::scenes::BuildVdbScene(options, view.Renderer, view.View, error))
  {
    Check(false, error.c_str());
    return f;
  }
  pss::scenes::ApplyCamera(view.View, view.Renderer);
  view.Attach(pass, 320, 180);
  f.Image = view.Render();
  f.Depth = vtkSmartPointer<vtkFloatArray>::New();
  f.Depth->DeepCopy(view.Capture->GetDepth());
  f.Errors = events->Errors;
  f.Warnings = events->Warnings;
  return f;
}
}

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: %s prefiltered|raymarch BOUND\n", argv[0]);
    return 2;
  }
  const std::string method = argv[1];
  const double bound = std::atof(argv[2]);
  const Frame iso = RenderPlume(method, false, 0.5);
  const Frame shadowed = RenderPlume(method, true, 0.5);
  const Frame unshadowed = RenderPlume(method, true, 0.0);
  if (!iso.Image || !shadowed.Image || !unshadowed.Image)
  {
    return 1;
  }
  Check(iso.Errors + shadowed.Errors + unshadowed.Errors == 0, "no errors");
  vtkDataArray* a = iso.Image->GetPointData()->GetScalars();
  vtkDataArray* b = shadowed.Image->GetPointData()->GetScalars();
  vtkDataArray* c = unshadowed.Image->GetPointData()->GetScalars();
  double signal = 0, error = 0;
  long long compared = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    if (std::abs(iso.Depth->GetValue(i) - shadowed.Depth->GetValue(i)) > 1e-6)
    {
      continue; // the plume in front: view rays of different lengths
    }
    ++compared;
    for (int k = 0; k < 3; ++k)
    {
      signal += std::pow(c->GetComponent(i, k) - a->GetComponent(i, k), 2);
      error += std::pow(b->GetComponent(i, k) - a->GetComponent(i, k), 2);
    }
  }
  const double relative = std::sqrt(error / std::max(signal, 1e-30));
  std::printf("%s: %lld of %lld pixels compared; the plume's shadow signal rms %.3g, the volume's "
              "shadow error rms %.3g: %.4f of the signal (bound %.4f)\n",
    method.c_str(), compared, static_cast<long long>(a->GetNumberOfTuples()),
    std::sqrt(signal / std::max<long long>(3 * compared, 1)),
    std::sqrt(error / std::max<long long>(3 * compared, 1)), relative, bound);
  Check(compared > a->GetNumberOfTuples() / 2, "most pixels compared");
  Check(signal > 0, "the plume casts a shadow into the medium");
  Check(relative <= bound, "the volume's shadows are the isosurface's");
  return pss::test::Failures() != 0;
}
