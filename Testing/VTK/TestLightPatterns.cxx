// Light patterns (gobos, Sec. 6.2): a spot's slide or a directional light's tiling
// weights the light along each light ray, per colour channel. The ray-marched pass against
// the core's exact integral where nothing shadows (pss::UnshadowedInScattering with the
// pattern), the prefiltered pass against both, the pattern's semantics (a uniform colour
// scales the channels of the image without one; the pattern is the light's LIGHT_TEXTURE key),
// and the messages for what cannot be used.
// Usage: TestLightPatterns directional|spot BOUND PREFILTERED_BOUND
//   BOUND: on the relative RMSE of both passes against the core where unshadowed;
//   PREFILTERED_BOUND: on the prefiltered pass's relative RMSE against 4096 steps, shadowed.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "vtkActor.h"
#include "vtkInformation.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkUnsignedCharArray.h"

#include "LightShadowProjection.h"
#include "SceneLight.h"

#include <cstdio>
#include <cstdlib>

using namespace pss::test;

namespace
{
bool Spot = false;

/// A 64 x 32 RGB image whose channels differ: red stripes, a green ramp up, a blue ramp
/// across.
vtkSmartPointer<vtkImageData> StripedPattern()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(64, 32, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(64 * 32);
  for (int j = 0; j < 32; ++j)
  {
    for (int i = 0; i < 64; ++i)
    {
      rgb->SetTuple3(j * 64 + i, (i / 8) % 2 ? 255 : 40, 255 * j / 31, 255 - 255 * i / 63);
    }
  }
  image->GetPointData()->SetScalars(rgb);
  return image;
}

/// The striped pattern's red channel as grey, in float; with @p tint, its blue channel a
/// millionth larger, so that it is not grey (three channels carry it).
vtkSmartPointer<vtkImageData> GreyPattern(bool tint)
{
  vtkSmartPointer<vtkImageData> stripes = StripedPattern();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(64, 32, 1);
  vtkNew<vtkFloatArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(64 * 32);
  for (vtkIdType i = 0; i < 64 * 32; ++i)
  {
    const double v = stripes->GetPointData()->GetScalars()->GetComponent(i, 0) / 255.0;
    rgb->SetTuple3(i, v, v, tint ? v * (1.0 + 1e-6) + 1e-7 : v);
  }
  image->GetPointData()->SetScalars(rgb);
  return image;
}

/// A one-pixel image of the colour (r, g, b), in float.
vtkSmartPointer<vtkImageData> UniformPattern(double r, double g, double b)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(1, 1, 1);
  vtkNew<vtkFloatArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->InsertNextTuple3(r, g, b);
  image->GetPointData()->SetScalars(rgb);
  return image;
}

/// The view's light: a spot from above (30 degrees, with falloff), or the directional one.
void MakeLight(ScatteringView& v)
{
  vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  light->SetIntensity(3.0);
  if (!Spot)
  {
    return;
  }
  light->PositionalOn();
  light->SetPosition(0.5, 4.5, 0.5);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetConeAngle(30.0);
  light->SetExponent(1.0);
  light->SetAttenuationValues(0.2, 0.0, 0.1);
}

/// The view's scattering light projects @p image (none for nullptr): its LIGHT_TEXTURE.
void SetPattern(ScatteringView& v, vtkImageData* image)
{
  vtkInformation* info = vtkScatteringGeometry::FindScatteringLight(v.Renderer)->GetInformation();
  if (image)
  {
    info->Set(vtkScatteringPass::LIGHT_TEXTURE(), image);
  }
  else
  {
    info->Remove(vtkScatteringPass::LIGHT_TEXTURE());
  }
}

/// A ground plane under the empty view's camera: rays end on it, nothing shadows the medium.
void AddGround(ScatteringView& v)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-6, 0, -6);
  plane->SetPoint1(6, 0, -6);
  plane->SetPoint2(-6, 0, 6);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  v.Renderer->AddActor(actor);
}

/// The core's exact unshadowed in-scattering of the patterned light for every pixel of the
/// last captured frame, the pattern placed as the pass places it.
vtkSmartPointer<vtkImageData> CoreImage(ScatteringView& v, vtkScatteringPass* pass, vtkImageData* pattern)
{
  int size[2];
  v.Capture->GetSize(size);
  vtkCamera* camera = v.Renderer->GetActiveCamera();
  pss::SceneLight light =
    vtkScatteringGeometry::GetSceneLight(vtkScatteringGeometry::FindScatteringLight(v.Renderer));
  auto core = std::make_shared<pss::LightPattern>();
  int dims[3];
  pattern->GetDimensions(dims);
  core->Width = dims[0];
  core->Height = dims[1];
  vtkDataArray* scalars = pattern->GetPointData()->GetScalars();
  const double scale = scalars->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      core->Rgb.push_back(float(scale * scalars->GetComponent(i, c)));
    }
  }
  light.Pattern = core;
  double bounds[6];
  v.Renderer->ComputeVisiblePropBounds(bounds);
  pss::PlaceDirectionalPattern(light,
    vtkScatteringGeometry::GetCameraFrustum(camera, double(size[0]) / size[1]), bounds,
    pass->GetLightTextureWidth());
  return pss::test::CoreImage(v, light, pass->GetLastFrame()->GetEffectiveExtinction(), pass->GetMedium()->GetAnisotropy(), 1e-7);
}

/// The mean of one channel.
double ChannelMean(vtkImageData* image, int c)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  double sum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    sum += a->GetComponent(i, c);
  }
  return sum / double(a->GetNumberOfTuples());
}

/// rms(image_c - factor_c reference_c) / rms(reference) over the three channels.
double ScaledError(vtkImageData* image, vtkImageData* reference, const double factor[3])
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  vtkDataArray* b = reference->GetPointData()->GetScalars();
  double error = 0.0, norm = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = a->GetComponent(i, c) - factor[c] * b->GetComponent(i, c);
      error += d * d;
      norm += b->GetComponent(i, c) * b->GetComponent(i, c);
    }
  }
  return norm > 0.0 ? std::sqrt(error / norm) : 1.0;
}
}

int main(int argc, char* argv[])
{
  const std::string which = argc > 1 ? argv[1] : "";
  const double bound = argc > 2 ? std::atof(argv[2]) : 0.0;
  const double prefilteredBound = argc > 3 ? std::atof(argv[3]) : 0.0;
  if ((which != "spot" && which != "directional") || !(bound > 0.0) || !(prefilteredBound > 0.0))
  {
    std::fprintf(stderr, "usage: TestLightPatterns directional|spot BOUND PREFILTERED_BOUND\n");
    return 2;
  }
  Spot = which == "spot";
  vtkSmartPointer<vtkImageData> stripes = StripedPattern();
  vtkNew<EventCounter> events;

  // 1. Unshadowed (a ground plane under the light): both passes against the core.
  {
    vtkNew<vtkRayMarchedScatteringPass> pass;
    events->Observe(pass);
    ScatteringView v;
    v.Setup("", pass, 160, 90);
    AddGround(v);
    MakeLight(v);
    pass->SetOutputModeToInScattering();
    pass->ShadowsOff();
    pass->SetStepCount(1024);
    pass->GetMedium()->SetAnisotropy(0.3);
    SetPattern(v, stripes);
    vtkSmartPointer<vtkImageData> gpu = v.Render();
    Check(Finite(gpu) && GLErrors(v.Window) == 0, "finite, no GL error");
    vtkSmartPointer<vtkImageData> core = CoreImage(v, pass, stripes);
    SetPattern(v, nullptr);
    vtkSmartPointer<vtkImageData> plain = v.Render();
    const double error = RelativeError(gpu, core);
    const double change = RelativeError(plain, gpu);
    std::printf("%s, unshadowed, ray marched: relative RMSE %.5f against the core (bound %.5f); "
                "the pattern changes the image by %.3f; channel means %.4g %.4g %.4g (core %.4g "
                "%.4g %.4g)\n",
      which.c_str(), error, bound, change, ChannelMean(gpu, 0), ChannelMean(gpu, 1),
      ChannelMean(gpu, 2), ChannelMean(core, 0), ChannelMean(core, 1), ChannelMean(core, 2));
    Check(error <= bound, "the march converges to the exact patterned integral");
    Check(change > 0.2, "the pattern shows");
    Check(std::abs(ChannelMean(core, 0) - ChannelMean(core, 1)) > 0.05 * ChannelMean(core, 0),
      "its channels differ");

    vtkNew<vtkPrefilteredScatteringPass> prefiltered;
    events->Observe(prefiltered);
    ScatteringView p;
    p.Setup("", prefiltered, 160, 90);
    AddGround(p);
    MakeLight(p);
    prefiltered->SetOutputModeToInScattering();
    prefiltered->GetMedium()->SetAnisotropy(0.3);
    SetPattern(p, stripes);
    vtkSmartPointer<vtkImageData> composite = p.Render();
    const double prefilteredError = RelativeError(composite, core);
    std::printf("%s, unshadowed, prefiltered: relative RMSE %.5f against the core (bound %.5f)\n",
      which.c_str(), prefilteredError, bound);
    Check(Finite(composite) && GLErrors(p.Window) == 0, "prefiltered: finite, no GL error");
    Check(prefilteredError <= bound, "the prefix sums carry the pattern");
  }

  // 2. Shadowed, over the spheres: the prefiltered pass against ray marching, both patterned;
  //    a uniform colour scales the channels; a light's own key overrides the pass's texture.
  {
    vtkNew<vtkRayMarchedScatteringPass> pass;
    events->Observe(pass);
    ScatteringView v;
    v.Setup("spheres", pass, 160, 90);
    MakeLight(v);
    pass->SetOutputModeToInScattering();
    pass->SetStepCount(4096);
    SetPattern(v, stripes);
    vtkSmartPointer<vtkImageData> reference = v.Render();

    vtkNew<vtkPrefilteredScatteringPass> prefiltered;
    events->Observe(prefiltered);
    ScatteringView p;
    p.Setup("spheres", prefiltered, 160, 90);
    MakeLight(p);
    prefiltered->SetOutputModeToInScattering();
    // A directional light's pattern takes the reprojection (Auto): so does the image without.
    Tune(prefiltered, [](pss::PrefilterSettings& s) { s.Rectification = pss::RectificationMode::Reprojection; });
    vtkSmartPointer<vtkImageData> plain = p.Render();
    SetPattern(v, nullptr);
    const double plainError = RelativeError(plain, v.Render());
    SetPattern(p, stripes);
    vtkSmartPointer<vtkImageData> image = p.Render();
    const double error = RelativeError(image, reference);
    std::printf("%s, shadowed, prefiltered (M 16): relative RMSE %.5f against 4096 steps (bound "
                "%.5f); without the pattern %.5f\n",
      which.c_str(), error, prefilteredBound, plainError);
    Check(Finite(image) && GLErrors(p.Window) == 0, "shadowed: finite, no GL error");
    Check(error <= prefilteredBound, "within the bound of the reference");

    const double factor[3] = { 1.0, 0.5, 0.25 };
    SetPattern(p, UniformPattern(factor[0], factor[1], factor[2]));
    const double uniform = ScaledError(p.Render(), plain, factor);
    std::printf("%s, a uniform (1, 0.5, 0.25) pattern against the image without one, scaled: "
                "%.6f\n", which.c_str(), uniform);
    Check(uniform <= 2e-3, "a uniform pattern scales each channel");

    // A grey pattern takes one channel instead of three: the same image either way.
    SetPattern(p, GreyPattern(false));
    vtkSmartPointer<vtkImageData> oneChannel = p.Render();
    SetPattern(p, GreyPattern(true));
    vtkSmartPointer<vtkImageData> threeChannels = p.Render();
    const double channels = RelativeError(oneChannel, threeChannels);
    std::printf("%s, a grey pattern through one channel against three: %.2e\n", which.c_str(), channels);
    Check(channels <= 1e-4, "a grey pattern's one channel is the three channels' image");

    vtkLight* light = vtkScatteringGeometry::FindScatteringLight(p.Renderer);
    vtkSmartPointer<vtkImageData> red = UniformPattern(1.0, 0.0, 0.0);
    SetPattern(p, red);
    const double one[3] = { 1.0, 0.0, 0.0 };
    const double keyed = ScaledError(p.Render(), plain, one);
    std::printf("%s, a red pattern against the red channel of the image without one: %.6f\n",
      which.c_str(), keyed);
    Check(keyed <= 2e-3, "a red pattern keeps the red channel alone");
    SetPattern(p, nullptr);

    // What cannot be used: a volume (one error, the light scatters without it).
    vtkNew<EventCounter> bad;
    bad->Observe(prefiltered);
    auto volume = vtkSmartPointer<vtkImageData>::New();
    volume->SetDimensions(4, 4, 4);
    volume->AllocateScalars(VTK_FLOAT, 3);
    SetPattern(p, volume);
    vtkSmartPointer<vtkImageData> without = p.Render();
    p.Render();
    std::printf("%s, a 3D light texture: %d errors (%s)\n", which.c_str(), bad->Errors, bad->Last.c_str());
    Check(bad->Errors == 1, "one error for a 3D image");
    Check(Finite(without) && RelativeError(without, plain) < 1e-6, "rendered without the pattern");
    if (Spot)
    {
      // A point light cannot project one: a warning.
      SetPattern(p, stripes);
      light->SetConeAngle(120.0);
      p.Render();
      std::printf("point light: %d warnings (%s)\n", bad->Warnings, bad->Last.c_str());
      Check(bad->Warnings == 1, "one warning for a point light's pattern");
    }
    events->Errors -= bad->Errors;
    events->Warnings -= bad->Warnings;
  }
  Check(events->Errors == 0 && events->Warnings == 0, "no other VTK error or warning");
  if (events->Errors || events->Warnings)
  {
    std::fprintf(stderr, "last message: %s\n", events->Last.c_str());
  }
  return Failures() != 0;
}
