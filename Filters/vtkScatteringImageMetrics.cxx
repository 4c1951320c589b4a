#include "vtkScatteringImageMetrics.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkScatteringImageMetrics);

namespace
{
// vtkImageData scalars as a float OpenImageIO buffer (rows as stored; the order does not
// matter for the statistics computed here).
bool ToImageBuf(vtkImageData* image, OIIO::ImageBuf& out)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  const int channels = scalars->GetNumberOfComponents();
  const OIIO::ImageSpec spec(dims[0], dims[1] * dims[2], channels, OIIO::TypeDesc::FLOAT);
  out.reset(spec);
  std::vector<float> pixels(size_t(scalars->GetNumberOfTuples()) * channels);
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < channels; ++c)
    {
      pixels[size_t(i) * channels + c] = static_cast<float>(scalars->GetComponent(i, c));
    }
  }
  return out.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels.data());
}
}

double vtkScatteringImageMetrics::NaN()
{
  return std::numeric_limits<double>::quiet_NaN();
}

bool vtkScatteringImageMetrics::Compare(vtkImageData* image, vtkImageData* reference)
{
  this->RMSError = this->MaxError = this->MeanError = this->FailFraction = this->ReferenceRMS = NaN();
  if (!image || !reference)
  {
    vtkErrorMacro("Compare needs an image and a reference; got a null pointer.");
    return false;
  }
  int a[3], b[3];
  image->GetDimensions(a);
  reference->GetDimensions(b);
  vtkDataArray* sa = image->GetPointData()->GetScalars();
  vtkDataArray* sb = reference->GetPointData()->GetScalars();
  if (!sa || !sb)
  {
    vtkErrorMacro("Compare needs point scalars on both images.");
    return false;
  }
  if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2] ||
    sa->GetNumberOfComponents() != sb->GetNumberOfComponents())
  {
    vtkErrorMacro("Image " << a[0] << "x" << a[1] << "x" << a[2] << " with "
                           << sa->GetNumberOfComponents() << " components does not match reference "
                           << b[0] << "x" << b[1] << "x" << b[2] << " with "
                           << sb->GetNumberOfComponents() << " components.");
    return false;
  }
  OIIO::ImageBuf bufA, bufB;
  if (!ToImageBuf(image, bufA) || !ToImageBuf(reference, bufB))
  {
    vtkErrorMacro("Could not convert the images for OpenImageIO.");
    return false;
  }
  // Thresholds at +inf: OpenImageIO sets `error` whenever a value exceeds the fail threshold,
  // and we want the statistics, not a pass/fail verdict.
  const float never = std::numeric_limits<float>::infinity();
  const auto diff = OIIO::ImageBufAlgo::compare(bufA, bufB, float(this->FailThreshold), never);
  // `error` is also set when pixels fail the threshold: then it is a result, not a failure.
  if (diff.error && diff.nfail == 0)
  {
    vtkErrorMacro("OpenImageIO compare failed: " << OIIO::geterror());
    return false;
  }
  const auto stats = OIIO::ImageBufAlgo::computePixelStats(bufB);
  double sumSquares = 0.0;
  size_t count = 0;
  for (size_t c = 0; c < stats.sum2.size(); ++c)
  {
    sumSquares += stats.sum2[c];
    count += stats.finitecount[c];
  }
  this->RMSError = diff.rms_error;
  this->MaxError = diff.maxerror;
  this->MeanError = diff.meanerror;
  const double pixels = double(bufA.spec().width) * bufA.spec().height;
  this->FailFraction = pixels > 0.0 ? double(diff.nfail) / pixels : 0.0;
  this->ReferenceRMS = count ? std::sqrt(sumSquares / count) : 0.0;
  return true;
}

double vtkScatteringImageMetrics::GetRelativeRMSError() const
{
  if (std::isnan(this->RMSError) || std::isnan(this->ReferenceRMS))
  {
    return NaN();
  }
  if (this->ReferenceRMS > 0.0)
  {
    return this->RMSError / this->ReferenceRMS;
  }
  return this->RMSError == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
}

double vtkScatteringImageMetrics::GetRelativeMaxError() const
{
  if (std::isnan(this->MaxError) || std::isnan(this->ReferenceRMS))
  {
    return NaN();
  }
  if (this->ReferenceRMS > 0.0)
  {
    return this->MaxError / this->ReferenceRMS;
  }
  return this->MaxError == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
}

void vtkScatteringImageMetrics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RMSError: " << this->RMSError << "\n";
  os << indent << "MaxError: " << this->MaxError << "\n";
  os << indent << "MeanError: " << this->MeanError << "\n";
  os << indent << "FailThreshold: " << this->FailThreshold << "\n";
  os << indent << "FailFraction: " << this->FailFraction << "\n";
  os << indent << "ReferenceRMS: " << this->ReferenceRMS << "\n";
}
