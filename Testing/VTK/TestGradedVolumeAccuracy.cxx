// The prefiltered pass's graded volume shadows (the texels' visibility through the volumes in
// the filtered basis, VolumeVisibility.h) against ray marching with graded shadows, in the form
// of Rendering.Accuracy.*: the scattering-only image's RMSE at M 16 and M 32, over the RMS of
// the volume's shadow (the reference without it, against it; the whole image's RMS would
// hide a shadow that is a few percent of the light), beside the threshold's binary shadow
// measured the same way, and the cost of stages 1-2 graded and with the threshold.
//   TestGradedVolumeAccuracy CASE BOUND16 BOUND32
// CASE: sphere (a sphere of constant density over a floor: the chord's exp(-sigma d)), plume
// (Data/plume.vdb as a volume, the plume scene's), thinplume (the same at a tenth of the
// opacity); or oracle: stage 2's filtered basis read back against the core's
// (pss::GradedTexelBasis over the pass's own rectified and transmittance maps).
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"
#include "vtkScatteringImageMetrics.h"
#include "vtkScatteringReadBack.h"

#include "Rectification.h"
#include "ScatteringOracle.h"
#include "VolumeVisibility.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeCollection.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace pss::test;

namespace
{
const int Width = 320, Height = 180;

/// A sphere of radius 1 at (0, 1.6, 0), opacity 0.5 per unit distance inside (a 41^3 grid
/// over its box, the scalar 1 inside and 0 outside), over a floor, under a sun from above.
void AddSphere(ScatteringView& v)
{
  vtkNew<vtkImageData> image;
  const int n = 41;
  image->SetDimensions(n, n, n);
  image->SetSpacing(2.2 / (n - 1), 2.2 / (n - 1), 2.2 / (n - 1));
  image->SetOrigin(-1.1, 0.5, -1.1);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    const double r = std::sqrt(p[0] * p[0] + (p[1] - 1.6) * (p[1] - 1.6) + p[2] * p[2]);
    s->SetTuple1(i, r <= 1.0 ? 1.0 : 0.0);
  }
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(image);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.5);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  v.Renderer->AddVolume(volume);

  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-6.0, 0.0, -6.0);
  floor->SetPoint1(6.0, 0.0, -6.0);
  floor->SetPoint2(-6.0, 0.0, 6.0);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floor->GetOutputPort());
  vtkNew<vtkActor> floorActor;
  floorActor->SetMapper(floorMapper);
  v.Renderer->AddActor(floorActor);
}

/// Every volume's opacity nodes times @p k.
void ScaleOpacity(vtkRenderer* renderer, double k)
{
  vtkVolumeCollection* volumes = renderer->GetVolumes();
  volumes->InitTraversal();
  while (vtkVolume* volume = volumes->GetNextVolume())
  {
    vtkPiecewiseFunction* f = volume->GetProperty()->GetScalarOpacity();
    for (int i = 0; i < f->GetSize(); ++i)
    {
      double node[4];
      f->GetNodeValue(i, node);
      node[1] *= k;
      f->SetNodeValue(i, node);
    }
  }
}

bool Build(const std::string& name, ScatteringView& v, vtkScatteringPass* pass)
{
  if (name == "sphere" || name == "oracle")
  {
    v.Setup("", pass, Width, Height);
    AddSphere(v);
    vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
    light->SetPosition(0.35, 1.0, 0.2); // travels down, a little slanted
    light->SetFocalPoint(0.0, 0.0, 0.0);
    vtkCamera* camera = v.Renderer->GetActiveCamera();
    camera->SetPosition(0.0, 2.2, 8.0);
    camera->SetFocalPoint(0.0, 1.0, 0.0);
    camera->SetClippingRange(0.5, 30.0);
    return true;
  }
  v.Renderer->AutomaticLightCreationOff();
  pss::scenes::VdbSceneOptions options;
  options.File = pss::scenes::DataDirectory() + "/plume.vdb";
  options.Volume = true;
  std::string error;
  if (!pss::scenes::BuildVdbScene(options, v.Renderer, v.View, error))
  {
    Check(false, error.c_str());
    return false;
  }
  if (name == "thinplume")
  {
    ScaleOpacity(v.Renderer, 0.1);
  }
  pss::scenes::ApplyCamera(v.View, v.Renderer);
  v.Attach(pass, Width, Height);
  return true;
}

/// The milliseconds of stages 1-2 in the pass's last frame (shadow map, rectification,
/// volume transmittance, adaptive measurement, prefilter).
double Stages12(vtkScatteringPass* pass)
{
  double sum = 0.0;
  for (int i = 0; i < pass->GetLastFrame()->GetNumberOfStages(); ++i)
  {
    const std::string stage = pass->GetLastFrame()->GetStageName(i);
    sum += stage != "scene" && stage != "composite" ? pass->GetLastFrame()->GetStageMilliseconds(i) : 0.0;
  }
  return sum;
}

vtkSmartPointer<vtkImageData> Render(const std::string& name, vtkScatteringPass* pass,
  int mode = vtkScatteringMedium::VOLUME_SHADOWS_GRADED, ScatteringView* view = nullptr,
  double* stages12 = nullptr)
{
  ScatteringView own;
  ScatteringView& v = view ? *view : own;
  pass->GetMedium()->SetVolumeShadowMode(mode);
  if (!Build(name, v, pass))
  {
    return nullptr;
  }
  pass->GetMedium()->SetExtinctionModeToAbsolute();
  pass->GetMedium()->SetExtinction(0.08);
  pass->SetOutputModeToInScattering();
  vtkSmartPointer<vtkImageData> image = v.Render();
  Check(pass->GetLastFrame()->GetScattered(), "the frame has scattering");
  Check(GLErrors(v.Window) == 0, "no GL error");
  Check(Finite(image), "a finite image");
  if (stages12)
  {
    *stages12 = Stages12(pass); // while the window, and its timer queries, live
    std::printf("   ");
    for (int i = 0; i < pass->GetLastFrame()->GetNumberOfStages(); ++i)
    {
      std::printf(" %s %.1f ms;", pass->GetLastFrame()->GetStageName(i), pass->GetLastFrame()->GetStageMilliseconds(i));
    }
    std::printf("\n");
  }
  return image;
}

/// Stage 2 read back against the core's prefilter of the same maps with graded texels.
int Oracle()
{
  vtkNew<vtkPrefilteredScatteringPass> pass;
  pass->TimingOn();
  ScatteringView v;
  const int columns = 256, rows = 160;
  Tune(pass, [&](pss::PrefilterSettings& s) {
    s.ShadowMapSize[0] = columns;
    s.ShadowMapSize[1] = rows;
    s.StoragePrecision = 32;
    s.Rectification = pss::RectificationMode::Reprojection;
  });
  if (!Render("oracle", pass, vtkScatteringMedium::VOLUME_SHADOWS_GRADED, &v))
  {
    return 1;
  }
  v.Window->MakeCurrent();
  pss::RectifiedShadowMap map;
  pss::FilteredBasis gpu;
  const pss::LightTransmittanceMap* volumes = vtkScatteringReadBack::VolumeTransmittance(pass);
  if (!vtkScatteringReadBack::RectifiedShadowMap(pass, map) ||
    !vtkScatteringReadBack::FilteredBasis(pass, gpu) || !volumes)
  {
    Check(false, "the maps read back");
    return 1;
  }
  const pss::Rectification& rect = *vtkScatteringReadBack::LastRectification(pass);
  const std::vector<double>& forms = vtkScatteringReadBack::RowTexelDistanceForms(pass);
  const auto rowBoundaries = RowBoundaries(forms, columns);
  const int m = pass->GetSettings().Coefficients;
  const pss::FilteredBasis plain = pss::Prefilter(map, rowBoundaries, m,
    pass->GetSettings().Regions, pass->GetMedium()->GetExtinction(), pass->GetSettings().DepthOffset);
  const pss::FilteredBasis cpu = pss::Prefilter(map, rowBoundaries, m,
    pass->GetSettings().Regions, pass->GetMedium()->GetExtinction(), pass->GetSettings().DepthOffset,
    pss::GradedTexelBasis(*volumes, rect, columns, rows, m));
  std::vector<double> errors;
  double graded = 0.0;
  for (size_t i = 0; i < cpu.Values.size(); ++i)
  {
    errors.push_back(std::abs(gpu.Values[i] - cpu.Values[i]));
    graded = std::max(graded, double(std::abs(cpu.Values[i] - plain.Values[i])));
  }
  std::sort(errors.begin(), errors.end());
  const double p999 = errors[size_t(0.999 * (errors.size() - 1))], worst = errors.back();
  std::printf("oracle: filtered basis |GPU - core| 99.9%% %.2e, max %.2e; the volume moves the "
              "core's basis by up to %.3f\n", p999, worst, graded);
  // The volume's steps change the basis where its shadow falls.
  Check(graded > 0.1, "the volume's transmittance is in the basis");
  // fp32 depths, weights and sums and the GPU's trilinear filter against double: measured
  // 9.0e-5 (99.9%) and 1.2e-4 (every value). A step whose middle lands on the other side of
  // the surface's depth in float would move a texel by that step's weight: none here.
  Check(p999 < 3e-4, "stage 2 matches the core (99.9th percentile)");
  Check(worst < 1e-3, "stage 2 matches the core (every value)");
  return Failures() != 0;
}
}

int main(int argc, char* argv[])
{
  const std::string name = argc > 1 ? argv[1] : "sphere";
  if (name == "oracle")
  {
    return Oracle();
  }
  const double bound16 = argc > 2 ? std::atof(argv[2]) : 0.05;
  const double bound32 = argc > 3 ? std::atof(argv[3]) : bound16;

  vtkNew<vtkRayMarchedScatteringPass> reference;
  reference->SetStepCount(1024);
  reference->SetShadowMapSize(4096, 4096);
  const auto ref = Render(name, reference);
  // The volume's shadow: the reference without it (VolumeShadowMode OFF) against it.
  vtkNew<vtkRayMarchedScatteringPass> unshadowed;
  unshadowed->SetStepCount(1024);
  unshadowed->SetShadowMapSize(4096, 4096);
  const auto lit = Render(name, unshadowed, vtkScatteringMedium::VOLUME_SHADOWS_OFF);
  if (!ref || !lit)
  {
    return 1;
  }
  const double shadow = RelativeError(lit, ref);
  std::printf("%s, %dx%d, against ray marching with graded shadows (1024 steps, 4096^2 map), "
              "errors relative to the volume's shadow (its relative RMSE %.4f):\n",
    name.c_str(), Width, Height, shadow);
  Check(shadow > 0.01, "the volume casts a shadow into the medium");
  for (int m : { 16, 32 })
  {
    double errors[2] = { 0.0, 0.0 }, milliseconds[2] = { 0.0, 0.0 };
    for (int mode : { vtkScatteringMedium::VOLUME_SHADOWS_GRADED, vtkScatteringMedium::VOLUME_SHADOWS_THRESHOLD })
    {
      vtkNew<vtkPrefilteredScatteringPass> pass;
      pass->TimingOn();
      Tune(pass, [&](pss::PrefilterSettings& s) {
        s.Coefficients = m;
        s.StoragePrecision = 32;
      });
      const bool graded = mode == vtkScatteringMedium::VOLUME_SHADOWS_GRADED;
      const auto image = Render(name, pass, mode, nullptr, &milliseconds[graded ? 0 : 1]);
      errors[graded ? 0 : 1] = RelativeError(image, ref) / shadow;
    }
    std::printf("  M %2d: RMSE over the shadow's graded %.4f (bound %.3f), threshold %.4f; stages 1-2 "
                "%.1f ms graded, %.1f ms threshold\n",
      m, errors[0], m == 16 ? bound16 : bound32, errors[1], milliseconds[0], milliseconds[1]);
    Check(errors[0] < (m == 16 ? bound16 : bound32), "graded within its bound");
    Check(errors[0] < errors[1], "graded nearer the reference than the binary shadow");
  }
  return Failures() != 0;
}
