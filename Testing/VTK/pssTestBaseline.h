// Regression images against baselines, with a verdict that fails a wrong image.
//
// Kept on top of VTK's own verdict (vtkRegressionTestImage), whose error is an average over
// shifted, smoothed neighbourhoods and hard to bound: an earlier check scored the colonnade
// against the *forest's* baseline 0.026 with vtkRegressionTestImageThreshold, a pass at its
// threshold 2 (through vtkRegressionTestImage's 0.15 the pair now scores 11.9 and fails). The
// verdict here is per pixel, in 8-bit levels, through OpenImageIO's compare
// (vtkScatteringImageMetrics): the mean absolute difference at most MeanLevels, and at most
// FailFraction of the pixels off by more than FailLevels in some channel. The same stack
// renders these images identically (0 levels, VTK 9.1 against ParaView 5.11's VTK); a changed
// default or view exceeds both.
#ifndef pssTestBaseline_h
#define pssTestBaseline_h

#include "pssTestCheck.h"
#include "vtkScatteringImageMetrics.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <cstdio>
#include <string>

namespace pss
{
namespace test
{

struct BaselineTolerance
{
  double MeanLevels = 0.5;
  double FailLevels = 16.0;
  double FailFraction = 0.002;
};

/// The window's back buffer as an RGB image: the part in @p viewport (normalised, as
/// vtkWindowToImageFilter::SetViewport), at @p scale times its size (rendered in tiles).
inline vtkSmartPointer<vtkImageData> GrabRGB(vtkRenderWindow* window,
  const double viewport[4] = nullptr, int scale = 1)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  if (viewport)
  {
    grab->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  }
  grab->SetScale(scale, scale);
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/// Compares the window's image (RGB) with the PNG @p baseline. Writes the image to
/// @p tempDir/@p name.png whatever the verdict (a failed or missing baseline can be looked at
/// and, once understood, copied over). Returns true if it matches.
inline bool MatchesBaseline(vtkRenderWindow* window, const std::string& baseline,
  const std::string& tempDir, const std::string& name, BaselineTolerance tolerance = {})
{
  vtkSmartPointer<vtkImageData> image = GrabRGB(window);
  const std::string output = tempDir + "/" + name + ".png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(output.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (!vtksys::SystemTools::FileExists(baseline))
  {
    std::fprintf(stderr, "FAILED: baseline %s is missing; the image is %s\n", baseline.c_str(),
      output.c_str());
    return false;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkNew<vtkScatteringImageMetrics> metrics;
  metrics->SetFailThreshold(tolerance.FailLevels);
  if (!metrics->Compare(image, reader->GetOutput()))
  {
    std::fprintf(stderr, "FAILED: %s cannot be compared with %s\n", output.c_str(), baseline.c_str());
    return false;
  }
  const bool match = metrics->GetMeanError() <= tolerance.MeanLevels &&
    metrics->GetFailFraction() <= tolerance.FailFraction;
  std::printf("%s against %s: mean %.3f levels, %.4f%% of pixels off by more than %g levels, "
              "max %g (tolerance: mean %g, %.2f%%)\n",
    output.c_str(), baseline.c_str(), metrics->GetMeanError(), 100.0 * metrics->GetFailFraction(),
    tolerance.FailLevels, metrics->GetMaxError(), tolerance.MeanLevels,
    100.0 * tolerance.FailFraction);
  return match;
}

} // namespace test
} // namespace pss

#endif
