// With no occluders, both passes must give the closed form of docs/physics.md,
//   L = E * albedo * f(cos) * (1 - exp(-sigma_t s)),
// per pixel and colour channel, s the distance to the far plane (or MaxDistance), to 1e-3
// relative (ray marching). The prefiltered pass reaches 1e-3 with the paper's ringing
// suppression: the clamp then removes the Fourier series' ripple around V = 1. Its default
// (Lanczos' factors, no suppression) keeps the factors' own ripple, 0.16% at M 16 over the
// depths a rectification gives rays (in the core: TestScatteringOracle
// UnshadowedRaysDoNotFeelTheDepthOffset), bounded at 2e-3; the plain series' ripple is
// bounded by 1/(pi^2 M d). A parallel camera keeps the paper's suppression (exact).
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "EpipolarGeometry.h"
#include "ScatteringPhysics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace pss::test;

namespace
{
/// Largest error relative to the closed form over all pixels and channels.
double MaxRelativeError(ScatteringView& v, vtkScatteringPass* pass, const double color[3], double intensity)
{
  vtkSmartPointer<vtkImageData> image = v.Render();
  vtkFloatArray* rgb = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  int dims[3];
  image->GetDimensions(dims);
  const pss::CameraFrustum camera =
    vtkScatteringGeometry::GetCameraFrustum(v.Renderer->GetActiveCamera(), double(dims[0]) / dims[1]);
  const glm::dvec3 light = v.LightDirection();
  double worst = 0.0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const glm::dvec3 omega = camera.PixelDirection(x + 0.5, y + 0.5, dims[0], dims[1]);
      double s = camera.Far / glm::dot(omega, camera.Forward);
      if (pass->GetMaxDistance() > 0.0)
      {
        s = std::min(s, pass->GetMaxDistance());
      }
      const double f = pass->GetMedium()->GetAnisotropy() == 0.0
        ? pss::IsotropicPhase()
        : pss::HenyeyGreensteinPhase(pass->GetMedium()->GetAnisotropy(), glm::dot(light, -omega));
      for (int c = 0; c < 3; ++c)
      {
        const double expected = intensity * color[c] * pass->GetMedium()->GetAlbedo() * f *
          pss::OneMinusExp(pass->GetMedium()->GetExtinction() * s);
        const double got = rgb->GetComponent(vtkIdType(y) * dims[0] + x, c);
        worst = std::max(worst, std::abs(got - expected) / expected);
      }
    }
  }
  return worst;
}
}

int main()
{
  const double color[3] = { 1.0, 0.8, 0.5 }, intensity = 1.5;
  struct Medium
  {
    double Anisotropy, MaxDistance;
  };
  // Perspective, then parallel projection (every ray from the camera plane, Far long).
  for (bool parallel : { false, true })
  for (const Medium medium : { Medium{ 0.0, 0.0 }, Medium{ 0.6, 12.0 } })
  {
    vtkNew<vtkPrefilteredScatteringPass> prefiltered;
    vtkNew<vtkRayMarchedScatteringPass> raymarched;
    raymarched->SetStepCount(64);
    for (vtkScatteringPass* pass : { static_cast<vtkScatteringPass*>(prefiltered), static_cast<vtkScatteringPass*>(raymarched) })
    {
      ScatteringView v;
      if (!v.Setup("", pass, 160, 90))
      {
        return 1;
      }
      if (parallel)
      {
        MakeCameraParallel(v.Renderer);
      }
      vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
      light->SetColor(color[0], color[1], color[2]);
      light->SetIntensity(intensity);
      pass->GetMedium()->SetExtinctionModeToAbsolute();
      pass->GetMedium()->SetExtinction(0.08);
      pass->GetMedium()->SetAlbedo(0.7);
      pass->GetMedium()->SetAnisotropy(medium.Anisotropy);
      pass->SetMaxDistance(medium.MaxDistance);
      pass->SetOutputModeToInScattering();
      const double error = MaxRelativeError(v, pass, color, intensity);
      std::printf("%s, %s, g %.1f, max distance %g: max relative error %.2e\n", pass->GetClassName(),
        parallel ? "parallel" : "perspective", medium.Anisotropy, medium.MaxDistance, error);
      Check(pass->GetLastFrame()->GetScattered(), "the frame has scattering");
      if (pass != prefiltered.GetPointer())
      {
        Check(error < 1e-3, "closed form to 1e-3");
      }
      else
      {
        Check(error < 2e-3, "closed form to 2e-3 (Lanczos' ripple)");
        Tune(prefiltered, [](pss::PrefilterSettings& s) {
          s.RingingSuppression = true;
          s.LanczosSigma = false;
        });
        const double suppressed = MaxRelativeError(v, pass, color, intensity);
        std::printf("  with the paper's ringing suppression: max relative error %.2e\n", suppressed);
        Check(suppressed < 1e-3, "closed form to 1e-3 with ringing suppression");
        // The plain series ripples around 1 by up to 1/(pi^2 M d) at distance d of the ray's
        // depth from the ends of [0, 1] (d >= margin 0.1 less the offset): 0.068 for M = 16.
        Tune(prefiltered, [](pss::PrefilterSettings& s) { s.RingingSuppression = false; });
        const double ripple = MaxRelativeError(v, pass, color, intensity);
        std::printf("  plain series: max relative error %.2e\n", ripple);
        Check(ripple < 1.0 / (M_PI * M_PI * 16 * (0.1 - 0.375 / 16)), "ripple within its bound");
        Tune(prefiltered, [](pss::PrefilterSettings& s) { s.LanczosSigma = true; });
      }
      Check(GLErrors(v.Window) == 0, "no GL error");
    }
  }
  return Failures() != 0;
}
