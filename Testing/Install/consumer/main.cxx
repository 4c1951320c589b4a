// Uses one thing from each installed library; exits 0 when they all work.
#include "FourierBasis.h"
#include "vtkNew.h"
#include "vtkScatteringGeometry.h"
#include "vtkScatteringImageMetrics.h"
#ifdef PSS_CONSUMER_OPENVDB
#include "vtkOpenVDBReader.h"
#endif

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkScatteringGeometry> geometry;
  vtkNew<vtkScatteringImageMetrics> metrics;
  bool ok = std::abs(pss::FourierFrequency(1) - 3.14159265358979) < 1e-12 &&
    vtkScatteringGeometry::FindScatteringLight(nullptr) == nullptr && std::isnan(metrics->GetRMSError());
#ifdef PSS_CONSUMER_OPENVDB
  // The reader of the VTK configuration's package (ParaView's plugin holds its own).
  vtkNew<vtkOpenVDBReader> reader;
  ok = ok && reader->GetNumberOfGrids() == 0 && !vtkOpenVDBReader::CanReadFile("/nonexistent.vdb");
#endif
  std::printf("consumer: %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
