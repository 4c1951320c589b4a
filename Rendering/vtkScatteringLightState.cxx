// Each scattering light's state (vtkScatteringPass::LightState): its depth maps, its
// pattern, its composite programs and its method's stages; and the positional light's uniforms.
#include "vtkScatteringPass.h"

#include "vtkScatteringFrameInput.h"
#include "vtkScatteringLightState.h"
#include "vtkScatteringVolumeShadow.h"

#include "vtkOpenGLQuadHelper.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

vtkScatteringPass::LightState& vtkScatteringPass::Current()
{
  while (this->Lights.size() <= size_t(this->CurrentLight))
  {
    this->Lights.push_back(std::make_unique<LightState>());
  }
  return *this->Lights[this->CurrentLight];
}

vtkScatteringPass::MethodState* vtkScatteringPass::GetMethodState()
{
  LightState& light = this->Current();
  if (!light.Method)
  {
    light.Method = this->NewMethodState();
  }
  return light.Method.get();
}

vtkScatteringPass::MethodState* vtkScatteringPass::GetMethodStateOf(int index) const
{
  return index >= 0 && size_t(index) < this->Lights.size() ? this->Lights[index]->Method.get()
                                                           : nullptr;
}

pss::gl::LightPatternTexture& vtkScatteringPass::GetLightPattern()
{
  return this->Current().Pattern;
}

vtkScatteringPass::LightState::~LightState()
{
  for (CompositeProgram& composite : this->Programs)
  {
    delete composite.Quad;
  }
}

void vtkScatteringPass::LightState::Release(vtkWindow* w, bool contextCurrent)
{
  if (this->Method)
  {
    this->Method->Release(contextCurrent);
  }
  this->DepthMap->ReleaseGraphicsResources(w);
  for (vtkLightDepthMap* face : this->ShadowFaces)
  {
    face->ReleaseGraphicsResources(w);
  }
  this->ShadowFaces.clear();
  this->Pattern.Release();
  for (CompositeProgram& composite : this->Programs)
  {
    delete composite.Quad;
    composite = CompositeProgram();
  }
  this->RayMarchKey.clear();
  this->RayMarchBoundFaces = 0;
  this->RayMarchBoundDepth = false;
}

long long vtkScatteringPass::LightState::Bytes() const
{
  long long bytes = this->Method ? this->Method->Bytes() : 0;
  if (vtkTextureObject* map = this->DepthMap->GetDepthTexture())
  {
    bytes += 4LL * map->GetWidth() * map->GetHeight();
  }
  for (vtkLightDepthMap* face : this->ShadowFaces)
  {
    if (vtkTextureObject* map = face->GetDepthTexture())
    {
      bytes += 4LL * map->GetWidth() * map->GetHeight();
    }
  }
  return bytes;
}

vtkScatteringPass::PositionalLightUniforms vtkScatteringPass::MakePositionalLightUniforms(
  const FrameInput& frame)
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

void vtkScatteringPass::SetPositionalLightUniforms(
  vtkShaderProgram* program, const PositionalLightUniforms& u)
{
  program->SetUniform3f("pssLightPosition", u.Position);
  program->SetUniform3f("pssSpotAxis", u.SpotAxis);
  program->SetUniformf("pssSpotCos", u.SpotCos);
  program->SetUniformf("pssSpotExponent", u.SpotExponent);
  program->SetUniform3f("pssAttenuation", u.Attenuation);
  program->SetUniform1iv("pssFaceSlot", 6, u.FaceSlot);
  program->SetUniformMatrix4x4v("pssFaceEyeToClip", 6, const_cast<float*>(u.FaceEyeToClip));
}

namespace
{
/// Every light's maps are drawn alike: the pass's controller and volume casters.
void ConfigureDepthMap(vtkLightDepthMap* map, vtkMultiProcessController* controller,
  vtkScatteringVolumeShadow* volumes, double threshold)
{
  map->SetController(controller);
  volumes->SetThreshold(threshold);
  map->SetVolumeShadow(volumes);
}
}

vtkLightDepthMap* vtkScatteringPass::GetLightDepthMap()
{
  vtkLightDepthMap* map = this->Current().DepthMap;
  ConfigureDepthMap(map, this->Controller, this->VolumeShadow, this->VolumeShadowThreshold);
  return map;
}

bool vtkScatteringPass::RenderShadowFaces(const FrameInput& frame, int size)
{
  size = this->ClampTextureSize("a shadow face's size", size, frame);
  std::vector<vtkSmartPointer<vtkLightDepthMap>>& faces = this->Current().ShadowFaces;
  faces.resize(frame.Faces.size());
  for (size_t f = 0; f < frame.Faces.size(); ++f)
  {
    if (!faces[f])
    {
      faces[f] = vtkSmartPointer<vtkLightDepthMap>::New();
    }
    ConfigureDepthMap(faces[f], this->Controller, this->VolumeShadow, this->VolumeShadowThreshold);
    faces[f]->Render(frame.Renderer, frame.Faces[f].WorldToClip, size, size);
  }
  return !faces.empty();
}

vtkLightDepthMap* vtkScatteringPass::GetShadowFace(int i)
{
  std::vector<vtkSmartPointer<vtkLightDepthMap>>& faces = this->Current().ShadowFaces;
  return i >= 0 && size_t(i) < faces.size() ? faces[i].GetPointer() : nullptr;
}

int vtkScatteringPass::GetNumberOfShadowFaces()
{
  return static_cast<int>(this->Current().ShadowFaces.size());
}

