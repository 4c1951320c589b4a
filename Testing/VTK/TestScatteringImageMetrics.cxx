// vtkScatteringImageMetrics: RMSE, max error and reference RMS through OpenImageIO, and clear
// errors (no crash, NaN results) for mismatched input.
#include "vtkScatteringImageMetrics.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "pssTestCheck.h"

#include <cmath>
#include <cstdio>

using pss::test::Check;

namespace
{

vtkImageData* MakeImage(int w, int h, int channels, float base, float bump)
{
  vtkImageData* image = vtkImageData::New();
  image->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(channels);
  values->SetNumberOfTuples(w * h);
  for (int i = 0; i < w * h; ++i)
  {
    for (int c = 0; c < channels; ++c)
    {
      values->SetComponent(i, c, base + (i == 5 ? bump : 0.0f));
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}
}

int main()
{
  vtkNew<vtkScatteringImageMetrics> metrics;
  vtkImageData* reference = MakeImage(10, 10, 3, 0.5f, 0.0f);
  vtkImageData* image = MakeImage(10, 10, 3, 0.5f, 0.25f); // one pixel off by 0.25
  Check(metrics->Compare(image, reference), "compare succeeds");
  // One of 100 pixels differs by 0.25 in all channels: RMSE = sqrt(0.25^2 / 100) = 0.025.
  Check(std::abs(metrics->GetRMSError() - 0.025) < 1e-6, "RMSE 0.025");
  Check(std::abs(metrics->GetMaxError() - 0.25) < 1e-6, "max error 0.25");
  Check(std::abs(metrics->GetReferenceRMS() - 0.5) < 1e-6, "reference RMS 0.5");
  Check(std::abs(metrics->GetRelativeRMSError() - 0.05) < 1e-6, "relative RMSE 0.05");
  Check(metrics->Compare(reference, reference) && metrics->GetRMSError() == 0.0, "identical: 0");

  // Mismatches are errors (reported through vtkErrorMacro; silenced here) with NaN results.
  vtkObject::GlobalWarningDisplayOff();
  vtkImageData* small = MakeImage(5, 10, 3, 0.5f, 0.0f);
  vtkImageData* gray = MakeImage(10, 10, 1, 0.5f, 0.0f);
  Check(!metrics->Compare(small, reference), "size mismatch rejected");
  Check(std::isnan(metrics->GetRMSError()), "NaN after a failed compare");
  Check(std::isnan(metrics->GetRelativeRMSError()), "relative NaN after a failed compare");
  Check(!metrics->Compare(gray, reference), "channel mismatch rejected");
  Check(!metrics->Compare(nullptr, reference), "null rejected");
  vtkObject::GlobalWarningDisplayOn();

  for (vtkImageData* i : { reference, image, small, gray })
  {
    i->Delete();
  }
  std::printf("%s\n", pss::test::Failures() ? "TestScatteringImageMetrics failed" : "TestScatteringImageMetrics passed");
  return pss::test::Failures() ? 1 : 0;
}
