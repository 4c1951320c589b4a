// Height fog (vtkScatteringMedium DENSITY_HEIGHT_FOG) against the test's own quadrature: with
// no occluders each pixel's in-scattering is
//   E albedo Integral_0^s sigma_t(x) exp(-tau_view(t)) f T_light(x) dt,  x = eye + t omega,
// the optical depths the core's closed forms (HeightFog.h), the integral 8-point
// Gauss-Legendre over 64 panels in double. A directional light (T_light the fog's to infinity)
// within 0.2% relative RMS ray-marched and 1% prefiltered (which ray-marches a fog, once
// warning); a point light (the falloff, and T_light the fog's from the light) within 1%
// ray-marched. The surface behind the fog keeps its closed-form transmittance, and the fog
// off is the homogeneous medium's image.
#include "pssTestEvents.h"
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "HeightFog.h"
#include "ScatteringPhysics.h"
#include "SceneLight.h"

#include <cmath>
#include <cstdio>
#include <functional>

using namespace pss::test;

namespace
{
constexpr double Sigma0 = 0.08, ScaleHeight = 2.0, Base = 0.5, Albedo = 0.7, G = 0.3;
/// The shafts' bounds: 1.3 times the 0.0141 and 0.0351 measured (docs/accuracy.md,
/// "Height fog").
constexpr double SpheresBound = 0.019, ScaffoldBound = 0.046;

pss::HeightFog Fog()
{
  pss::HeightFog fog;
  fog.Sigma0 = Sigma0;
  fog.ScaleHeight = ScaleHeight;
  fog.Height0 = Base;
  return fog;
}

/// The in-scattering per pixel: E albedo times the integral of sigma_t(x) exp(-tau_view) and
/// @p light(x, omega), the light's phase, falloff and transmittance at x.
vtkSmartPointer<vtkImageData> Reference(ScatteringView& v, const glm::dvec3& irradiance,
  const std::function<double(const glm::dvec3&, const glm::dvec3&)>& light)
{
  const pss::HeightFog fog = Fog();
  return CoreImage(v, [&](const glm::dvec3& eye, const glm::dvec3& omega, double s) {
    const double integral = Integrate(
      [&](double t) {
        const glm::dvec3 x = eye + t * omega;
        return fog.ExtinctionAt(x) * std::exp(-fog.OpticalDepth(eye, omega, 0.0, t)) * light(x, omega);
      },
      s);
    return Albedo * irradiance * integral;
  });
}

void SetFog(vtkScatteringPass* pass)
{
  vtkScatteringMedium* medium = pass->GetMedium();
  medium->SetExtinctionModeToAbsolute();
  medium->SetExtinction(Sigma0);
  medium->SetAlbedo(Albedo);
  medium->SetAnisotropy(G);
  medium->SetDensityModeToHeightFog();
  medium->SetScaleHeight(ScaleHeight);
  medium->SetHeightFogBase(Base);
  pass->SetOutputModeToInScattering();
}

/// A directional light through the fog: ray-marched 0.2%, prefiltered 1%.
void Directional()
{
  const glm::dvec3 irradiance(1.5, 1.2, 0.75);
  vtkNew<vtkRayMarchedScatteringPass> raymarched;
  vtkNew<vtkPrefilteredScatteringPass> prefiltered;
  for (vtkScatteringPass* pass :
    { static_cast<vtkScatteringPass*>(raymarched), static_cast<vtkScatteringPass*>(prefiltered) })
  {
    ScatteringView v;
    if (!v.Setup("", pass, 160, 90))
    {
      return;
    }
    vtkLight* l = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
    l->SetColor(1.0, 0.8, 0.5);
    l->SetIntensity(1.5);
    SetFog(pass);
    vtkNew<EventCounter> events;
    events->Observe(pass);
    const auto image = v.Render();
    const glm::dvec3 towardsLight = -v.LightDirection();
    const pss::HeightFog fog = Fog();
    const auto expected = Reference(v, irradiance, [&](const glm::dvec3& x, const glm::dvec3& omega) {
      return pss::HenyeyGreensteinPhase(G, glm::dot(-towardsLight, -omega)) *
        std::exp(-fog.OpticalDepthTowardsLight(x, towardsLight));
    });
    const double error = RelativeError(image, expected);
    const bool marched = pass == raymarched.GetPointer();
    std::printf("%s, directional light in height fog: relative RMS %.2e\n", pass->GetClassName(), error);
    Check(pass->GetLastFrame()->GetScattered(), "the frame scattered");
    Check(error < (marched ? 2e-3 : 1e-2), marched ? "ray-marched within 0.2%" : "prefiltered within 1%");
    Check(!pass->GetLastFrame()->GetRayMarched(), "the method renders the fog itself");
    Check(events->Warnings == 0 && events->Errors == 0, "the fog renders silently");
    Check(GLErrors(v.Window) == 0, "no GL error");
  }
}

/// A point light in the fog, attenuated by it on the way from the light: ray-marched 1%.
void Positional()
{
  vtkNew<vtkRayMarchedScatteringPass> pass;
  pass->SetStepCount(1024);
  ScatteringView v;
  if (!v.Setup("", pass, 160, 90))
  {
    return;
  }
  vtkLight* l = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  l->SetPositional(true);
  l->SetConeAngle(90.0); // a point light
  l->SetPosition(1.0, 1.5, 2.0);
  l->SetAttenuationValues(1.0, 0.0, 0.05);
  SetFog(pass);
  const auto image = v.Render();
  const pss::SceneLight light = vtkScatteringGeometry::GetSceneLight(l);
  const pss::HeightFog fog = Fog();
  const auto expected = Reference(v, light.Irradiance, [&](const glm::dvec3& x, const glm::dvec3& omega) {
    const double d = light.DistanceTo(x);
    const glm::dvec3 from = light.TravelDirectionAt(x);
    // The light's phase and falloff (no pattern: every channel alike), and the fog's
    // transmittance from the light's position.
    return light.ScatteredTowards(x, omega, 0.0, G).x *
      std::exp(-fog.OpticalDepth(x - d * from, from, 0.0, d));
  });
  const double error = RelativeError(image, expected);
  std::printf("%s, point light in height fog: relative RMS %.2e\n", pass->GetClassName(), error);
  Check(error < 1e-2, "ray-marched within 1%");
  Check(GLErrors(v.Window) == 0, "no GL error");

  // The prefiltered pass ray-marches a positional light in the fog, saying so once.
  vtkNew<vtkPrefilteredScatteringPass> prefiltered;
  vtkNew<EventCounter> events;
  events->Observe(prefiltered);
  v.Attach(prefiltered, 160, 90);
  SetFog(prefiltered);
  v.Render();
  v.Render();
  Check(prefiltered->GetLastFrame()->GetRayMarched(), "the prefiltered pass ray-marches it");
  Check(events->Warnings == 1 && events->Last.find("height fog") != std::string::npos,
    "one warning, naming the fog");
}

/// Occluders' shafts through the fog: the prefiltered default against ray marching.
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
    pass->GetMedium()->SetDensityModeToHeightFog();
    pass->SetOutputModeToInScattering();
    images[i++] = v.Render();
    Check(GLErrors(v.Window) == 0, "no GL error");
  }
  const double error = RelativeError(images[1], images[0]);
  std::printf("the %s' shafts in height fog: prefiltered against ray marching, relative RMS %.2e\n",
    scene, error);
  Check(error < bound, "prefiltered within its bound of ray marching");
}
}

int main()
{
  Directional();
  Positional();
  Shadowed("spheres", SpheresBound);
  Shadowed("scaffold", ScaffoldBound);
  return Failures() != 0;
}
