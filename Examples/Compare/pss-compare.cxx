// pss-compare: the error of an image against a reference, as the tests and the benchmark
// compute it (vtkScatteringImageMetrics, OpenImageIO): RMSE, max error, the reference's RMS,
// and both relative to it. Usage: pss-compare IMAGE REFERENCE [--difference OUT.exr|OUT.png]
// (a PNG difference is scaled so that the largest error is white).
#include "vtkScatteringImageIO.h"
#include "vtkScatteringImageMetrics.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--difference"))
  {
    std::fprintf(stderr, "usage: pss-compare IMAGE REFERENCE [--difference OUT.exr|OUT.png]\n");
    return 2;
  }
  vtkNew<vtkScatteringImageIO> io;
  vtkNew<vtkImageData> image, reference;
  if (!io->Read(argv[1], image) || !io->Read(argv[2], reference))
  {
    return 1;
  }
  vtkNew<vtkScatteringImageMetrics> metrics;
  if (!metrics->Compare(image, reference))
  {
    return 1;
  }
  std::printf("rmse %.6g max %.6g reference_rms %.6g relative_rmse %.6g relative_max %.6g\n",
    metrics->GetRMSError(), metrics->GetMaxError(), metrics->GetReferenceRMS(),
    metrics->GetRelativeRMSError(), metrics->GetRelativeMaxError());
  if (argc == 5)
  {
    // |image - reference| per value, to look at where the error is.
    vtkDataArray* a = image->GetPointData()->GetScalars();
    vtkDataArray* b = reference->GetPointData()->GetScalars();
    vtkNew<vtkFloatArray> d;
    d->SetNumberOfComponents(a->GetNumberOfComponents());
    d->SetNumberOfTuples(a->GetNumberOfTuples());
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      d->SetValue(i, float(std::abs(a->GetVariantValue(i).ToDouble() - b->GetVariantValue(i).ToDouble())));
    }
    const std::string out = argv[4];
    if (out.size() > 4 && out.compare(out.size() - 4, 4, ".png") == 0 && metrics->GetMaxError() > 0)
    {
      for (vtkIdType i = 0; i < d->GetNumberOfValues(); ++i)
      {
        d->SetValue(i, float(d->GetValue(i) / metrics->GetMaxError()));
      }
    }
    vtkNew<vtkImageData> difference;
    difference->SetDimensions(image->GetDimensions());
    difference->GetPointData()->SetScalars(d);
    if (!io->Write(difference, argv[4]))
    {
      return 1;
    }
  }
  return 0;
}
