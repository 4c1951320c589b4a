/**
 * @class   vtkScatteringImageMetrics
 * @brief   Error of an image against a reference, as the accuracy tests and the benchmark
 *          report it.
 *
 * Compare() takes two vtkImageData of equal dimensions and component count (any scalar type;
 * values are compared as floats, all components together) and computes, through
 * OpenImageIO's ImageBufAlgo::compare:
 * - RMSError, MeanError and MaxError: the root-mean-square, mean and largest absolute
 *   difference;
 * - FailFraction: the fraction of pixels where some component differs by more than
 *   FailThreshold (default +inf: none);
 * - ReferenceRMS: the root-mean-square of the reference's values;
 * - RelativeRMSError = RMSError / ReferenceRMS, and RelativeMaxError = MaxError / ReferenceRMS
 *   (0 when the reference is black and the images agree, +inf when it is black and they don't).
 *
 * Mismatched or missing inputs are reported with vtkErrorMacro; Compare() then returns false
 * and the results are NaN.
 */
#ifndef vtkScatteringImageMetrics_h
#define vtkScatteringImageMetrics_h

#include "pssFiltersScatteringModule.h" // for export macro
#include "vtkObject.h"

#include <limits> // for the default FailThreshold

class vtkImageData;

class PSSFILTERSSCATTERING_EXPORT vtkScatteringImageMetrics : public vtkObject
{
public:
  static vtkScatteringImageMetrics* New();
  vtkTypeMacro(vtkScatteringImageMetrics, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Absolute difference above which a pixel counts in FailFraction. Default +inf.
  vtkSetMacro(FailThreshold, double);
  vtkGetMacro(FailThreshold, double);
  ///@}

  /// Compares @p image with @p reference; true on success.
  bool Compare(vtkImageData* image, vtkImageData* reference);

  ///@{
  /// Results of the last Compare() (NaN before the first, or after a failed one).
  vtkGetMacro(RMSError, double);
  vtkGetMacro(MaxError, double);
  vtkGetMacro(MeanError, double);
  vtkGetMacro(FailFraction, double);
  vtkGetMacro(ReferenceRMS, double);
  double GetRelativeRMSError() const;
  double GetRelativeMaxError() const;
  ///@}

protected:
  vtkScatteringImageMetrics() = default;
  ~vtkScatteringImageMetrics() override = default;

  double RMSError = vtkScatteringImageMetrics::NaN();
  double MaxError = vtkScatteringImageMetrics::NaN();
  double MeanError = vtkScatteringImageMetrics::NaN();
  double FailFraction = vtkScatteringImageMetrics::NaN();
  double FailThreshold = std::numeric_limits<double>::infinity();
  double ReferenceRMS = vtkScatteringImageMetrics::NaN();

private:
  static double NaN();
  vtkScatteringImageMetrics(const vtkScatteringImageMetrics&) = delete;
  void operator=(const vtkScatteringImageMetrics&) = delete;
};

#endif
