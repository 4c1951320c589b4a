// Linear against reprojection rectification on the GPU (Sec. 6.1), on the spheres scene:
//  1. random camera/light configurations, near the switching criterion too: both modes
//     against ray marching within stated bounds; Auto never gives NaN or Inf;
//  2. a camera sweep across Auto's switching angle in small steps: the change between
//     neighbouring frames at the switch is no larger than a stated bound;
//  3. an occluder outside the camera frustum casts its shadow into it, in both modes.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"
#include "vtkScatteringImageMetrics.h"

#include "RectificationSelection.h"

#include "vtkActor.h"
#include "vtkCubeSource.h"
#include "vtkPolyDataMapper.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace pss::test;

namespace
{
const int Width = 160, Height = 90;

struct View
{
  glm::dvec3 Eye, Focal, Light;
};

void Apply(ScatteringView& v, const View& view)
{
  vtkCamera* camera = v.Renderer->GetActiveCamera();
  camera->SetPosition(view.Eye.x, view.Eye.y, view.Eye.z);
  camera->SetFocalPoint(view.Focal.x, view.Focal.y, view.Focal.z);
  camera->SetViewUp(0, 1, 0);
  v.Renderer->ResetCameraClippingRange();
  vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  light->SetPosition(-view.Light.x, -view.Light.y, -view.Light.z);
  light->SetFocalPoint(0, 0, 0);
}

/// Renders the spheres scene (plus @p extra actors) through @p pass for each view.
std::vector<vtkSmartPointer<vtkImageData>> RenderViews(vtkScatteringPass* pass,
  const std::vector<View>& views, vtkActor* extra = nullptr)
{
  ScatteringView v;
  v.Setup("spheres", pass, Width, Height);
  if (extra)
  {
    v.Renderer->AddActor(extra);
  }
  pass->GetMedium()->SetExtinctionModeToAbsolute();
  pass->GetMedium()->SetExtinction(0.08);
  pass->SetOutputModeToInScattering();
  std::vector<vtkSmartPointer<vtkImageData>> images;
  for (const View& view : views)
  {
    Apply(v, view);
    images.push_back(v.Render());
  }
  Check(GLErrors(v.Window) == 0, "no GL error");
  return images;
}



vtkSmartPointer<vtkPrefilteredScatteringPass> Prefiltered(pss::RectificationMode mode)
{
  auto pass = vtkSmartPointer<vtkPrefilteredScatteringPass>::New();
  Tune(pass, [&](pss::PrefilterSettings& s) {
    s.Rectification = mode;
    s.ShadowMapSize[0] = s.ShadowMapSize[1] = 512;
  });
  return pass;
}

vtkSmartPointer<vtkRayMarchedScatteringPass> Reference()
{
  auto pass = vtkSmartPointer<vtkRayMarchedScatteringPass>::New();
  pass->SetStepCount(512);
  pass->SetShadowMapSize(2048, 2048);
  return pass;
}
}

int main()
{
  // 1. Random views of the spheres scene: eye on a ring around it, light from the upper
  // hemisphere; then views on both sides of Auto's criterion with a low light: looking into
  // it (3 to 8 deg from the light direction) and with it behind the camera (12 to 18 deg).
  std::mt19937 rng(2014);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<View> views;
  for (int i = 0; i < 8; ++i)
  {
    const double a = 6.2832 * u(rng), h = 1.0 + 5.0 * u(rng), r = 9.0 + 5.0 * u(rng);
    const glm::dvec3 light = glm::normalize(glm::dvec3(u(rng) - 0.5, -0.3 - u(rng), u(rng) - 0.5));
    views.push_back({ glm::dvec3(r * std::cos(a), h, r * std::sin(a)), { 0.0, 1.0, 0.0 }, light });
  }
  const glm::dvec3 lowLight = glm::normalize(glm::dvec3(-0.3, -0.4, -0.87));
  const glm::dvec3 down = glm::normalize(glm::cross(lowLight, glm::cross(glm::dvec3(0, -1, 0), lowLight)));
  for (const double minAngle : { 3.0, 4.5, 6.0, 8.0, -12.0, -14.0, -16.0, -18.0 })
  {
    // Tilted in the view-up plane: the axis is half the vertical view angle (15 deg) off the
    // view direction at the frustum's top or bottom face. Negative: the light behind.
    const bool behind = minAngle < 0.0;
    const double beta = (15.0 + std::abs(minAngle)) * M_PI / 180.0;
    const glm::dvec3 axis = behind ? lowLight : -lowLight;
    const glm::dvec3 eye = behind ? glm::dvec3(0.5, 3.0, 13.0) : glm::dvec3(0.5, 1.5, -9.0);
    const glm::dvec3 forward = std::cos(beta) * axis + std::sin(beta) * down;
    views.push_back({ eye, eye + forward, lowLight });
  }
  const auto reference = RenderViews(Reference(), views);
  const auto linear = RenderViews(Prefiltered(pss::RectificationMode::Linear), views);
  const auto reprojection = RenderViews(Prefiltered(pss::RectificationMode::Reprojection), views);
  auto autoPass = Prefiltered(pss::RectificationMode::Auto);
  const auto automatic = RenderViews(autoPass, views);
  double worstLinear = 0.0, worstReprojection = 0.0, worstAuto = 0.0;
  for (size_t i = 0; i < views.size(); ++i)
  {
    const pss::CameraFrustum camera = pss::CameraFrustum::LookAt(views[i].Eye, views[i].Focal,
      { 0, 1, 0 }, 30.0, double(Width) / Height, 0.1, 100.0);
    const bool suitable = pss::LinearRectificationSuitable(camera, views[i].Light);
    const double el = RelativeError(linear[i], reference[i]);
    const double er = RelativeError(reprojection[i], reference[i]);
    const double ea = RelativeError(automatic[i], reference[i]);
    vtkNew<vtkScatteringImageMetrics> level;
    level->Compare(reference[i], reference[i]);
    const pss::ReprojectionBounds b = pss::ComputeReprojectionBounds(
      camera, pss::EpipolarFrame::Make(camera.Eye, views[i].Light));
    std::printf("view %2zu (%5.1f deg from the light's travel, %5.1f from the light; %s for auto; "
                "reference RMS %.4f): linear %.4f, reprojection %.4f, auto %.4f\n",
      i, b.ThetaMin * 180 / M_PI, 180 - b.ThetaMax * 180 / M_PI, suitable ? "linear" : "reprojection",
      level->GetReferenceRMS(), el, er, ea);
    Check(level->GetReferenceRMS() > 1e-3, "the view shows scattered light");
    Check(Finite(automatic[i]) && Finite(linear[i]) && Finite(reprojection[i]), "finite images");
    if (suitable)
    {
      worstLinear = std::max(worstLinear, el);
    }
    worstReprojection = std::max(worstReprojection, er);
    worstAuto = std::max(worstAuto, ea);
  }
  // Bounds: 1.5 times the largest error measured over these views (docs/decisions.md).
  std::printf("worst: linear where Auto takes it %.4f, reprojection %.4f, auto %.4f\n", worstLinear,
    worstReprojection, worstAuto);
  // Measured 1.16%, 1.33%, 1.33% (512^2, M 16, 160x90).
  Check(worstLinear < 0.02, "linear within its bound where Auto uses it");
  Check(worstReprojection < 0.02, "reprojection within its bound everywhere");
  Check(worstAuto < 0.02, "auto within its bound everywhere");

  // 2. Sweep across the switch: turn the camera towards the low light in steps of 0.25 deg
  // through Auto's 10 deg criterion; neighbouring frames must not jump more at the switch
  // than the bound.
  {
    std::vector<View> sweep;
    std::vector<bool> usesLinear;
    const glm::dvec3 eye(0.5, 1.5, -9.0);
    for (int k = 0; k <= 24; ++k)
    {
      const double beta = (15.0 + 7.0 + 0.25 * k) * M_PI / 180.0; // 7 .. 13 deg from the light
      const glm::dvec3 forward = std::cos(beta) * -lowLight + std::sin(beta) * down;
      sweep.push_back({ eye, eye + forward, lowLight });
      const pss::CameraFrustum camera = pss::CameraFrustum::LookAt(
        eye, eye + forward, { 0, 1, 0 }, 30.0, double(Width) / Height, 0.1, 100.0);
      usesLinear.push_back(pss::LinearRectificationSuitable(camera, lowLight));
    }
    auto pass = Prefiltered(pss::RectificationMode::Auto);
    const auto frames = RenderViews(pass, sweep);
    const auto refs = RenderViews(Reference(), sweep);
    double atSwitch = 0.0, elsewhere = 0.0, refStep = 0.0;
    int switches = 0;
    for (size_t k = 1; k < frames.size(); ++k)
    {
      const double step = RelativeError(frames[k], frames[k - 1]);
      std::printf("  step %2zu (%s): %.4f\n", k, usesLinear[k] ? "linear" : "reprojection", step);
      refStep = std::max(refStep, RelativeError(refs[k], refs[k - 1]));
      if (usesLinear[k] != usesLinear[k - 1])
      {
        atSwitch = std::max(atSwitch, step);
        ++switches;
      }
      else
      {
        elsewhere = std::max(elsewhere, step);
      }
    }
    // The jump itself, without the camera's motion: both modes at the first frame past the
    // switch.
    size_t first = 1;
    while (first < usesLinear.size() && usesLinear[first] == usesLinear[first - 1])
    {
      ++first;
    }
    const std::vector<View> at = { sweep[std::min(first, sweep.size() - 1)] };
    const auto asLinear = RenderViews(Prefiltered(pss::RectificationMode::Linear), at);
    const auto asReprojection =
      RenderViews(Prefiltered(pss::RectificationMode::Reprojection), at);
    const double jump = RelativeError(asLinear[0], asReprojection[0]);
    std::printf("sweep: %d switch(es); largest frame-to-frame change at the switch %.4f, "
                "elsewhere %.4f, of the ray-marched reference %.4f; linear against reprojection "
                "at the switch %.4f\n",
      switches, atSwitch, elsewhere, refStep, jump);
    Check(switches == 1, "the sweep crosses the criterion once");
    // Bounds: the change at the switch stays within the camera motion's own frame-to-frame
    // change (1.2 times the largest elsewhere, measured 5.0% against 5.3%), and the two modes
    // differ there by less than 2% relative RMS.
    Check(atSwitch <= 1.2 * std::max(elsewhere, refStep), "no jump at the switch beyond the motion");
    Check(jump < 0.02, "linear and reprojection agree at the switch");
  }

  // 3. A slab above the camera, outside its view, with the light coming from above: its
  // shadow must darken the medium in view, in both modes, as in the reference.
  {
    vtkNew<vtkCubeSource> slab;
    slab->SetBounds(-6, 6, 7.5, 8.0, -2, 14);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(slab->GetOutputPort());
    vtkNew<vtkActor> roof;
    roof->SetMapper(mapper);
    const std::vector<View> look = { { { 0.0, 1.5, 11.0 }, { 0.0, 1.2, 0.0 },
      glm::normalize(glm::dvec3(0.1, -1.0, -0.25)) } };
    const auto ref = RenderViews(Reference(), look, roof);
    const auto open = RenderViews(Reference(), look);
    for (pss::RectificationMode mode : { pss::RectificationMode::Linear,
           pss::RectificationMode::Reprojection })
    {
      auto pass = Prefiltered(mode);
      const auto image = RenderViews(pass, look, roof);
      vtkNew<vtkScatteringImageMetrics> m;
      m->Compare(open[0], image[0]);
      const double shadowed = RelativeError(image[0], ref[0]);
      std::printf("%s with a roof out of view: error %.4f; the roof changes the image by %.4f\n",
        mode == pss::RectificationMode::Linear ? "linear" : "reprojection",
        shadowed, m->GetRelativeRMSError());
      Check(pass->GetLastFrame()->GetLinear() == (mode == pss::RectificationMode::Linear),
        "the mode asked for");
      Check(m->GetRelativeRMSError() > 0.2, "the out-of-view roof shadows the view");
      Check(shadowed < 0.05, "and as much as in the reference");
    }
  }
  return Failures() != 0;
}
