// What the rendering tests share: a window with a scattering pass between the scene and a
// float capture, a counter of VTK errors and warnings, and the GL error check.
#ifndef pssTestRendering_h
#define pssTestRendering_h

#include "pssScenes.h"
#include "pssTestCheck.h"
#include "pssTestEvents.h"
#include "vtkScatteringCapturePass.h"
#include "vtkScatteringGeometry.h"
#include "vtkScatteringImageMetrics.h"
#include "vtkScatteringPass.h"
#include "vtkPrefilteredScatteringPass.h"
#include "PrefilterSettings.h"

#include "Rectification.h"
#include "ScatteringOracle.h"
#include "SceneLight.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPointData.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace pss
{
namespace test
{

/// Number of pending GL errors in the window's context (clears them).
inline int GLErrors(vtkRenderWindow* window)
{
  window->MakeCurrent();
  int n = 0;
  while (glGetError() != GL_NO_ERROR && n < 100)
  {
    ++n;
  }
  return n;
}

/// Changes @p pass's tuning knobs through @p change, as a whole (SetSettings; a prefiltered
/// pass's quality becomes Custom).
template <typename Pass, typename Change>
void Tune(const Pass& pass, Change change)
{
  auto settings = pass->GetSettings();
  change(settings);
  pass->SetSettings(settings);
}

/// The renderer's camera turned to parallel projection, its window as high as the
/// perspective view is at the focal point.
inline void MakeCameraParallel(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelScale(
    camera->GetDistance() * std::tan(0.5 * camera->GetViewAngle() * 3.14159265358979323846 / 180.0));
  camera->ParallelProjectionOn();
}

/// A renderer and offscreen window: capture -> pass -> the scene's render steps.
struct ScatteringView
{
  vtkNew<vtkOpenGLRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkScatteringCapturePass> Capture;
  vtkSmartPointer<vtkScatteringPass> Pass;
  scenes::SceneDefaults View;
  /**
   * These tests check the method at the parameters they set, so a prefiltered pass is put in
   * the Custom quality (its settings as given, Balanced where untouched) unless this is
   * true before Setup: the adaptive mode, the default, is tested by TestAdaptiveQuality,
   * Rendering.Accuracy.*.adaptive and the regression images of pss-render at its defaults.
   */
  bool Adaptive = false;

  /// @p scene: a built-in scene name, or "" for an empty scene with one directional light.
  bool Setup(const std::string& scene, vtkScatteringPass* pass, int width, int height)
  {
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    if (scene.empty())
    {
      this->Renderer->AutomaticLightCreationOff();
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->SetPositional(false);
      light->SetPosition(0.3, 0.85, 0.43); // travels towards the origin: (-0.3, -0.85, -0.43)
      light->SetFocalPoint(0, 0, 0);
      this->Renderer->AddLight(light);
      vtkCamera* camera = this->Renderer->GetActiveCamera();
      camera->SetPosition(0, 4, 11);
      camera->SetFocalPoint(0, 1, 0);
      camera->SetViewUp(0, 1, 0);
      camera->SetViewAngle(40);
      camera->SetClippingRange(0.5, 30.0);
    }
    else
    {
      std::string error;
      if (!scenes::BuildScene(scene, this->Renderer, this->View, error))
      {
        Check(false, error.c_str());
        return false;
      }
      scenes::ApplyCamera(this->View, this->Renderer);
    }
    this->Attach(pass, width, height);
    return true;
  }

  /// The window and passes around a scene already in Renderer: capture -> @p pass -> steps.
  void Attach(vtkScatteringPass* pass, int width, int height)
  {
    this->Pass = pass;
    if (auto* prefiltered = vtkPrefilteredScatteringPass::SafeDownCast(pass))
    {
      if (!this->Adaptive)
      {
        prefiltered->SetQualityToCustom();
      }
    }
    // The comparisons here are physical (closed forms, the oracle, ray marching): scale 1,
    // not the default's boost for the eye (vtkScatteringPass::ScatteringScale).
    pass->SetScatteringScale(1.0);
    pass->SetDelegatePass(this->Steps);
    this->Capture->SetDelegatePass(pass);
    this->Renderer->SetPass(this->Capture);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(width, height);
    this->Window->AddRenderer(this->Renderer);
  }

  /// Renders a frame and returns its float RGB image.
  vtkSmartPointer<vtkImageData> Render()
  {
    this->Window->Render();
    auto image = vtkSmartPointer<vtkImageData>::New();
    this->Capture->GetColorImage(image, 3);
    return image;
  }

  /// The scattering light's direction of travel.
  glm::dvec3 LightDirection()
  {
    double d[3] = { 0, 0, -1 };
    vtkScatteringGeometry::GetLightTravelDirection(
      vtkScatteringGeometry::FindScatteringLight(this->Renderer), d);
    return { d[0], d[1], d[2] };
  }
};

/// True if every value of the image's scalars is finite.
inline bool Finite(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    if (!std::isfinite(a->GetVariantValue(i).ToDouble()))
    {
      return false;
    }
  }
  return true;
}

/// Mean of every value of the image's scalars.
inline double MeanValue(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  double sum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    sum += a->GetVariantValue(i).ToDouble();
  }
  return sum / std::max<vtkIdType>(1, a->GetNumberOfValues());
}

/// Largest value of the image's scalars (0 for an empty or negative image).
inline double MaxValue(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  double m = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    m = std::max(m, a->GetVariantValue(i).ToDouble());
  }
  return m;
}

/// Integral_0^s f(t) dt by 8-point Gauss-Legendre on 64 equal panels, in double: the closed
/// forms' quadrature.
inline double Integrate(const std::function<double(double)>& f, double s)
{
  static const double nodes[4] = { 0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
    0.9602898564975363 };
  static const double weights[4] = { 0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
    0.1012285362903763 };
  const int panels = 64;
  const double h = s / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
  {
    const double mid = (p + 0.5) * h;
    for (int i = 0; i < 4; ++i)
    {
      sum += weights[i] * (f(mid - 0.5 * h * nodes[i]) + f(mid + 0.5 * h * nodes[i]));
    }
  }
  return 0.5 * h * sum;
}

/// Relative RMSE of @p image against @p reference (vtkScatteringImageMetrics, OpenImageIO).
inline double RelativeError(vtkImageData* image, vtkImageData* reference)
{
  vtkNew<vtkScatteringImageMetrics> metrics;
  metrics->Compare(image, reference);
  return metrics->GetRelativeRMSError();
}

/// The largest absolute difference of @p image from @p reference (vtkScatteringImageMetrics).
inline double MaxDifference(vtkImageData* image, vtkImageData* reference)
{
  vtkNew<vtkScatteringImageMetrics> metrics;
  return metrics->Compare(image, reference) ? metrics->GetMaxError() : HUGE_VAL;
}

/**
 * The oracle's view of pixel (x, y) of the last captured frame: its row, depth and hit column
 * in @p rect's map of columns x rows texels, from the captured depth (in double).
 */
/// Each row's reference-ray distances at its columns + 1 texel boundaries, from the row forms
/// a pass read back (vtkScatteringReadBack::RowTexelDistanceForms): the oracle's Prefilter input.
inline std::function<std::vector<double>(int)> RowBoundaries(
  const std::vector<double>& forms, int columns)
{
  return [&forms, columns](int row) {
    const glm::dvec4 form(forms[4 * row], forms[4 * row + 1], forms[4 * row + 2], forms[4 * row + 3]);
    std::vector<double> t(size_t(columns) + 1);
    for (int u = 0; u <= columns; ++u)
    {
      t[u] = pss::Rectification::TexelDistance(form, u);
    }
    return t;
  };
}

inline pss::OracleRay PixelOracleRay(ScatteringView& v, const pss::Rectification& rect,
  int columns, int rows, int x, int y)
{
  int size[2];
  v.Capture->GetSize(size);
  vtkNew<vtkMatrix4x4> clipToWorld;
  clipToWorld->DeepCopy(v.Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    double(size[0]) / size[1], -1, 1));
  clipToWorld->Invert();
  const double depth = v.Capture->GetDepth()->GetValue(vtkIdType(y) * size[0] + x);
  double ndc[4] = { 2.0 * (x + 0.5) / size[0] - 1.0, 2.0 * (y + 0.5) / size[1] - 1.0,
    2.0 * depth - 1.0, 1.0 };
  double world[4];
  clipToWorld->MultiplyPoint(ndc, world);
  const glm::dvec3 eye = rect.Camera().Eye;
  const glm::dvec3 ray = glm::dvec3(world[0], world[1], world[2]) / world[3] - eye;
  const double s = glm::length(ray);
  const glm::dvec3 omega = ray / s;
  pss::OracleRay o;
  const pss::RectifiedCoordinates at = rect.ToRectified(eye + s * omega);
  o.Row = at.Row * rows;
  o.Depth = at.Depth;
  o.HitColumn = at.Column * columns;
  o.HitDistance = s;
  o.Boundaries = rect.RayTexelBoundaries(omega, columns);
  o.Form = rect.TexelDistanceForm(omega, columns); // for the pieces, with HasForms
  return o;
}

/**
 * Calls @p visit(i, eye, omega, s) for every pixel i (row-major) of the last captured frame:
 * its view ray from the perspective camera's eye, ending at the captured depth (in double).
 */
template <typename Visit>
void ForEachPixelRay(ScatteringView& v, Visit visit)
{
  int size[2];
  v.Capture->GetSize(size);
  vtkCamera* camera = v.Renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> clipToWorld;
  clipToWorld->DeepCopy(camera->GetCompositeProjectionTransformMatrix(double(size[0]) / size[1], -1, 1));
  clipToWorld->Invert();
  const glm::dvec3 eye(camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2]);
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      const vtkIdType i = vtkIdType(y) * size[0] + x;
      double ndc[4] = { 2.0 * (x + 0.5) / size[0] - 1.0, 2.0 * (y + 0.5) / size[1] - 1.0,
        2.0 * v.Capture->GetDepth()->GetValue(i) - 1.0, 1.0 };
      double world[4];
      clipToWorld->MultiplyPoint(ndc, world);
      const glm::dvec3 ray = glm::dvec3(world[0], world[1], world[2]) / world[3] - eye;
      const double s = glm::length(ray);
      visit(i, eye, ray / s, s);
    }
  }
}

/**
 * The core's radiance per pixel of the last captured frame, @p radiance(eye, omega, s) for each
 * pixel's ray, the rays ending at the captured depth.
 */
template <typename Radiance>
vtkSmartPointer<vtkImageData> CoreImage(ScatteringView& v, const Radiance& radiance)
{
  int size[2];
  v.Capture->GetSize(size);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(3);
  values->SetNumberOfTuples(vtkIdType(size[0]) * size[1]);
  ForEachPixelRay(v, [&](vtkIdType i, const glm::dvec3& eye, const glm::dvec3& omega, double s) {
    const glm::dvec3 l = radiance(eye, omega, s);
    values->SetTuple3(i, l.x, l.y, l.z);
  });
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size[0], size[1], 1);
  image->GetPointData()->SetScalars(values);
  return image;
}

/**
 * The core's exact unshadowed in-scattering of @p light (pss::UnshadowedInScattering) for every
 * pixel: the reference of the light tests where nothing shadows.
 */
inline vtkSmartPointer<vtkImageData> CoreImage(ScatteringView& v, const pss::SceneLight& light,
  double sigmaT, double g, double tolerance)
{
  return CoreImage(v, [&](const glm::dvec3& eye, const glm::dvec3& omega, double s) {
    return pss::UnshadowedInScattering(light, eye, omega, s, sigmaT, g, tolerance);
  });
}

} // namespace test
} // namespace pss

#endif
