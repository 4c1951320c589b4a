// Uses one thing from each installed library; exits 0 when they all work.
#include "FourierBasis.h"
#include "vtkNew.h"
#include "vtkScatteringGeometry.h"
#include "vtkScatteringImageMetrics.h"

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkScatteringGeometry> geometry;
  vtkNew<vtkScatteringImageMetrics> metrics;
  const bool ok = std::abs(pss::FourierFrequency(1) - 3.14159265358979) < 1e-12 &&
    vtkScatteringGeometry::FindScatteringLight(nullptr) == nullptr && std::isnan(metrics->GetRMSError());
  std::printf("consumer: %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
