// The passes at the extremes and with bad input. Each case renders three frames
// with the prefiltered pass and one with the ray-marched reference (512 steps) in the same
// set-up, scattering only, and checks:
//  - every pixel of both, and of the composited frame, is finite;
//  - no GL error, and exactly the VTK errors and warnings the case expects, from the
//    prefiltered pass over its three frames (a message once, not once per frame);
//  - the prefiltered image is within the case's bound of the reference. The error is
//    rms(prefiltered - reference) / rms(unshadowed), the unshadowed in-scattering (the
//    ray-marched pass without shadows: the closed form) as the scale, so that it stays
//    defined where the reference is 0 (a camera in shadow). Where the unshadowed light is 0
//    too (no medium) both images must be exactly 0.
// Usage: TestExtremeFrames CASE (the cases are listed at the end; ctest runs each).
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkLightCollection.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <functional>
#include <limits>
#include <map>

using namespace pss::test;

namespace
{
struct Case
{
  std::string Scene = "spheres";
  int Width = 160;
  int Height = 90;
  std::function<void(ScatteringView&)> View;             ///< camera, light, props (every pass)
  std::function<void(vtkScatteringPass*)> Medium;        ///< every pass
  std::function<void(vtkPrefilteredScatteringPass*)> Method; ///< the prefiltered pass only
  /// On the error against the reference; < 0: no reference. 0.005 is about 1.5 times what
  /// the default view measured (0.0031); the cases that measure more state their own.
  double Bound = 0.005;
  int Errors = 0;         ///< VTK errors the prefiltered pass raises
  int Warnings = 0;       ///< and warnings
  const char* Says = "";  ///< a phrase its last message holds
  bool Scattered = true;  ///< GetLastFrame()->GetScattered()
  /// Further checks, after the frames, with the prefiltered pass's view.
  std::function<void(ScatteringView&, vtkPrefilteredScatteringPass*)> Extra;
};

double Rms(vtkImageData* a, vtkImageData* b = nullptr)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b ? b->GetPointData()->GetScalars() : nullptr;
  double sum = 0.0;
  for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
  {
    const double d = x->GetVariantValue(i).ToDouble() - (y ? y->GetVariantValue(i).ToDouble() : 0.0);
    sum += d * d;
  }
  return std::sqrt(sum / std::max<vtkIdType>(1, x->GetNumberOfValues()));
}


/// A view of @p c's scene through @p pass, with the case's view and medium applied.
bool Prepare(const Case& c, ScatteringView& v, vtkScatteringPass* pass)
{
  if (!v.Setup(c.Scene, pass, c.Width, c.Height))
  {
    return false;
  }
  if (c.View)
  {
    c.View(v);
  }
  pass->SetOutputModeToInScattering();
  if (c.Medium)
  {
    c.Medium(pass);
  }
  return true;
}

vtkSmartPointer<vtkImageData> Reference(const Case& c, bool shadows)
{
  vtkNew<vtkRayMarchedScatteringPass> pass;
  pass->SetStepCount(512);
  pass->SetShadows(shadows);
  ScatteringView v;
  Prepare(c, v, pass);
  vtkSmartPointer<vtkImageData> image = v.Render();
  Check(Finite(image), "the reference is finite");
  Check(GLErrors(v.Window) == 0, "no GL error in the reference");
  return image;
}

int Run(const Case& c)
{
  vtkNew<vtkPrefilteredScatteringPass> pass;
  vtkNew<EventCounter> events;
  events->Observe(pass);
  events->Observe(pass->GetMedium());
  ScatteringView v;
  if (!Prepare(c, v, pass))
  {
    return 1;
  }
  if (c.Method)
  {
    c.Method(pass);
  }
  vtkSmartPointer<vtkImageData> image;
  for (int frame = 0; frame < 3; ++frame)
  {
    image = v.Render();
    Check(Finite(image), "every pixel finite");
  }
  Check(GLErrors(v.Window) == 0, "no GL error");
  Check(pass->GetLastFrame()->GetScattered() == c.Scattered,
    c.Scattered ? "the frame scattered" : "the frame had no scattering");
  std::printf("errors %d (expected %d), warnings %d (expected %d)%s%s\n", events->Errors, c.Errors,
    events->Warnings, c.Warnings, events->Last.empty() ? "" : "; last: ", events->Last.c_str());
  Check(events->Errors == c.Errors && events->Warnings == c.Warnings,
    "the expected VTK errors and warnings, once each");
  Check(events->Last.find(c.Says) != std::string::npos, "the message says what happened");

  if (c.Bound >= 0.0)
  {
    vtkSmartPointer<vtkImageData> reference = Reference(c, true);
    vtkSmartPointer<vtkImageData> unshadowed = Reference(c, false);
    const double scale = Rms(unshadowed);
    if (scale > 0.0)
    {
      const double error = Rms(image, reference) / scale;
      std::printf("error %.5f of the unshadowed light (bound %.5f); rms %.4g, reference rms %.4g, "
                  "unshadowed rms %.4g\n",
        error, c.Bound, Rms(image), Rms(reference), scale);
      Check(error <= c.Bound, "within the bound of the ray-marched reference");
    }
    else
    {
      std::printf("no light scatters: rms %.4g, reference rms %.4g\n", Rms(image), Rms(reference));
      Check(Rms(image) == 0.0 && Rms(reference) == 0.0, "no medium: both images are 0");
    }
  }

  pass->SetOutputModeToImage();
  Check(Finite(v.Render()), "the composited frame is finite");
  Check(GLErrors(v.Window) == 0, "no GL error in the composited frame");
  if (c.Extra)
  {
    c.Extra(v, pass);
  }
  return Failures() != 0;
}

/// The camera's view direction and right axis in @p v.
glm::dvec3 Forward(ScatteringView& v)
{
  const pss::CameraFrustum f =
    vtkScatteringGeometry::GetCameraFrustum(v.Renderer->GetActiveCamera(), double(16) / 9);
  return f.Forward;
}

glm::dvec3 Rotated(const glm::dvec3& d, const glm::dvec3& axis, double degrees)
{
  return glm::dvec3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), axis) * glm::dvec4(d, 0.0));
}

/// Points the scene light so that it travels along @p travel.
void SetLightTravel(ScatteringView& v, const glm::dvec3& travel)
{
  vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetPosition(-travel.x, -travel.y, -travel.z);
}

/// The light at @p degrees from the view direction (0: travelling along it; 180: into the eye).
std::function<void(ScatteringView&)> LightFromView(double degrees)
{
  return [degrees](ScatteringView& v) {
    const glm::dvec3 forward = Forward(v);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    SetLightTravel(v, Rotated(forward, right, degrees));
  };
}

std::function<void(ScatteringView&)> Camera(glm::dvec3 position, glm::dvec3 focal)
{
  return [position, focal](ScatteringView& v) {
    vtkCamera* camera = v.Renderer->GetActiveCamera();
    camera->SetPosition(position.x, position.y, position.z);
    camera->SetFocalPoint(focal.x, focal.y, focal.z);
    camera->SetViewUp(0, 1, 0);
    v.Renderer->ResetCameraClippingRange();
  };
}

std::function<void(vtkScatteringPass*)> Absolute(double sigmaT)
{
  return [sigmaT](vtkScatteringPass* p) {
    p->GetMedium()->SetExtinctionModeToAbsolute();
    p->GetMedium()->SetExtinction(sigmaT);
  };
}

std::map<std::string, Case> Cases()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, Case> cases;
  Case c;

  // The medium. Bounds are about 1.5 times what was measured (docs/usage.md, the limits).
  cases["default"] = c;
  c = Case();
  c.Medium = Absolute(0.0);
  c.Scattered = false;
  cases["extinction-0"] = c;
  c = Case();
  c.Medium = Absolute(1e-9);
  c.Warnings = 1;
  c.Says = "under 1/255";
  cases["extinction-1e-9"] = c;
  c = Case();
  c.Medium = Absolute(1e6); // optical depth 1 within a micrometre of a scene of 10 units
  c.Warnings = 1;
  c.Says = "opaque";
  cases["extinction-opaque"] = c;
  c = Case();
  c.Medium = [](vtkScatteringPass* p) { p->GetMedium()->SetAlbedo(0.0); };
  c.Extra = [](ScatteringView& v, vtkPrefilteredScatteringPass* p) {
    // A pure absorber: no in-scattering, but the surfaces are attenuated.
    const double absorbed = MeanValue(v.Render());
    p->GetMedium()->SetExtinction(0.0);
    p->GetMedium()->SetExtinctionModeToAbsolute();
    const double clear = MeanValue(v.Render());
    std::printf("albedo 0: composited mean %.4f, without the medium %.4f\n", absorbed, clear);
    Check(absorbed < 0.9 * clear, "an absorbing medium attenuates the scene");
  };
  cases["albedo-0"] = c;
  c = Case();
  c.Medium = [](vtkScatteringPass* p) { p->GetMedium()->SetAlbedo(1.0); };
  cases["albedo-1"] = c;
  for (const double g : { -0.99, 0.99 })
  {
    c = Case();
    c.Medium = [g](vtkScatteringPass* p) { p->GetMedium()->SetAnisotropy(g); };
    cases[g < 0 ? "anisotropy-backward" : "anisotropy-forward"] = c;
  }

  // Scene scales, the clipping range scaled with them.
  for (const double k : { 1e-6, 1e-3, 1e3, 1e6 })
  {
    c = Case();
    c.View = [k](ScatteringView& v) { pss::scenes::ScaleScene(v.Renderer, k); };
    char name[32];
    std::snprintf(name, sizeof name, "scale-%g", k);
    cases[name] = c;
  }
  c = Case();
  c.View = [](ScatteringView& v) { v.Renderer->GetActiveCamera()->SetClippingRange(4e-6, 40.0); };
  // Measured 0.0219: the 24-bit depth buffer quantises the distance to a surface 10 units
  // away in steps of about 15% at this near plane, and both passes integrate to those wrong
  // distances (inside spheres, under the ground), where the band-limited visibility and the
  // exact one part. The clipping range is the user's to choose; docs/usage.md says so. With
  // Lanczos' factors (a shadow ramp twice as wide) 0.0335: bound 0.05.
  c.Bound = 0.05;
  cases["near-far-1e-7"] = c;

  // The light against the view: along it, into the eye, within 0.01 degrees of both, and
  // behind the camera.
  // Measured 0.0084 along the view, 0.073 into the eye and 0.035 at 30 degrees behind the
  // camera: the epipole, the method's weak spot (docs/accuracy.md).
  const std::map<double, double> epipoleBounds = { { 0.0, 0.013 }, { 0.01, 0.013 },
    { 179.99, 0.11 }, { 180.0, 0.11 }, { 30.0, 0.053 } };
  for (const auto& [degrees, bound] : epipoleBounds)
  {
    c = Case();
    c.View = LightFromView(degrees);
    c.Bound = bound;
    char name[48];
    std::snprintf(name, sizeof name, "light-%g-deg-from-view", degrees);
    cases[name] = c;
  }

  // The camera inside a sphere of the scene, and under the ground.
  c = Case();
  c.View = Camera({ 0.0, 1.0, 0.3 }, { 0.0, 1.0, -5.0 });
  c.Bound = 0.011; // measured 0.0075: light leaks in at 1.4% of the unshadowed value
  cases["camera-inside-occluder"] = c;
  c = Case();
  c.View = Camera({ 0.0, -1.5, 9.0 }, { 0.0, 1.0, 0.0 });
  // Measured 0.063: the only light is beyond the ground's far edge, one long straight shadow
  // boundary in every slice, which M = 16 frequencies blur.
  c.Bound = 0.095;
  cases["camera-under-ground"] = c;

  // Storage and window extremes.
  c = Case();
  c.Method = [](vtkPrefilteredScatteringPass* p) {
    Tune(p, [](pss::PrefilterSettings& s) {
      s.Coefficients = 64;
      s.StoragePrecision = 8;
    });
  };
  cases["m64-8bit"] = c;
  for (const int* size : { (const int[]){ 1, 1 }, (const int[]){ 3, 2 }, (const int[]){ 161, 97 } })
  {
    c = Case();
    c.Width = size[0];
    c.Height = size[1];
    cases["window-" + std::to_string(size[0]) + "x" + std::to_string(size[1])] = c;
  }
  // ctest runs the next two with PSS_SIMULATE_MAX_TEXTURE_SIZE (128 and 256).
  c = Case();
  c.Width = 200;
  c.Height = 120;
  c.Bound = -1.0;
  c.Warnings = 1;
  c.Says = "larger than the largest texture";
  c.Scattered = false;
  cases["window-over-max-texture"] = c;
  c = Case();
  c.Method = [](vtkPrefilteredScatteringPass* p) {
    Tune(p, [](pss::PrefilterSettings& s) { s.ShadowMapSize[0] = s.ShadowMapSize[1] = 512; });
  };
  c.Warnings = 2; // columns and rows
  c.Says = "clamped to 256";
  c.Extra = [](ScatteringView&, vtkPrefilteredScatteringPass* p) {
    Check(p->GetLastFrame()->GetShadowMapSize()[0] == 256 && p->GetLastFrame()->GetShadowMapSize()[1] == 256,
      "the map clamped to the largest texture");
  };
  cases["map-over-max-texture"] = c;
  // ctest runs this one with PSS_SIMULATE_GL_VERSION=4.1.
  c = Case();
  c.Warnings = 1;
  c.Says = "no compute shaders";
  c.Extra = [](ScatteringView& v, vtkPrefilteredScatteringPass* p) {
    Check(p->GetLastFrame()->GetRayMarched(), "ray marched without compute shaders");
    p->SetOutputModeToInScattering();
    vtkSmartPointer<vtkImageData> fallback = v.Render();
    vtkNew<vtkRayMarchedScatteringPass> raymarched;
    ScatteringView r;
    r.Setup("spheres", raymarched, 160, 90);
    raymarched->SetOutputModeToInScattering();
    Check(Rms(fallback, r.Render()) == 0.0, "the image of the ray-marched pass at its defaults");
  };
  cases["no-compute-shaders"] = c;

  // Invalid input: one message each, a sensible frame.
  c = Case();
  c.Medium = [nan](vtkScatteringPass* p) {
    p->GetMedium()->SetOpticalDepth(nan);
    p->GetMedium()->SetExtinction(nan);
    p->GetMedium()->SetAlbedo(nan);
    p->GetMedium()->SetAnisotropy(nan);
    p->SetMaxDistance(nan);
    p->SetScatteringScale(nan);
  };
  c.Errors = 6; // refused: the frame is the default one
  c.Says = "cannot be NaN";
  cases["nan-parameters"] = c;
  c = Case();
  c.Medium = [](vtkScatteringPass* p) {
    p->GetMedium()->SetExtinction(-1.0);
    p->GetMedium()->SetAlbedo(-1.0);
    p->GetMedium()->SetAnisotropy(-5.0);
    p->SetMaxDistance(-1.0);
    p->SetScatteringScale(-1.0);
    p->GetMedium()->SetOpticalDepth(-1.0); // clamped to 0: no medium
  };
  c.Method = [](vtkPrefilteredScatteringPass* p) {
    Tune(p, [](pss::PrefilterSettings& s) {
      s.ShadowMapSize[0] = s.ShadowMapSize[1] = -4;
      s.Regions = -1;
    });
  };
  c.Warnings = 9;
  c.Says = "is outside";
  c.Scattered = false;
  cases["negative-parameters"] = c;
  c = Case();
  c.View = [](ScatteringView& v) { v.Renderer->RemoveAllLights(); };
  c.Warnings = 1;
  c.Says = "has no light";
  c.Scattered = false;
  cases["no-light"] = c;
  c = Case();
  c.View = [](ScatteringView& v) {
    v.Renderer->RemoveAllLights();
    vtkNew<vtkLight> headlight;
    headlight->SetLightTypeToHeadlight();
    v.Renderer->AddLight(headlight);
  };
  c.Warnings = 1;
  c.Says = "headlights";
  c.Scattered = false;
  cases["headlight-only"] = c;
  c = Case();
  c.View = [](ScatteringView& v) { vtkScatteringGeometry::FindScatteringLight(v.Renderer)->SwitchOff(); };
  c.Warnings = 1;
  c.Says = "switched off";
  c.Scattered = false;
  cases["light-off"] = c;
  c = Case();
  c.View = [](ScatteringView& v) {
    // Only the ground (the last actor): nothing between the light and any view ray.
    vtkActorCollection* actors = v.Renderer->GetActors();
    while (actors->GetNumberOfItems() > 1)
    {
      v.Renderer->RemoveActor(vtkActor::SafeDownCast(actors->GetItemAsObject(0)));
    }
  };
  cases["no-shadow-casters"] = c;
  c = Case();
  c.Scene = ""; // one directional light, no props
  cases["empty-renderer"] = c;
  return cases;
}
}

int main(int argc, char* argv[])
{
  std::map<std::string, Case> cases = Cases();
  if (argc != 2 || !cases.count(argv[1]))
  {
    std::fprintf(stderr, "usage: TestExtremeFrames CASE; the cases:\n");
    for (const auto& c : cases)
    {
      std::fprintf(stderr, "  %s\n", c.first.c_str());
    }
    return 2;
  }
  return Run(cases[argv[1]]);
}
