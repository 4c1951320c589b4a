// A light's shadow maps (pss::gl::ShadowMaps) and the positional light's uniforms.
#include "Stages/ShadowMaps.h"

#include "Frame/FrameInput.h"
#include "Stages/vtkScatteringVolumeShadow.h"

#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace pss
{
namespace gl
{

PositionalLightUniforms MakePositionalLightUniforms(const FrameInput& frame)
{
  PositionalLightUniforms u;
  const pss::SceneLight& light = frame.Light;
  const glm::vec3 position(light.Position - frame.Camera.Eye);
  std::copy(glm::value_ptr(position), glm::value_ptr(position) + 3, u.Position);
  const glm::vec3 axis(light.Direction);
  std::copy(glm::value_ptr(axis), glm::value_ptr(axis) + 3, u.SpotAxis);
  u.SpotCos = light.Type == pss::LightType::Spot ? float(std::cos(glm::radians(light.ConeAngle))) : -2.0f;
  u.SpotExponent = float(light.Exponent);
  const glm::vec3 attenuation(light.Attenuation);
  std::copy(glm::value_ptr(attenuation), glm::value_ptr(attenuation) + 3, u.Attenuation);
  const glm::dmat4 fromEye = glm::translate(glm::dmat4(1.0), frame.Camera.Eye);
  for (size_t i = 0; i < frame.Faces.size(); ++i)
  {
    const int face = frame.Faces[i].Face;
    u.FaceSlot[face] = int(i);
    const glm::mat4 eyeToClip(frame.Faces[i].WorldToClip * fromEye);
    std::copy(glm::value_ptr(eyeToClip), glm::value_ptr(eyeToClip) + 16, u.FaceEyeToClip + 16 * face);
  }
  return u;
}

void SetPositionalLightUniforms(vtkShaderProgram* program, const PositionalLightUniforms& u)
{
  program->SetUniform3f("pssLightPosition", u.Position);
  program->SetUniform3f("pssSpotAxis", u.SpotAxis);
  program->SetUniformf("pssSpotCos", u.SpotCos);
  program->SetUniformf("pssSpotExponent", u.SpotExponent);
  program->SetUniform3f("pssAttenuation", u.Attenuation);
  program->SetUniform1iv("pssFaceSlot", 6, u.FaceSlot);
  program->SetUniformMatrix4x4v("pssFaceEyeToClip", 6, const_cast<float*>(u.FaceEyeToClip));
}

void ShadowMaps::Configure(
  vtkMultiProcessController* controller, vtkScatteringVolumeShadow* volumes, double volumeThreshold)
{
  this->Controller = controller;
  this->Volumes = volumes;
  this->VolumeThreshold = volumeThreshold;
}

void ShadowMaps::ConfigureMap(vtkLightDepthMap* map) const
{
  map->SetController(this->Controller);
  if (this->Volumes)
  {
    this->Volumes->SetThreshold(this->VolumeThreshold);
  }
  map->SetVolumeShadow(this->Volumes);
}

vtkLightDepthMap* ShadowMaps::Directional()
{
  this->ConfigureMap(this->DepthMap);
  return this->DepthMap;
}

bool ShadowMaps::RenderFaces(const FrameInput& frame, int size)
{
  this->Faces.resize(frame.Faces.size());
  for (size_t f = 0; f < frame.Faces.size(); ++f)
  {
    if (!this->Faces[f])
    {
      this->Faces[f] = vtkSmartPointer<vtkLightDepthMap>::New();
    }
    this->ConfigureMap(this->Faces[f]);
    this->Faces[f]->Render(frame.Renderer, frame.Faces[f].WorldToClip, size, size);
  }
  return !this->Faces.empty();
}

int ShadowMaps::BindDirectional()
{
  vtkTextureObject* depth = this->DepthMap->GetDepthTexture();
  depth->Activate();
  this->DirectionalBound = true;
  return depth->GetTextureUnit();
}

std::vector<int> ShadowMaps::BindFaces()
{
  std::vector<int> units;
  for (vtkLightDepthMap* face : this->Faces)
  {
    vtkTextureObject* depth = face->GetDepthTexture();
    depth->Activate();
    units.push_back(depth->GetTextureUnit());
  }
  this->FacesBound = this->FaceCount();
  return units;
}

void ShadowMaps::Unbind()
{
  for (int i = 0; i < this->FacesBound; ++i)
  {
    this->Faces[i]->GetDepthTexture()->Deactivate();
  }
  if (this->DirectionalBound)
  {
    this->DepthMap->GetDepthTexture()->Deactivate();
  }
  this->FacesBound = 0;
  this->DirectionalBound = false;
}

void ShadowMaps::Release(vtkWindow* w)
{
  this->DepthMap->ReleaseGraphicsResources(w);
  for (vtkLightDepthMap* face : this->Faces)
  {
    face->ReleaseGraphicsResources(w);
  }
  this->Faces.clear();
  this->FacesBound = 0;
  this->DirectionalBound = false;
}

long long ShadowMaps::Bytes() const
{
  long long bytes = 0;
  auto add = [&bytes](vtkLightDepthMap* map) {
    if (vtkTextureObject* depth = map->GetDepthTexture())
    {
      bytes += 4LL * depth->GetWidth() * depth->GetHeight();
    }
  };
  add(this->DepthMap);
  for (vtkLightDepthMap* face : this->Faces)
  {
    add(face);
  }
  return bytes;
}

} // namespace gl
} // namespace pss
