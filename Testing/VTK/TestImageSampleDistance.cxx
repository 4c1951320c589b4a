// ImageSampleDistance: the in-scattering evaluated once per N x N block and
// upsampled with the depth buffer (DepthAwareUpsampling.h, Frame/Upsampling.h):
//   TestImageSampleDistance SCENE BOUND
// Rendered at sample distance 1 (A) and 2 (B) by the same pass, scattering only:
// - pixel by pixel, B is what the core makes of A: a pixel on a block's sample is A's (its
//   ray evaluated in the low-resolution pass), a pixel with a tap near its ray is the
//   depth-aware blend of A at the taps' sample pixels (pss::DepthAwareWeights over the
//   captured depth), any other pixel is A's own (drawn as a point by the full program); to
//   1e-4 of the image's largest value;
// - the GPU listed exactly the core's pixels without a near tap (vtkScatteringReadBack::SilhouettePixelCount),
//   but for those within 0.1% of the tolerance, where fp32 and double may differ;
// - B's relative RMSE against A is under BOUND (the blur of the shafts' edges);
// - with a second light (the additive composite of a further light's pass), the same bound
//   holds: every pixel is added once;
// - the ray-marched pass upsamples too; under a simulated OpenGL 4.1 (no compute shaders) it
//   warns and evaluates every pixel: the image equals A's.
#include "pssTestEvents.h"
#include "pssTestRendering.h"
#include "vtkRayMarchedScatteringPass.h"
#include "vtkScatteringReadBack.h"

#include "DepthAwareUpsampling.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace pss::test;

namespace
{
const int Width = 240, Height = 136, Factor = 2;
const double Sigma = 0.08;

// The length s of each pixel's ray, from the captured depth (double), as pssPixelRay.
std::vector<double> RayLengths(ScatteringView& v)
{
  std::vector<double> lengths(size_t(Width) * Height);
  ForEachPixelRay(v, [&](vtkIdType i, const glm::dvec3&, const glm::dvec3&, double s) { lengths[size_t(i)] = s; });
  return lengths;
}

void Configure(vtkScatteringPass* pass)
{
  pass->GetMedium()->SetExtinctionModeToAbsolute();
  pass->GetMedium()->SetExtinction(Sigma);
  pass->SetOutputModeToInScattering();
}

// B against the core's upsampling of A, pixel by pixel; returns the silhouettes the core finds.
int CompareWithCore(ScatteringView& v, vtkImageData* a, vtkImageData* b, int& uncertain)
{
  const std::vector<double> s = RayLengths(v);
  const int lw = pss::LowResolutionSize(Width, Factor), lh = pss::LowResolutionSize(Height, Factor);
  vtkDataArray* av = a->GetPointData()->GetScalars();
  vtkDataArray* bv = b->GetPointData()->GetScalars();
  const double tolerance = 1e-4 * MaxValue(a);
  const double sigma = v.Pass->GetLastFrame()->GetEffectiveExtinction();
  int silhouettes = 0, wrong = 0, worst = -1;
  double worstError = 0.0;
  uncertain = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const pss::UpsamplingTaps t = pss::UpsamplingTapsOf(x, y, Factor, lw, lh);
      double tapS[4];
      vtkIdType tapPixel[4];
      bool marginal = false;
      for (int j = 0; j < 2; ++j)
      {
        for (int i = 0; i < 2; ++i)
        {
          const int px = pss::SamplePixel(t.X[i], Factor, Width), py = pss::SamplePixel(t.Y[j], Factor, Height);
          tapPixel[i + 2 * j] = vtkIdType(py) * Width + px;
          tapS[i + 2 * j] = s[size_t(tapPixel[i + 2 * j])];
          const double od = sigma * std::abs(tapS[i + 2 * j] - s[size_t(y) * Width + x]);
          marginal |= t.Weight(i, j) > 0.0 &&
            std::abs(od - pss::UpsamplingOpticalDepthTolerance) < 1e-3 * pss::UpsamplingOpticalDepthTolerance;
        }
      }
      double w[4];
      const bool blend = pss::DepthAwareWeights(t, sigma, s[size_t(y) * Width + x], tapS, w);
      silhouettes += blend ? 0 : 1;
      if (marginal)
      {
        ++uncertain;
        continue;
      }
      const vtkIdType p = vtkIdType(y) * Width + x;
      for (int c = 0; c < 3; ++c)
      {
        double expected = av->GetComponent(p, c);
        if (blend)
        {
          const double values[4] = { av->GetComponent(tapPixel[0], c), av->GetComponent(tapPixel[1], c),
            av->GetComponent(tapPixel[2], c), av->GetComponent(tapPixel[3], c) };
          expected = pss::UpsampledValue(w, values);
        }
        const double error = std::abs(bv->GetComponent(p, c) - expected);
        if (error > tolerance)
        {
          ++wrong;
        }
        if (error > worstError)
        {
          worstError = error;
          worst = int(p);
        }
      }
    }
  }
  std::printf("  core vs GPU: %d values off by more than %.3g (largest %.3g at pixel %d); "
              "%d pixels evaluate their own ray, %d within 0.1%% of the tolerance\n",
    wrong, tolerance, worstError, worst, silhouettes, uncertain);
  Check(wrong == 0, "every pixel is the core's upsampling of the full-resolution image");
  return silhouettes;
}
}

int main(int argc, char* argv[])
{
  const std::string scene = argc > 1 ? argv[1] : "spheres";
  const double bound = argc > 2 ? std::atof(argv[2]) : 0.01;

  vtkNew<vtkPrefilteredScatteringPass> pass;
  Configure(pass);
  ScatteringView v;
  if (!v.Setup(scene, pass, Width, Height))
  {
    return 1;
  }
  vtkSmartPointer<vtkImageData> a = v.Render();
  v.Window->MakeCurrent();
  Check(vtkScatteringReadBack::SilhouettePixelCount(pass) == -1, "sample distance 1 lists nothing");
  pass->SetImageSampleDistance(Factor);
  vtkSmartPointer<vtkImageData> b = v.Render();
  Check(GLErrors(v.Window) == 0, "no GL error");
  Check(Finite(b), "finite");
  v.Window->MakeCurrent();
  const int listed = vtkScatteringReadBack::SilhouettePixelCount(pass);
  int uncertain = 0;
  const int silhouettes = CompareWithCore(v, a, b, uncertain);
  std::printf("  the GPU listed %d pixels (%.2f%%), the core %d\n", listed,
    100.0 * listed / (Width * Height), silhouettes);
  Check(std::abs(listed - silhouettes) <= uncertain, "the GPU lists the core's silhouettes");
  const double error = RelativeError(b, a);
  std::printf("  relative RMSE against every pixel's own ray: %.5f (bound %.5f)\n", error, bound);
  Check(error < bound, "sample distance 2 within the bound");

  // A further light: its pass composites additively, each pixel once.
  vtkNew<vtkLight> second;
  second->SetLightTypeToSceneLight();
  second->SetPositional(false);
  second->SetPosition(-0.5, 0.8, 0.3);
  second->SetFocalPoint(0, 0, 0);
  second->SetIntensity(0.5);
  v.Renderer->AddLight(second);
  pass->SetImageSampleDistance(1);
  vtkSmartPointer<vtkImageData> a2 = v.Render();
  pass->SetImageSampleDistance(Factor);
  vtkSmartPointer<vtkImageData> b2 = v.Render();
  Check(pass->GetLastFrame()->GetLightCount() == 2, "two lights scatter");
  const double error2 = RelativeError(b2, a2);
  std::printf("  two lights: relative RMSE %.5f, the second adds %.3f of the first's mean\n", error2,
    MeanValue(a2) / MeanValue(a) - 1.0);
  Check(error2 < bound, "two lights within the bound");
  v.Renderer->RemoveLight(second);

  // The ray-marched pass, and no compute shaders.
  vtkNew<vtkRayMarchedScatteringPass> march;
  march->SetStepCount(128);
  Configure(march);
  ScatteringView r;
  if (!r.Setup(scene, march, Width, Height))
  {
    return 1;
  }
  vtkSmartPointer<vtkImageData> ra = r.Render();
  march->SetImageSampleDistance(Factor);
  vtkSmartPointer<vtkImageData> rb = r.Render();
  const double marchError = RelativeError(rb, ra);
  std::printf("  ray marching: relative RMSE %.5f\n", marchError);
  Check(marchError < bound, "the ray-marched pass upsamples within the bound");
  vtkNew<EventCounter> warnings;
  warnings->Observe(march);
  setenv("PSS_SIMULATE_GL_VERSION", "4.1", 1);
  vtkSmartPointer<vtkImageData> rc = r.Render();
  unsetenv("PSS_SIMULATE_GL_VERSION");
  Check(warnings->Warnings >= 1 && warnings->Last.find("ImageSampleDistance") != std::string::npos,
    "a warning without compute shaders");
  Check(RelativeError(rc, ra) < 1e-6, "without compute shaders every pixel evaluates its ray");
  return Failures() != 0;
}
