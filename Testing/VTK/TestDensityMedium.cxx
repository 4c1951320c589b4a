// A density volume medium (vtkScatteringMedium DENSITY_VOLUME) against the test's own
// quadrature. A box of constant density sigma_t around the camera, a sun from straight above,
// no occluders: each pixel's in-scattering is
//   E albedo f Integral_0^min(s, t_exit) sigma exp(-sigma t) exp(-sigma (y_top - y(t))) dt,
// the light attenuated from the box's top face, the view from the eye; 8-point Gauss-Legendre
// over 64 panels in double. Ray-marched within 0.2% relative RMS, prefiltered within 1%. With
// occluders in a smoke field the prefiltered default against ray marching at 2048 steps, and
// one ray per 2x2 pixels against every pixel's own; a grid of density 1 in density 1 outside
// is the homogeneous medium under a spot; a spot light is ray-marched by the prefiltered pass
// with one warning. Density 0 is vacuum, a density changed in place is the
// next frame's pixel for pixel, and each bad input (none, no such array, 1 point, NaN and
// negative values, zero spacing, a grid outside the view) gives one warning and a finite image.
#include "pssTestEvents.h"
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "ScatteringPhysics.h"

#include "vtkFloatArray.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

using namespace pss::test;

namespace
{
constexpr double Sigma = 0.08, Albedo = 0.7, G = 0.3;
// The box: the camera (0, 4, 11) inside, its top at y 6.
const glm::dvec3 Lower(-15.0, -10.0, -15.0), Upper(15.0, 6.0, 15.0);
/// The shafts' bounds: 1.3 times the 0.0127 and 0.0368 measured (docs/accuracy.md,
/// "Density volume").
constexpr double SpheresBound = 0.017, ScaffoldBound = 0.048;

/// A density image over [Lower, Upper], @p n points along each axis, every value @p rho.
vtkSmartPointer<vtkImageData> Box(int n, double rho, const char* name = "density")
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetOrigin(Lower.x, Lower.y, Lower.z);
  const glm::dvec3 spacing = (Upper - Lower) / double(std::max(n - 1, 1));
  image->SetSpacing(spacing.x, spacing.y, spacing.z);
  vtkNew<vtkFloatArray> values;
  values->SetName(name);
  values->SetNumberOfTuples(vtkIdType(n) * n * n);
  values->FillValue(float(rho));
  image->GetPointData()->SetScalars(values);
  return image;
}

/// Where the ray from @p eye (inside the box) along @p omega leaves it.
double ExitDistance(const glm::dvec3& eye, const glm::dvec3& omega)
{
  double t = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
  {
    if (omega[i] != 0.0)
    {
      t = std::min(t, ((omega[i] > 0.0 ? Upper[i] : Lower[i]) - eye[i]) / omega[i]);
    }
  }
  return t;
}

double Largest(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  double largest = 0.0;
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    largest = std::max(largest, a->GetRange(c)[1]);
  }
  return largest;
}

void SetMedium(vtkScatteringPass* pass, vtkImageData* density)
{
  vtkScatteringMedium* medium = pass->GetMedium();
  medium->SetExtinctionModeToAbsolute();
  medium->SetExtinction(Sigma);
  medium->SetAlbedo(Albedo);
  medium->SetAnisotropy(G);
  medium->SetDensityModeToVolume();
  medium->SetDensityVolume(density);
  pass->SetOutputModeToInScattering();
}

/// The sun from straight above.
void Overhead(ScatteringView& v)
{
  vtkLight* l = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  l->SetPosition(0.0, 1.0, 0.0);
  l->SetFocalPoint(0.0, 0.0, 0.0);
  l->SetColor(1.0, 0.8, 0.5);
  l->SetIntensity(1.5);
}

/// The constant box against its closed form: ray-marched 0.2%, prefiltered 1%.
void ConstantBox()
{
  const glm::dvec3 irradiance(1.5, 1.2, 0.75);
  vtkNew<vtkRayMarchedScatteringPass> raymarched;
  raymarched->SetStepCount(1024);
  vtkNew<vtkPrefilteredScatteringPass> prefiltered;
  for (vtkScatteringPass* pass :
    { static_cast<vtkScatteringPass*>(raymarched), static_cast<vtkScatteringPass*>(prefiltered) })
  {
    ScatteringView v;
    if (!v.Setup("", pass, 160, 90))
    {
      return;
    }
    Overhead(v);
    SetMedium(pass, Box(33, 1.0));
    vtkNew<EventCounter> events;
    events->Observe(pass);
    const auto image = v.Render();
    v.Render();
    const glm::dvec3 travel = v.LightDirection();
    const auto expected = CoreImage(v, [&](const glm::dvec3& eye, const glm::dvec3& omega, double s) {
      const double phase = pss::HenyeyGreensteinPhase(G, glm::dot(travel, -omega));
      const double integral = Integrate(
        [&](double t) {
          const double y = eye.y + t * omega.y;
          return Sigma * std::exp(-Sigma * t) * std::exp(-Sigma * (Upper.y - y));
        },
        std::min(s, ExitDistance(eye, omega)));
      return Albedo * irradiance * phase * integral;
    });
    const double error = RelativeError(image, expected);
    const bool marched = pass == raymarched.GetPointer();
    std::printf("%s, a constant density box under the sun: relative RMS %.2e\n", pass->GetClassName(), error);
    Check(pass->GetLastFrame()->GetScattered(), "the frame scattered");
    Check(error < (marched ? 2e-3 : 1e-2), marched ? "ray-marched within 0.2%" : "prefiltered within 1%");
    Check(!pass->GetLastFrame()->GetRayMarched(), "the method renders the medium itself");
    Check(events->Warnings == 0 && events->Errors == 0, "the medium renders silently");
    Check(GLErrors(v.Window) == 0, "no GL error");
  }
}

/// The scenes' smoke over a built-in scene's bounds, 48^3 points.
vtkSmartPointer<vtkImageData> Smoke(vtkRenderer* renderer)
{
  double b[6];
  renderer->ComputeVisiblePropBounds(b);
  return pss::scenes::SmokeField(b, 48);
}

/// Shafts through the smoke: the prefiltered default against ray marching at 2048 steps.
void Shadowed(const char* scene, double bound)
{
  vtkNew<vtkRayMarchedScatteringPass> reference;
  reference->SetStepCount(2048);
  vtkNew<vtkPrefilteredScatteringPass> prefiltered;
  vtkSmartPointer<vtkImageData> images[2];
  int i = 0;
  for (vtkScatteringPass* pass :
    { static_cast<vtkScatteringPass*>(reference), static_cast<vtkScatteringPass*>(prefiltered) })
  {
    ScatteringView v;
    v.Adaptive = true; // the prefiltered pass's default quality
    if (!v.Setup(scene, pass, 320, 180))
    {
      return;
    }
    vtkScatteringMedium* medium = pass->GetMedium();
    medium->SetDensityModeToVolume();
    medium->SetDensityVolume(Smoke(v.Renderer));
    medium->SetOpticalDepth(2.0);
    pass->SetOutputModeToInScattering();
    images[i++] = v.Render();
    Check(!pass->GetLastFrame()->GetRayMarched() || pass == reference.GetPointer(),
      "the prefiltered pass renders the medium itself");
    Check(GLErrors(v.Window) == 0, "no GL error");
  }
  const double error = RelativeError(images[1], images[0]);
  std::printf("the %s's shafts through smoke: prefiltered against ray marching, relative RMS %.2e\n",
    scene, error);
  Check(error < bound, "prefiltered within its bound of ray marching");
}

/// One ray per 2x2 pixels: the blend's pixels carry the grid's transmittance to their surface
/// too (the composited image within 2% of every pixel's own ray).
void Upsampled()
{
  vtkSmartPointer<vtkImageData> images[2];
  for (int n = 1; n <= 2; ++n)
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    ScatteringView v;
    if (!v.Setup("spheres", pass, 320, 180))
    {
      return;
    }
    pass->GetMedium()->SetDensityModeToVolume();
    pass->GetMedium()->SetDensityVolume(Smoke(v.Renderer));
    pass->GetMedium()->SetOpticalDepth(2.0);
    pass->SetImageSampleDistance(n);
    images[n - 1] = v.Render();
    Check(pass->GetLastFrame()->GetImageSampleDistance() == n, "the sample distance asked for");
    Check(GLErrors(v.Window) == 0, "no GL error");
  }
  const double error = RelativeError(images[1], images[0]);
  std::printf("one ray per 2x2 pixels in smoke: relative RMS %.2e of every pixel's own\n", error);
  Check(error < 0.02, "the upsampled image within 2% of the full one");
}

/// A point light outside a grid of density 1 in a medium of density 1 outside it: the light
/// crosses the outside density to the grid and the grid's in the map, which together are the
/// homogeneous medium's exp(-sigma_t d), so the image is the homogeneous medium's.
void PositionalThroughGrid()
{
  vtkSmartPointer<vtkImageData> images[2];
  for (int density = 0; density < 2; ++density)
  {
    vtkNew<vtkRayMarchedScatteringPass> pass;
    pass->SetStepCount(512);
    ScatteringView v;
    if (!v.Setup("", pass, 96, 54))
    {
      return;
    }
    vtkLight* l = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
    l->SetPositional(true);
    l->SetConeAngle(30.0);
    l->SetPosition(1.0, 40.0, 2.0); // far above the box: its map is made
    l->SetFocalPoint(0.0, 0.0, 0.0);
    l->SetIntensity(400.0);
    SetMedium(pass, density ? Box(17, 1.0).GetPointer() : nullptr);
    if (density)
    {
      pass->GetMedium()->SetOutsideDensity(1.0);
    }
    else
    {
      pass->GetMedium()->SetDensityModeToHomogeneous();
    }
    images[density] = v.Render();
    Check(GLErrors(v.Window) == 0, "no GL error");
  }
  const double error = RelativeError(images[1], images[0]);
  std::printf("a point light through a grid of density 1 in density 1 outside: %.2e of the "
              "homogeneous medium's\n", error);
  Check(error < 1e-2, "the light crosses the outside density and the grid once each");
}

/// A spot light in the smoke: the prefiltered pass ray-marches it, saying so once.
void Positional()
{
  vtkNew<vtkPrefilteredScatteringPass> pass;
  ScatteringView v;
  if (!v.Setup("", pass, 64, 36))
  {
    return;
  }
  vtkLight* l = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  l->SetPositional(true);
  l->SetConeAngle(30.0);
  l->SetPosition(1.0, 40.0, 2.0); // far above the box: within 84 degrees of its axis, a map
  l->SetFocalPoint(0.0, 0.0, 0.0);
  SetMedium(pass, Box(17, 1.0));
  vtkNew<EventCounter> events;
  events->Observe(pass);
  const auto image = v.Render();
  v.Render();
  Check(Finite(image) && Largest(image) > 0.0, "a finite image that scatters");
  Check(pass->GetLastFrame()->GetRayMarched(), "the prefiltered pass ray-marches it");
  std::printf("a spot light in a density volume: %d warning(s), \"%s\"\n", events->Warnings, events->Last.c_str());
  Check(events->Warnings == 1 && events->Last.find("density volume") != std::string::npos,
    "one warning, naming the density volume");
}

/// Without a DensityVolume the medium is the first visible volume's image, here a volume of
/// opacity 0 (nothing of its own shows or shadows): the same image as the image given.
void VolumeAsMedium()
{
  vtkSmartPointer<vtkImageData> images[2];
  for (int fromVolume = 0; fromVolume < 2; ++fromVolume)
  {
    vtkNew<vtkRayMarchedScatteringPass> pass;
    ScatteringView v;
    if (!v.Setup("", pass, 64, 36))
    {
      return;
    }
    Overhead(v);
    const auto density = Box(9, 1.0);
    SetMedium(pass, fromVolume ? nullptr : density.GetPointer());
    if (fromVolume)
    {
      vtkNew<vtkOpenGLGPUVolumeRayCastMapper> mapper;
      mapper->SetInputData(density);
      vtkNew<vtkPiecewiseFunction> opacity;
      opacity->AddPoint(0.0, 0.0);
      opacity->AddPoint(2.0, 0.0);
      vtkNew<vtkVolumeProperty> property;
      property->SetScalarOpacity(opacity);
      vtkNew<vtkVolume> volume;
      volume->SetMapper(mapper);
      volume->SetProperty(property);
      v.Renderer->AddVolume(volume);
    }
    vtkNew<EventCounter> events;
    events->Observe(pass);
    images[fromVolume] = v.Render();
    Check(events->Warnings == 0 && events->Errors == 0, "no warning");
    Check(GLErrors(v.Window) == 0, "no GL error");
  }
  const double error = RelativeError(images[1], images[0]);
  std::printf("a volume in the scene as the medium: %g from the image given\n", error);
  Check(error < 1e-6, "the volume's image is the medium");
}

/// Density 0 everywhere scatters nothing.
void Vacuum()
{
  vtkNew<vtkRayMarchedScatteringPass> pass;
  ScatteringView v;
  if (!v.Setup("", pass, 64, 36))
  {
    return;
  }
  Overhead(v);
  SetMedium(pass, Box(9, 0.0));
  const auto image = v.Render();
  std::printf("density 0: the largest in-scattering %g\n", Largest(image));
  Check(Largest(image) == 0.0, "density 0 is vacuum");
}

/// The density changed in place (its array's values, then Modified) is the next frame's, for
/// every pass: none keeps a stale grid, texture or light map. The frame after the change
/// equals a new pass's frame of the new density, pixel for pixel.
void Changed()
{
  for (int method = 0; method < 2; ++method)
  {
    vtkSmartPointer<vtkImageData> images[2];
    for (int fresh = 0; fresh < 2; ++fresh)
    {
      vtkSmartPointer<vtkScatteringPass> pass;
      if (method == 0)
      {
        pass = vtkSmartPointer<vtkRayMarchedScatteringPass>::New();
      }
      else
      {
        pass = vtkSmartPointer<vtkPrefilteredScatteringPass>::New();
      }
      ScatteringView v;
      if (!v.Setup("", pass, 64, 36))
      {
        return;
      }
      Overhead(v);
      const auto density = Box(9, fresh ? 0.4 : 1.0);
      SetMedium(pass, density);
      v.Render();
      if (!fresh)
      {
        vtkFloatArray::SafeDownCast(density->GetPointData()->GetScalars())->FillValue(0.4f);
        density->Modified();
      }
      images[fresh] = v.Render();
    }
    const double error = RelativeError(images[0], images[1]);
    std::printf("%s, the density changed in place: %g from a new pass's frame of it\n",
      method == 0 ? "vtkRayMarchedScatteringPass" : "vtkPrefilteredScatteringPass", error);
    Check(error == 0.0, "the changed density is rendered");
  }
}

/// One bad input: one warning naming @p what, a finite image.
void Bad(const char* label, vtkImageData* density, const char* array, const std::string& what)
{
  vtkNew<vtkRayMarchedScatteringPass> pass;
  ScatteringView v;
  if (!v.Setup("", pass, 64, 36))
  {
    return;
  }
  Overhead(v);
  SetMedium(pass, density);
  pass->GetMedium()->SetDensityArray(array);
  pass->GetMedium()->SetOutsideDensity(0.5);
  vtkNew<EventCounter> events;
  events->Observe(pass);
  const auto image = v.Render();
  v.Render();
  std::printf("%s: %d warning(s), \"%s\"\n", label, events->Warnings, events->Last.c_str());
  Check(Finite(image), "a finite image");
  Check(events->Warnings == 1 && events->Errors == 0 && events->Last.find(what) != std::string::npos,
    "one warning, saying what is wrong");
  Check(GLErrors(v.Window) == 0, "no GL error");
}

void BadInputs()
{
  Bad("no density volume", nullptr, nullptr, "no DensityVolume");
  Bad("no such array", Box(5, 1.0), "smoke", "no point array \"smoke\"");
  Bad("one point", Box(1, 1.0), nullptr, "at least 2 along each axis");
  auto spoilt = Box(5, 1.0);
  auto* values = vtkFloatArray::SafeDownCast(spoilt->GetPointData()->GetScalars());
  values->SetValue(3, std::numeric_limits<float>::quiet_NaN());
  values->SetValue(7, -2.0f);
  Bad("NaN and negative densities", spoilt, nullptr, "2 values that are NaN, infinite or below 0");
  auto flat = Box(5, 1.0);
  flat->SetSpacing(0.0, 1.0, 1.0);
  Bad("zero spacing", flat, nullptr, "spacing is not positive");
  auto away = Box(5, 1.0);
  away->SetOrigin(500.0, 500.0, 500.0);
  Bad("a grid outside the view", away, nullptr, "outside the view");
}
}

int main()
{
  ConstantBox();
  Shadowed("spheres", SpheresBound);
  Shadowed("scaffold", ScaffoldBound);
  Upsampled();
  PositionalThroughGrid();
  Positional();
  Vacuum();
  VolumeAsMedium();
  Changed();
  BadInputs();
  return Failures() != 0;
}
