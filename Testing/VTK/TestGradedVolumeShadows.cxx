// Graded volume shadows (vtkScatteringMedium::VOLUME_SHADOWS_GRADED) against their closed form.
// A slab of constant opacity alpha (per unit distance 1) one unit thick hangs over the view;
// the light comes straight down, and every view ray (the camera under the slab, looking
// horizontally at a wall, parallel projection) stays under it. The light reaching each of its
// points has crossed the whole slab: T = exp(-sigma 1) = 1 - alpha (pss::OpacityToExtinction).
// So the ray-marched in-scattering with graded shadows is, pixel by pixel, 1 - alpha times the
// one with no volume shadows; with a slab over the left half of the view only (x < 0), 1 -
// alpha on the left and 1 on the right, each column half a unit or more from the slab's edge
// (the map blurs it over a texel, 0.5). Under a point light 100 units straight above, the light
// crosses the slab at most 3.6 degrees off the vertical: 1 - alpha to 0.001. The threshold's
// binary shadow is 0 there, and a pass
// that does not grade them says so and casts that. Bad input, each a finite image with no
// error: scalars that are all NaN, and opacities below 0 or NaN, hold nothing back (one
// warning each); an opacity of 0 holds nothing back and one of 1 nearly all, silently; a slab moved
// beside the view casts no shadow into it.
#include "pssTestRendering.h"
#include "vtkMinMaxScatteringPass.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "FourierBasis.h"

#include <cmath>
#include <cstdio>

using pss::test::Check;

namespace
{
constexpr double Alpha = 0.4;

struct Slab
{
  bool LeftHalf = false;
  int Mode = vtkScatteringMedium::VOLUME_SHADOWS_GRADED;
  double Threshold = 0.5;
  bool RayMarched = true;
  bool MinMax = false; ///< the min-max pass, where RayMarched is false
  double Scalar = 1.0; ///< every point's
  double Peak = Alpha; ///< the opacity at the scalar 1
  double ShiftX = 0.0; ///< moves the slab along x
  bool Point = false; ///< a point light above instead of the directional one
  double LightY = 100.0; ///< the point light's height
  bool Perspective = false; ///< a narrow perspective view (8 degrees) in place of the parallel one
};

vtkSmartPointer<vtkImageData> Render(const Slab& slab, int* warnings = nullptr)
{
  vtkSmartPointer<vtkScatteringPass> pass;
  if (slab.RayMarched)
  {
    pass = vtkSmartPointer<vtkRayMarchedScatteringPass>::New();
  }
  else if (slab.MinMax)
  {
    pass = vtkSmartPointer<vtkMinMaxScatteringPass>::New();
  }
  else
  {
    pass = vtkSmartPointer<vtkPrefilteredScatteringPass>::New();
  }
  auto events = vtkSmartPointer<pss::test::EventCounter>::New();
  events->Observe(pass);
  pass->SetOutputModeToInScattering();
  pass->GetMedium()->SetVolumeShadowThreshold(slab.Threshold);
  pass->GetMedium()->SetVolumeShadowMode(slab.Mode);
  pss::test::ScatteringView v;
  v.Setup("", pass, 160, 90);
  vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
  light->SetPosition(0.0, slab.Point ? slab.LightY : 1.0, 0.0); // travels straight down
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetPositional(slab.Point);
  light->SetConeAngle(180.0); // a point light, unattenuated
  vtkCamera* camera = v.Renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 6.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelProjection(!slab.Perspective);
  camera->SetParallelScale(0.8); // y in [-0.8, 0.8], under the slab; x in [-1.42, 1.42]
  camera->SetViewAngle(8.0);     // perspective: y within 0.7 of 0 at the wall, 10 units away
  camera->SetClippingRange(0.5, 20.0);

  vtkNew<vtkPlaneSource> wall; // edge-on to the light: it casts no shadow
  wall->SetOrigin(-6.0, -3.0, -4.0);
  wall->SetPoint1(6.0, -3.0, -4.0);
  wall->SetPoint2(-6.0, 0.95, -4.0);
  vtkNew<vtkPolyDataMapper> wallMapper;
  wallMapper->SetInputConnection(wall->GetOutputPort());
  vtkNew<vtkActor> wallActor;
  wallActor->SetMapper(wallMapper);
  v.Renderer->AddActor(wallActor);

  // Points over x and z in [-10, 10] (the left half: [-10, 0]), y in [1, 2].
  vtkNew<vtkImageData> image;
  image->SetDimensions(slab.LeftHalf ? 11 : 21, 3, 21);
  image->SetSpacing(1.0, 0.5, 1.0);
  image->SetOrigin(-10.0 + slab.ShiftX, 1.0, -10.0);
  image->AllocateScalars(VTK_FLOAT, 1);
  image->GetPointData()->GetScalars()->Fill(slab.Scalar);
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(image);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, slab.Peak);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  v.Renderer->AddVolume(volume);

  vtkSmartPointer<vtkImageData> out = v.Render();
  Check(events->Errors == 0, "no errors");
  if (warnings)
  {
    *warnings = events->Warnings;
  }
  return out;
}

/// The mean ratio of @p image to @p reference over the columns in [x0, x1) of the width, where
/// the reference scatters, and its worst deviation from @p expected.
double MeanRatio(vtkImageData* image, vtkImageData* reference, double x0, double x1,
  double expected, double& worst)
{
  int size[3];
  image->GetDimensions(size);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  vtkDataArray* b = reference->GetPointData()->GetScalars();
  double sum = 0.0;
  long long n = 0;
  worst = 0.0;
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = int(x0 * size[0]); x < int(x1 * size[0]); ++x)
    {
      const vtkIdType i = vtkIdType(y) * size[0] + x;
      if (b->GetComponent(i, 0) > 1e-4)
      {
        const double r = a->GetComponent(i, 0) / b->GetComponent(i, 0);
        sum += r;
        worst = std::max(worst, std::abs(r - expected));
        ++n;
      }
    }
  }
  Check(n > (x1 - x0) * size[0] * size[1] / 2, "most pixels scatter");
  return n ? sum / n : 0.0;
}

/// @p slab's image over its unshadowed twin's (the same scene, VolumeShadowMode OFF: the
/// medium and the light's maps follow the scene's bounds), as MeanRatio; @p warnings: the
/// slab's render's.
double SlabRatio(const Slab& slab, double x0, double x1, double expected, double& worst,
  int* warnings = nullptr, vtkSmartPointer<vtkImageData>* image = nullptr)
{
  Slab unshadowed = slab;
  unshadowed.Mode = vtkScatteringMedium::VOLUME_SHADOWS_OFF;
  const auto shadowed = Render(slab, warnings);
  const auto reference = Render(unshadowed);
  if (!shadowed || !reference)
  {
    Check(false, "rendered");
    return -1.0;
  }
  Check(pss::test::Finite(shadowed), "a finite image");
  if (image)
  {
    *image = shadowed;
  }
  return MeanRatio(shadowed, reference, x0, x1, expected, worst);
}
}

int main()
{
  const double expected = 1.0 - Alpha;
  const auto none = Render({ false, vtkScatteringMedium::VOLUME_SHADOWS_OFF });
  const auto graded = Render({ false });
  const auto half = Render({ true });
  const auto binary = Render({ false, vtkScatteringMedium::VOLUME_SHADOWS_THRESHOLD });
  Slab minMaxSlab;
  minMaxSlab.RayMarched = false;
  minMaxSlab.MinMax = true;
  int warnings = 0;
  const auto minMax = Render(minMaxSlab, &warnings);
  if (!none || !graded || !half || !binary || !minMax)
  {
    return 1;
  }
  Check(pss::test::Finite(graded) && pss::test::Finite(half), "finite images");
  double worst = 0.0;
  const double whole = MeanRatio(graded, none, 0.0, 1.0, expected, worst);
  std::printf("graded / unshadowed under the slab: mean %.5f, worst deviation %.5f (1 - alpha "
              "%.3f)\n", whole, worst, expected);
  Check(std::abs(whole - expected) < 0.002 && worst < 0.01, "the slab holds back alpha");
  const double left = MeanRatio(half, none, 0.0, 0.3, expected, worst);
  std::printf("half slab, left: mean %.5f, worst deviation %.5f\n", left, worst);
  Check(std::abs(left - expected) < 0.002 && worst < 0.01, "under the half slab");
  const double right = MeanRatio(half, none, 0.7, 1.0, 1.0, worst);
  std::printf("half slab, right: mean %.5f, worst deviation %.5f\n", right, worst);
  Check(std::abs(right - 1.0) < 0.002 && worst < 0.01, "beside the half slab");
  const double threshold = MeanRatio(binary, none, 0.0, 1.0, 0.0, worst);
  std::printf("threshold / unshadowed: mean %.5f\n", threshold);
  Check(threshold < 0.01, "the threshold's shadow is binary");
  Slab point;
  point.Point = true;
  const double underPoint = SlabRatio(point, 0.0, 1.0, expected, worst);
  std::printf("point light, graded / unshadowed under the slab: mean %.5f, worst deviation %.5f\n",
    underPoint, worst);
  Check(std::abs(underPoint - expected) < 0.003 && worst < 0.02,
    "the slab holds back alpha of a point light");
  Slab pointHalf = point;
  pointHalf.LeftHalf = true;
  double worstRight = 0.0;
  const double pointLeft = SlabRatio(pointHalf, 0.0, 0.3, expected, worst);
  const double pointRight = SlabRatio(pointHalf, 0.7, 1.0, 1.0, worstRight);
  std::printf("point light, half slab: left %.5f (worst %.5f), right %.5f (worst %.5f)\n",
    pointLeft, worst, pointRight, worstRight);
  Check(std::abs(pointLeft - expected) < 0.003 && std::abs(pointRight - 1.0) < 0.003,
    "under and beside the half slab, under a point light");
  // A light among the volumes (inside the slab) gets no map: one warning, the threshold's.
  Slab among = point;
  among.LightY = 1.5;
  Slab amongThreshold = among;
  amongThreshold.Mode = vtkScatteringMedium::VOLUME_SHADOWS_THRESHOLD;
  int amongWarnings = 0;
  const auto amongGraded = Render(among, &amongWarnings);
  const auto amongBinary = Render(amongThreshold);
  if (!amongGraded || !amongBinary)
  {
    return 1;
  }
  std::printf("a light among the volumes: %d warning(s), largest difference from the "
              "threshold's image %g\n", amongWarnings, pss::test::MaxDifference(amongGraded, amongBinary));
  Check(amongWarnings == 1 && pss::test::MaxDifference(amongGraded, amongBinary) <= 1e-6,
    "a light among the volumes casts the threshold's shadow, and says so");
  Check(warnings > 0, "a pass that does not grade says so");
  Check(SlabRatio(minMaxSlab, 0.0, 1.0, 0.0, worst) < 0.05, "and casts the threshold's shadow");

  // The prefiltered pass's graded texels (VolumeVisibility.h), under the sun and the point
  // light, in a perspective view. The parallel view's reconstruction is the paper's, whose
  // ringing suppression maps 1 - alpha to 1.04 (0.6 - 0.5) + 0.52 = 0.624.
  for (int view = 0; view < 3; ++view)
  {
    Slab prefiltered;
    prefiltered.RayMarched = false;
    prefiltered.Perspective = view > 0;
    prefiltered.Point = view == 2;
    const double value = view == 0 ? pss::SuppressRinging(expected) : expected;
    int said = 0;
    const double ratio = SlabRatio(prefiltered, 0.0, 1.0, value, worst, &said);
    std::printf("prefiltered, %s: graded / unshadowed %.5f, worst deviation %.5f (%.3f), %d "
                "warning(s)\n", view == 0 ? "sun, parallel view" : view == 1 ? "sun" : "point light",
      ratio, worst, value, said);
    Check(std::abs(ratio - value) < 0.005 && said == 0, "the prefiltered pass grades the slab");
  }

  struct BadInput
  {
    const char* Name;
    Slab Input;
    double Ratio; ///< graded over unshadowed
    bool Warns;
  };
  Slab nan, negative, nanOpacity, clear, opaque, beside;
  nan.Scalar = std::nan("");
  negative.Peak = -0.5;
  nanOpacity.Peak = std::nan("");
  clear.Peak = 0.0;
  opaque.Peak = 1.0;
  beside.ShiftX = 100.0;
  for (const BadInput& bad : { BadInput{ "NaN scalars", nan, 1.0, true },
         BadInput{ "a negative opacity", negative, 1.0, true },
         BadInput{ "a NaN opacity", nanOpacity, 1.0, true },
         BadInput{ "no opacity", clear, 1.0, false }, BadInput{ "all opaque", opaque, 0.0, false },
         BadInput{ "beside the view", beside, 1.0, false } })
  {
    int said = 0;
    const double ratio = SlabRatio(bad.Input, 0.0, 1.0, bad.Ratio, worst, &said);
    std::printf("%s: graded / unshadowed %.5f, %d warning(s)\n", bad.Name, ratio, said);
    Check(std::abs(ratio - bad.Ratio) < 0.01, bad.Name);
    Check(bad.Warns ? said == 1 : said == 0, bad.Name);
  }
  return pss::test::Failures() != 0;
}
