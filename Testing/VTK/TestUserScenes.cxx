// Scenes nobody here wrote, at the pass's defaults:
//   TestUserScenes CASE BASELINE_DIR TEMPDIR
// scale       a torus over a floor in millimetres, metres and megametres: the same image at
//             every scale, the geometry not fogged out, shafts visible;
// volume      a vtkGPUVolumeRayCastMapper volume (VTK's Wavelet) over a floor: drawn (the
//             mapper's depth blit works inside the pass), attenuated, no GL error; baseline;
// translucent a translucent sphere through depth peeling and through order-independent
//             translucency, points and lines, a 2D label: each drawn, no GL error; baseline;
// viewports   two renderers side by side, the pass in the right one: its half equals the
//             same scene alone in a window of that size;
// tiles       a screenshot at twice the window's size in 2 x 2 tiles (vtkWindowToImageFilter,
//             as ParaView's SaveScreenshot) equals the scene rendered at that size.
#include "pssTestBaseline.h"
#include "pssTestRendering.h"
#include "pssTestCheck.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkOutlineSource.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPointSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTransform.h"
#include "vtkTranslucentPass.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using pss::test::Check;
using pss::test::GLErrors;
using pss::test::GrabRGB;

vtkSmartPointer<vtkActor> Actor(vtkAlgorithm* source, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  return actor;
}

/// A torus of radius 2 k over a floor, lit from above and behind by a directional scene
/// light, the camera reset on it: a user's scene in units of k.
void TorusScene(vtkRenderer* renderer, double k)
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(2.0 * k);
  torus->SetCrossSectionRadius(0.5 * k);
  vtkNew<vtkParametricFunctionSource> surface;
  surface->SetParametricFunction(torus);
  surface->SetUResolution(64);
  surface->SetVResolution(32);
  auto ring = Actor(surface, 0.9, 0.6, 0.3);
  ring->SetOrientation(70.0, 0.0, 0.0);
  ring->SetPosition(0.0, 3.0 * k, 0.0);
  renderer->AddActor(ring);
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-6.0 * k, 0.0, -6.0 * k);
  floor->SetPoint1(6.0 * k, 0.0, -6.0 * k);
  floor->SetPoint2(-6.0 * k, 0.0, 6.0 * k);
  renderer->AddActor(Actor(floor, 0.8, 0.8, 0.8));
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(1.0 * k, 10.0 * k, -6.0 * k);
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(sun);
  renderer->SetAmbient(0.2, 0.2, 0.2);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 4.0 * k, 14.0 * k);
  camera->SetFocalPoint(0.0, 2.0 * k, 0.0);
  renderer->ResetCamera();
}

/// An offscreen window with one renderer whose pass (prefiltered unless given) draws VTK's
/// usual render steps.
struct Window
{
  vtkNew<vtkRenderWindow> RenderWindow;
  vtkNew<vtkOpenGLRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkSmartPointer<vtkScatteringPass> Pass;
  Window(int w, int h, vtkScatteringPass* pass = nullptr)
    : Pass(pass)
  {
    if (!this->Pass)
    {
      this->Pass = vtkSmartPointer<vtkPrefilteredScatteringPass>::New();
    }
    this->RenderWindow->SetOffScreenRendering(1);
    this->RenderWindow->SetMultiSamples(0);
    this->RenderWindow->SetSize(w, h);
    this->RenderWindow->AddRenderer(this->Renderer);
    this->Renderer->AutomaticLightCreationOff();
    this->Renderer->SetBackground(0.1, 0.12, 0.15);
    this->Pass->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->Pass);
  }
  vtkSmartPointer<vtkImageData> Image() { return GrabRGB(this->RenderWindow); }
};

std::string TempDir = ".";

/// Writes @p image to the temporary directory, to be looked at.
void Save(vtkImageData* image, const std::string& name)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName((TempDir + "/TestUserScenes-" + name + ".png").c_str());
  writer->SetInputData(image);
  writer->Write();
}

/// Mean absolute difference in 8-bit levels, and the fraction of pixels off by over 16.
void Difference(vtkImageData* a, vtkImageData* b, double& mean, double& fail)
{
  vtkNew<vtkScatteringImageMetrics> metrics;
  metrics->SetFailThreshold(16.0);
  mean = fail = 1e9;
  if (metrics->Compare(a, b))
  {
    mean = metrics->GetMeanError();
    fail = metrics->GetFailFraction();
  }
}

/// Standard deviation of the first channel: how much structure an image shows.
double Contrast(vtkImageData* image)
{
  vtkDataArray* s = image->GetPointData()->GetScalars();
  double sum = 0.0, sum2 = 0.0;
  const vtkIdType n = s->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = s->GetComponent(i, 0);
    sum += v;
    sum2 += v * v;
  }
  const double m = sum / n;
  return std::sqrt(std::max(sum2 / n - m * m, 0.0));
}

void Scale()
{
  vtkSmartPointer<vtkImageData> unit;
  for (double k : { 1.0, 1e-6, 1e6 })
  {
    Window view(320, 180);
    TorusScene(view.Renderer, k);
    view.RenderWindow->Render();
    Check(view.Pass->GetLastFrame()->GetScattered(), "the frame scatters");
    auto image = view.Image();
    std::printf("scale %g: sigma_t %g per unit\n", k, view.Pass->GetLastFrame()->GetEffectiveExtinction());
    if (k == 1.0)
    {
      unit = image;
      Save(image, "scale");
      // Not fogged out: the image keeps most of the plain view's structure.
      Window plain(320, 180);
      TorusScene(plain.Renderer, k);
      plain.Pass->GetMedium()->SetOpticalDepth(0.0);
      plain.RenderWindow->Render();
      Save(plain.Image(), "scale-plain");
      const double kept = Contrast(image) / Contrast(plain.Image());
      std::printf("contrast kept against the plain view: %.2f\n", kept);
      // Measured 0.36 at the defaults (the haze lifts the dark background, which costs most of
      // the contrast); 0.12 when the optical depth was stated across the bounds' diagonal,
      // which fogged this ResetCamera view out.
      Check(kept > 0.25, "the geometry is not fogged out (contrast kept > 0.25)");
      // Shafts visible: the torus's shadow in the medium changes the image, where the
      // reference pass without shadows would not.
      vtkNew<vtkRayMarchedScatteringPass> unshadowed;
      unshadowed->SetShadows(false);
      Window open(320, 180, unshadowed);
      TorusScene(open.Renderer, k);
      open.RenderWindow->Render();
      Save(open.Image(), "scale-unshadowed");
      double mean = 0.0, fail = 0.0;
      Difference(image, open.Image(), mean, fail);
      std::printf("shafts: %.2f levels mean, %.2f%% of pixels over 16 levels from no shadows\n",
        mean, 100.0 * fail);
      // Measured 1.31 levels: the torus's shadow is a thin shaft in this view; without
      // shadows in the medium the difference is the method's error alone (well under 0.5).
      Check(mean > 0.8, "the torus's shaft changes the image (0.8 levels mean)");
    }
    else
    {
      double mean = 0.0, fail = 0.0;
      Difference(image, unit, mean, fail);
      std::printf("scale %g against scale 1: %.3f levels mean, %.3f%% over 16\n", k, mean, 100.0 * fail);
      Check(mean < 0.5 && fail < 0.002, "the same image at every scale");
    }
    Check(GLErrors(view.RenderWindow) == 0, "no GL error");
  }
}

vtkSmartPointer<vtkVolume> WaveletVolume()
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputConnection(wavelet->GetOutputPort());
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(40.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(160.0, 0.9, 0.9, 0.3);
  color->AddRGBPoint(280.0, 0.9, 0.1, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(40.0, 0.0);
  opacity->AddPoint(280.0, 0.6);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  volume->SetPosition(0.0, 14.0, 0.0);
  return volume;
}

void FloorAndSun(vtkRenderer* renderer, double size)
{
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-size, 0.0, -size);
  floor->SetPoint1(size, 0.0, -size);
  floor->SetPoint2(-size, 0.0, size);
  renderer->AddActor(Actor(floor, 0.8, 0.8, 0.8));
  vtkNew<vtkSphereSource> ball;
  ball->SetCenter(-size * 0.4, size * 0.5, 0.0);
  ball->SetRadius(size * 0.15);
  ball->SetThetaResolution(32);
  ball->SetPhiResolution(16);
  renderer->AddActor(Actor(ball, 0.9, 0.4, 0.3));
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(-0.5, 1.0, -0.6);
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(sun);
  renderer->SetAmbient(0.25, 0.25, 0.25);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(size * 0.3, size * 0.9, size * 2.2);
  camera->SetFocalPoint(0.0, size * 0.4, 0.0);
  renderer->ResetCamera();
}

void Volume(const std::string& baselines, const std::string& temp)
{
  Window view(400, 225);
  FloorAndSun(view.Renderer, 30.0);
  view.RenderWindow->Render();
  auto without = view.Image();
  Save(without, "volume-without");
  view.Renderer->AddVolume(WaveletVolume());
  view.Renderer->ResetCameraClippingRange();
  view.RenderWindow->Render();
  Check(GLErrors(view.RenderWindow) == 0, "no GL error with a GPU volume inside the pass");
  Check(view.Pass->GetLastFrame()->GetScattered(), "the frame scatters");
  double mean = 0.0, fail = 0.0;
  Difference(view.Image(), without, mean, fail);
  std::printf("the volume changes %.2f%% of the pixels by more than 16 levels\n", 100.0 * fail);
  // Measured 2.9% (the Wavelet volume covers about 4% of the frame); a missing volume is 0.
  Check(fail > 0.01, "the volume is drawn (1% of the pixels change by 16 levels)");
  Check(pss::test::MatchesBaseline(view.RenderWindow, baselines + "/TestUserScenes-volume.png",
          temp, "TestUserScenes-volume"),
    "volume image matches its baseline");
}

void Translucent(const std::string& baselines, const std::string& temp)
{
  for (int mode = 0; mode < 2; ++mode)
  {
    Window view(400, 225);
    FloorAndSun(view.Renderer, 30.0);
    vtkNew<vtkSphereSource> glass;
    glass->SetCenter(8.0, 12.0, 4.0);
    glass->SetRadius(6.0);
    glass->SetThetaResolution(48);
    glass->SetPhiResolution(24);
    auto bubble = Actor(glass, 0.3, 0.7, 1.0);
    bubble->GetProperty()->SetOpacity(0.4);
    view.Renderer->AddActor(bubble);
    vtkNew<vtkPointSource> cloud;
    cloud->SetCenter(-8.0, 20.0, 8.0);
    cloud->SetRadius(5.0);
    cloud->SetNumberOfPoints(400);
    auto points = Actor(cloud, 1.0, 1.0, 0.2);
    points->GetProperty()->SetRepresentationToPoints();
    points->GetProperty()->SetPointSize(3.0);
    view.Renderer->AddActor(points);
    vtkNew<vtkOutlineSource> outline;
    outline->SetBounds(-30, 30, 0, 30, -30, 30);
    auto lines = Actor(outline, 0.2, 1.0, 0.4);
    lines->GetProperty()->SetLineWidth(2.0);
    view.Renderer->AddActor(lines);
    vtkNew<vtkTextActor> label;
    label->SetInput("label");
    label->SetDisplayPosition(10, 10);
    view.Renderer->AddActor2D(label);
    vtkNew<vtkDualDepthPeelingPass> peeling;
    vtkNew<vtkOrderIndependentTranslucentPass> oit;
    vtkNew<vtkTranslucentPass> translucent;
    if (mode == 0)
    {
      peeling->SetTranslucentPass(translucent);
      view.Steps->SetTranslucentPass(peeling);
    }
    else
    {
      oit->SetTranslucentPass(translucent);
      view.Steps->SetTranslucentPass(oit);
    }
    view.Renderer->ResetCamera();
    // Two frames: the first builds every resource, the second reuses them.
    view.RenderWindow->Render();
    view.RenderWindow->Render();
    Check(GLErrors(view.RenderWindow) == 0, "no GL error with translucency inside the pass");
    Check(view.Pass->GetLastFrame()->GetScattered(), "the frame scatters");
    Check(pss::test::MatchesBaseline(view.RenderWindow,
            baselines + "/TestUserScenes-translucent.png", temp,
            std::string("TestUserScenes-translucent-") + (mode == 0 ? "peeling" : "oit")),
      "translucent image matches its baseline (both methods)");
  }
}

void Viewports()
{
  const int w = 200, h = 180;
  Window alone(w, h);
  TorusScene(alone.Renderer, 1.0);
  alone.RenderWindow->Render();
  auto expected = alone.Image();

  Window pair(2 * w, h);
  pair.Renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  TorusScene(pair.Renderer, 1.0);
  vtkNew<vtkOpenGLRenderer> left;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  left->SetBackground(0.5, 0.1, 0.1);
  vtkNew<vtkSphereSource> ball;
  left->AddActor(Actor(ball, 0.2, 0.9, 0.2));
  pair.RenderWindow->AddRenderer(left);
  pair.RenderWindow->Render();
  Check(GLErrors(pair.RenderWindow) == 0, "no GL error with two viewports");
  const double right[4] = { 0.5, 0.0, 1.0, 1.0 };
  double mean = 0.0, fail = 0.0;
  Difference(GrabRGB(pair.RenderWindow, right), expected, mean, fail);
  std::printf("right viewport against the scene alone: %.3f levels mean, %.3f%% over 16\n", mean,
    100.0 * fail);
  Check(mean < 0.5 && fail < 0.002, "a viewport not at the origin renders as alone");
}

void Tiles()
{
  const int w = 240, h = 135;
  Window large(2 * w, 2 * h);
  TorusScene(large.Renderer, 1.0);
  large.RenderWindow->Render();
  auto expected = large.Image();
  Save(expected, "tiles-expected");

  Window small(w, h);
  TorusScene(small.Renderer, 1.0);
  small.RenderWindow->Render();
  vtkSmartPointer<vtkImageData> tiles = GrabRGB(small.RenderWindow, nullptr, 2);
  Check(GLErrors(small.RenderWindow) == 0, "no GL error while tiling");
  Save(tiles, "tiles");
  double mean = 0.0, fail = 0.0;
  Difference(tiles, expected, mean, fail);
  std::printf("2 x 2 tiles against one large render: %.3f levels mean, %.3f%% over 16\n", mean,
    100.0 * fail);
  // Each tile derives its rectified map from its own size, so the shafts are sampled a little
  // differently; bands from a wrong frustum cost tens of levels.
  Check(mean < 1.5 && fail < 0.01, "a tiled screenshot equals the large render");
}
}

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::fprintf(stderr, "usage: %s CASE BASELINE_DIR TEMPDIR\n", argv[0]);
    return 1;
  }
  const std::string which = argv[1];
  TempDir = argv[3];
  if (which == "scale")
    Scale();
  else if (which == "volume")
    Volume(argv[2], argv[3]);
  else if (which == "translucent")
    Translucent(argv[2], argv[3]);
  else if (which == "viewports")
    Viewports();
  else if (which == "tiles")
    Tiles();
  else
  {
    std::fprintf(stderr, "unknown case %s\n", which.c_str());
    return 1;
  }
  return pss::test::Failures() != 0;
}
