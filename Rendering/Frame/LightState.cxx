// Each scattering light's state (vtkScatteringPass::LightState): its shadow maps and ray
// march, its pattern, its composite programs and its method's stages.
#include "vtkScatteringPass.h"

#include "Frame/LightState.h"
#include "Frame/PassHost.h"

#include "vtkTextureObject.h"

vtkScatteringPass::LightState& vtkScatteringPass::Host::Current()
{
  while (this->Lights.size() <= size_t(this->CurrentLight))
  {
    this->Lights.push_back(std::make_unique<LightState>());
  }
  return *this->Lights[this->CurrentLight];
}

vtkScatteringPass::MethodState* vtkScatteringPass::GetMethodState()
{
  LightState& light = this->Internal->Current();
  if (!light.Method)
  {
    light.Method = this->NewMethodState();
  }
  return light.Method.get();
}

vtkScatteringPass::MethodState* vtkScatteringPass::GetMethodStateOf(int index) const
{
  return index >= 0 && size_t(index) < this->Internal->Lights.size() ? this->Internal->Lights[index]->Method.get()
                                                           : nullptr;
}

pss::gl::LightPatternTexture& vtkScatteringPass::GetLightPattern()
{
  return this->Internal->Current().Pattern;
}

void vtkScatteringPass::LightState::Release(vtkWindow* w, bool contextCurrent)
{
  if (this->Method)
  {
    this->Method->Release(contextCurrent);
  }
  this->Maps.Release(w);
  this->MarchMaps.Release(w);
  this->March.Release();
  this->Pattern.Release();
  this->Composite.Release();
}

long long vtkScatteringPass::LightState::Bytes() const
{
  return (this->Method ? this->Method->Bytes() : 0) + this->Maps.Bytes() + this->MarchMaps.Bytes() +
    this->March.Bytes();
}

namespace
{
/// The binary casters' threshold: 0 (none) when volumes cast no shadow.
double CasterThreshold(vtkScatteringMedium* medium)
{
  return medium->GetVolumeShadowMode() == vtkScatteringMedium::VOLUME_SHADOWS_OFF
    ? 0.0
    : medium->GetVolumeShadowThreshold();
}
}

pss::gl::ShadowMaps& vtkScatteringPass::GetShadowMaps()
{
  pss::gl::ShadowMaps& maps = this->Internal->Current().Maps;
  maps.Configure(this->Controller, this->Internal->VolumeShadow,
    CasterThreshold(this->Medium));
  return maps;
}

pss::gl::RayMarch& vtkScatteringPass::GetRayMarch()
{
  LightState& light = this->Internal->Current();
  light.MarchMaps.Configure(this->Controller, this->Internal->VolumeShadow,
    CasterThreshold(this->Medium));
  return light.March;
}
