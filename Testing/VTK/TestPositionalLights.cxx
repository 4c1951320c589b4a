// VTK's positional lights: the ray-marched pass, the reference for every light
// type, against the core's exact quadrature where unshadowed (pss::UnshadowedInScattering),
// its shadows from the cube faces; the prefiltered pass (the rectification around the light,
// Sec. 6.2) against the ray-marched one.
// Usage: TestPositionalLights spot|point|point-near|point-unattenuated|wide-spot BOUND
//   PREFILTERED_BOUND
//   BOUND: on rms(GPU - core) / rms(core) of the unshadowed image (1024 steps);
//   PREFILTERED_BOUND: on the prefiltered pass's relative RMSE against 4096 steps.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "PositionalMarch.h"
#include "SceneLight.h"

#include <cstdio>
#include <cstdlib>

using namespace pss::test;

namespace
{
/// The lights' attenuation values: (0.2, 0, 0.1); VTK's default (1, 0, 0), no falloff, for
/// "point-unattenuated" (what ParaView's Light Inspector makes); (0.001, 0, 1) for "point-near",
/// an inverse-square peak about 0.03 wide around the light, far narrower than a uniform step.
double Attenuation[3] = { 0.2, 0.0, 0.1 };

/// Makes the view's scene light positional: a spot (cone <= 90) or a point light (above).
void MakePositional(ScatteringView& v, const glm::dvec3& position, const glm::dvec3& focal, double cone)
{
  vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  light->PositionalOn();
  light->SetPosition(position.x, position.y, position.z);
  light->SetFocalPoint(focal.x, focal.y, focal.z);
  light->SetConeAngle(cone);
  light->SetExponent(2.0);
  light->SetAttenuationValues(Attenuation);
  light->SetIntensity(3.0);
}

/// The core's exact unshadowed in-scattering of the view's light for every pixel.
vtkSmartPointer<vtkImageData> ExactImage(ScatteringView& v, vtkScatteringPass* pass)
{
  return pss::test::CoreImage(v,
    vtkScatteringGeometry::GetSceneLight(vtkScatteringGeometry::FindScatteringLight(v.Renderer)),
    pass->GetLastFrame()->GetEffectiveExtinction(), pass->GetMedium()->GetAnisotropy(), 1e-8);
}

}

int main(int argc, char* argv[])
{
  const std::string which = argc > 1 ? argv[1] : "";
  const double bound = argc > 2 ? std::atof(argv[2]) : 0.0;
  const double prefilteredBound = argc > 3 ? std::atof(argv[3]) : 1.0;
  const bool unattenuated = which == "point-unattenuated", near = which == "point-near";
  if (unattenuated)
  {
    Attenuation[0] = 1.0;
    Attenuation[2] = 0.0;
  }
  if (near)
  {
    Attenuation[0] = 0.001;
    Attenuation[2] = 1.0;
  }
  if ((which != "spot" && which != "point" && which != "wide-spot" && !unattenuated && !near) ||
    !(bound > 0.0))
  {
    std::fprintf(stderr, "usage: TestPositionalLights spot|point|point-near|point-unattenuated|"
                         "wide-spot BOUND PREFILTERED_BOUND\n");
    return 2;
  }
  const bool point = which == "point" || unattenuated || near;
  const glm::dvec3 position = point ? glm::dvec3(0.5, 3.5, 2.0) : glm::dvec3(0.5, 4.5, 0.5);
  const double cone = point ? 180.0 : which == "spot" ? 30.0 : 80.0;
  vtkNew<EventCounter> events;

  // 1. Unshadowed, in an empty scene (rays to the far plane): the GPU's march against the
  //    core's quadrature, pixel by pixel.
  {
    vtkNew<vtkRayMarchedScatteringPass> pass;
    events->Observe(pass);
    ScatteringView v;
    v.Setup("", pass, 160, 90);
    MakePositional(v, position, { 0.0, 0.0, 0.0 }, cone);
    pass->SetOutputModeToInScattering();
    pass->ShadowsOff();
    pass->SetStepCount(1024);
    pass->GetMedium()->SetAnisotropy(0.3);
    vtkSmartPointer<vtkImageData> gpu = v.Render();
    Check(Finite(gpu), "finite");
    Check(GLErrors(v.Window) == 0, "no GL error");
    Check(pass->GetLastFrame()->GetScattered(), "a positional light scatters");
    vtkSmartPointer<vtkImageData> core = ExactImage(v, pass);
    const double error = RelativeError(gpu, core);
    std::printf("%s, unshadowed: relative RMSE %.5f against the core's quadrature (bound %.5f); "
                "mean %.5g against %.5g\n",
      which.c_str(), error, bound, MeanValue(gpu), MeanValue(core));
    Check(error <= bound, "the march converges to the exact integral");
    Check(MeanValue(core) > 1e-4, "the light reaches the view");

    // The twin: the GPU's equi-angular march against the core's (PositionalMarch.h) at a
    // step count where the segments are long; float against double, measured at most 4e-5.
    pass->SetStepCount(24);
    vtkSmartPointer<vtkImageData> coarse = v.Render();
    const pss::SceneLight light =
      vtkScatteringGeometry::GetSceneLight(vtkScatteringGeometry::FindScatteringLight(v.Renderer));
    const double sigmaT = pass->GetLastFrame()->GetEffectiveExtinction();
    const auto everywhere = [](const glm::dvec3&) { return true; };
    vtkSmartPointer<vtkImageData> twin =
      pss::test::CoreImage(v, [&](const glm::dvec3& eye, const glm::dvec3& omega, double s) {
        return pss::MarchedInScattering(
          light, eye, omega, s, sigmaT, pass->GetMedium()->GetAnisotropy(), 24, everywhere);
      });
    const double twinError = RelativeError(coarse, twin), coarseError = RelativeError(coarse, core);
    std::printf("%s, unshadowed at 24 steps: relative RMSE %.6f against the core's march, %.5f "
                "against the exact integral\n",
      which.c_str(), twinError, coarseError);
    Check(twinError <= 1e-4, "the GPU's march is the core's");

    // The prefiltered pass where nothing casts a shadow: its per-pixel quadrature of the
    // unshadowed in-scattering (pssSceneLight.glsl) against the core's adaptive one.
    vtkNew<vtkPrefilteredScatteringPass> prefiltered;
    events->Observe(prefiltered);
    ScatteringView p;
    p.Setup("", prefiltered, 160, 90);
    MakePositional(p, position, { 0.0, 0.0, 0.0 }, cone);
    prefiltered->SetOutputModeToInScattering();
    prefiltered->GetMedium()->SetAnisotropy(0.3);
    vtkSmartPointer<vtkImageData> composite = p.Render();
    const double quadrature = RelativeError(composite, core);
    // The pixels whose rays pass next to the light, where the integrand peaks, show in the
    // largest difference rather than in the RMSE.
    vtkDataArray* x = composite->GetPointData()->GetScalars();
    vtkDataArray* y = core->GetPointData()->GetScalars();
    double worst = 0.0, brightest = 0.0;
    for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
    {
      worst = std::max(worst, std::abs(x->GetVariantValue(i).ToDouble() - y->GetVariantValue(i).ToDouble()));
      brightest = std::max(brightest, y->GetVariantValue(i).ToDouble());
    }
    std::printf("%s, unshadowed, prefiltered: relative RMSE %.6f, largest difference %.4f of the "
                "brightest pixel, against the core's quadrature\n",
      which.c_str(), quadrature, worst / brightest);
    Check(worst <= 0.02 * brightest, "no pixel far from the exact integral");
    // Measured 3.7e-5, 1e-6 and 0.0015 (the point light: the truncated series' ripple where
    // nothing is shadowed, which the suppression and clamp hide nearly everywhere).
    Check(quadrature <= 3e-3, "the composite's quadrature is the exact integral");
  }

  // 2. Shadowed, over the spheres: the cube faces' shadows darken the medium, the march
  //    converges with its steps, and the prefiltered pass renders the same light.
  {
    vtkNew<vtkRayMarchedScatteringPass> pass;
    events->Observe(pass);
    ScatteringView v;
    v.Setup("spheres", pass, 160, 90);
    MakePositional(v, position, { 0.0, 0.0, 0.0 }, cone);
    pass->SetOutputModeToInScattering();
    pass->SetStepCount(256);
    vtkSmartPointer<vtkImageData> coarse = v.Render();
    pass->SetStepCount(1024);
    vtkSmartPointer<vtkImageData> fine = v.Render();
    pass->SetStepCount(4096);
    vtkSmartPointer<vtkImageData> finest = v.Render();
    pass->ShadowsOff();
    vtkSmartPointer<vtkImageData> lit = v.Render();
    Check(Finite(coarse) && Finite(fine), "finite with shadows");
    Check(GLErrors(v.Window) == 0, "no GL error with shadows");
    const double e256 = RelativeError(coarse, finest), e1024 = RelativeError(fine, finest);
    std::printf("%s, shadowed: mean %.5g (unshadowed %.5g); against 4096 steps: 256 steps %.5f, "
                "1024 steps %.5f\n",
      which.c_str(), MeanValue(fine), MeanValue(lit), e256, e1024);
    Check(MeanValue(fine) < MeanValue(lit), "the spheres shadow the medium");
    Check(e1024 < 0.6 * e256, "the march converges with its steps");

    // The light inside the sphere at (0, 1, 0), radius 1: every point the camera sees is in
    // its shadow, through every face (the medium inside is behind the sphere's surface).
    MakePositional(v, { 0.0, 1.0, 0.0 }, { 0.0, 0.0, 0.0 }, cone);
    pass->ShadowsOn();
    pass->SetStepCount(256);
    const double enclosed = MeanValue(v.Render());
    pass->ShadowsOff();
    const double open = MeanValue(v.Render());
    std::printf("%s, inside a sphere: mean %.5g, unshadowed %.5g\n", which.c_str(), enclosed, open);
    Check(enclosed < 0.01 * open, "a light inside a closed occluder lights nothing outside it");

    vtkNew<vtkPrefilteredScatteringPass> prefiltered;
    vtkNew<EventCounter> fallback;
    fallback->Observe(prefiltered);
    ScatteringView p;
    p.Setup("spheres", prefiltered, 160, 90);
    MakePositional(p, position, { 0.0, 0.0, 0.0 }, cone);
    prefiltered->SetOutputModeToInScattering();
    vtkSmartPointer<vtkImageData> image;
    for (int i = 0; i < 2; ++i)
    {
      image = p.Render();
    }
    MakePositional(v, position, { 0.0, 0.0, 0.0 }, cone);
    pass->ShadowsOn();
    pass->SetStepCount(4096);
    vtkSmartPointer<vtkImageData> reference = v.Render();
    const double error = RelativeError(image, reference);
    std::printf("%s, prefiltered (Sec. 6.2, M 16): relative RMSE %.5f against ray marching "
                "(4096 steps), bound %.5f; mean %.5g against %.5g\n",
      which.c_str(), error, prefilteredBound, MeanValue(image), MeanValue(reference));
    Check(Finite(image) && GLErrors(p.Window) == 0, "finite, no GL error");
    Check(prefiltered->GetLastFrame()->GetPositional() && !prefiltered->GetLastFrame()->GetRayMarched(),
      "the prefiltered pass rectifies around the light");
    Check(fallback->Warnings == 0 && fallback->Errors == 0, "without a message");
    if (fallback->Warnings || fallback->Errors)
    {
      std::printf("message: %s\n", fallback->Last.c_str());
    }
    Check(error <= prefilteredBound, "within the bound of the reference");
    // At M 16 the 30-degree spot's error is the method's band limit: 0.0057, 0.0036 at M 64
    // (the 80-degree spot 0.0042 and 0.0036; with the paper's ringing suppression
    // 0.050 at M 16). The point lights keep a floor that M does not lower (0.0078 ->
    // 0.0080, 0.045 -> 0.045): the factorisation and the resampling of the cube faces
    // (docs/status.md, "Lights").
    Tune(prefiltered, [](pss::PrefilterSettings& s) { s.Coefficients = 64; });
    const double error64 = RelativeError(p.Render(), reference);
    std::printf("%s, prefiltered at M 64: %.5f\n", which.c_str(), error64);
    Check(error64 < (which.find("spot") != std::string::npos ? 0.9 : 1.05) * error,
      "the error falls with M (spots), stays at its floor (point lights)");
  }
  Check(events->Errors == 0 && events->Warnings == 0, "no VTK error or warning");
  if (events->Errors || events->Warnings)
  {
    std::fprintf(stderr, "last message: %s\n", events->Last.c_str());
  }
  return Failures() != 0;
}
