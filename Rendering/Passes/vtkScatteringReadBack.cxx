#include "vtkScatteringReadBack.h"

#include "vtkMinMaxScatteringPass.h"
#include "vtkPrefilteredScatteringPass.h"

#include "ScatteringOracle.h"

int vtkScatteringReadBack::SilhouettePixelCount(vtkScatteringPass* pass)
{
  return pass->ReadSilhouettePixelCount();
}

const pss::Rectification* vtkScatteringReadBack::LastRectification(vtkRectifiedScatteringPass* pass)
{
  return pass->GetLastRectification();
}

const pss::LightTransmittanceMap* vtkScatteringReadBack::VolumeTransmittance(vtkRectifiedScatteringPass* pass)
{
  return pass->GetVolumeTransmittance();
}

const std::vector<double>& vtkScatteringReadBack::RowTexelDistanceForms(vtkRectifiedScatteringPass* pass)
{
  return pass->GetRowTexelDistanceForms();
}

bool vtkScatteringReadBack::RectifiedShadowMap(vtkRectifiedScatteringPass* pass, pss::RectifiedShadowMap& out)
{
  return pass->ReadRectifiedShadowMap(out);
}

pss::Reconstruction vtkScatteringReadBack::Reconstruction(vtkPrefilteredScatteringPass* pass)
{
  return pass->GetReconstruction();
}

bool vtkScatteringReadBack::FilteredBasis(vtkPrefilteredScatteringPass* pass, pss::FilteredBasis& out)
{
  return pass->ReadFilteredBasis(out);
}

bool vtkScatteringReadBack::MinMaxHierarchy(vtkMinMaxScatteringPass* pass, pss::MinMaxHierarchy& out)
{
  return pass->ReadMinMaxHierarchy(out);
}
