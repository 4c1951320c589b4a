#include "Stages/TransmittanceMap.h"

#include "Frame/FrameInput.h"
#include "GL/GLObjects.h"
#include "Frame/StageHost.h"
#include "Stages/vtkScatteringVolumeShadow.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstdint>

namespace pss
{
namespace gl
{

namespace
{
glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 out(1.0);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c][r] = m->GetElement(r, c);
    }
  }
  return out;
}

std::vector<vtkVolume*> VisibleVolumes(vtkRenderer* renderer)
{
  std::vector<vtkVolume*> volumes;
  vtkCollectionSimpleIterator it;
  renderer->GetViewProps()->InitTraversal(it);
  while (vtkProp* p = renderer->GetViewProps()->GetNextProp(it))
  {
    auto* volume = vtkVolume::SafeDownCast(p);
    if (volume && volume->GetVisibility() && volume->GetMapper() && volume->GetProperty())
    {
      volumes.push_back(volume);
    }
  }
  return volumes;
}
}

bool TransmittanceMap::Extinction(vtkVolume* volume, pss::PlacedExtinction& out, std::string& why)
{
  vtkImageData* image = nullptr;
  vtkDataArray* scalars = vtkScatteringVolumeShadow::GetPointScalars(volume, image);
  vtkVolumeProperty* property = volume->GetProperty();
  vtkPiecewiseFunction* opacity = property ? property->GetScalarOpacity(0) : nullptr;
  if (!scalars || !opacity)
  {
    why = "a volume whose input is not vtkImageData with point scalars and an opacity transfer "
          "function holds no light back";
    return false;
  }
  pss::ExtinctionGrid& grid = out.Grid;
  out.WorldToGrid = PlaceImage(image, ToGlm(volume->GetMatrix()), grid);
  const vtkIdType points = vtkIdType(grid.Dimensions.x) * grid.Dimensions.y * grid.Dimensions.z;
  if (points <= 0 || scalars->GetNumberOfTuples() != points)
  {
    why = "a volume's scalars do not match its image's points: it holds no light back";
    return false;
  }
  // VTK's opacity per unit distance (vtkVolumeProperty::SetScalarOpacityUnitDistance) as
  // extinction per world unit; a NaN scalar or opacity holds nothing back.
  const double unit = property->GetScalarOpacityUnitDistance(0);
  grid.Sigma.resize(size_t(points));
  vtkIdType notFinite = 0;
  for (vtkIdType i = 0; i < points; ++i)
  {
    const double s = scalars->GetComponent(i, 0);
    notFinite += std::isfinite(s) ? 0 : 1;
    grid.Sigma[size_t(i)] = std::isfinite(s) ? pss::OpacityToExtinction(opacity->GetValue(s), unit) : 0.0;
  }
  bool outOfRange = false;
  for (int n = 0; n < opacity->GetSize(); ++n)
  {
    double node[4];
    opacity->GetNodeValue(n, node);
    outOfRange = outOfRange || !(node[1] >= 0.0);
  }
  // What the volume holds back is still right where its input is; these parts are read as
  // empty, and said so once.
  why = notFinite > 0 ? "a volume's scalars hold " + std::to_string(notFinite) +
      " values that are not finite: they hold no light back"
    : outOfRange ? "a volume's opacity transfer function has values below 0 or NaN: they are "
                   "read as 0 (no extinction)"
                 : "";
  return true;
}

glm::dmat4 TransmittanceMap::PlaceImage(
  vtkImageData* image, const glm::dmat4& propToWorld, pss::ExtinctionGrid& grid)
{
  int dims[3], extent[6];
  image->GetDimensions(dims);
  image->GetExtent(extent);
  const double* spacing = image->GetSpacing();
  grid.Dimensions = glm::ivec3(dims[0], dims[1], dims[2]);
  grid.Spacing = glm::dvec3(spacing[0], spacing[1], spacing[2]);
  grid.Origin = glm::dvec3(extent[0], extent[2], extent[4]) * grid.Spacing;
  // The points' frame: index times spacing, turned by the image's direction, moved to its
  // origin, then placed by the prop's matrix.
  glm::dmat4 physical(1.0);
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      physical[c][r] = direction->GetElement(r, c);
    }
    physical[3][r] = image->GetOrigin()[r];
  }
  return glm::inverse(propToWorld * physical);
}

bool TransmittanceMap::ReplacesCasters(StageHost& host, const FrameInput& frame, bool graded)
{
  if (!graded && !frame.Density)
  {
    this->Release();
    return false;
  }
  const bool made = this->Prepare(host, frame, graded);
  return graded && (made || !this->LightAmongVolumes);
}

bool TransmittanceMap::Prepare(StageHost& host, const FrameInput& frame, bool withVolumes)
{
  const std::vector<vtkVolume*> volumes =
    withVolumes ? VisibleVolumes(frame.Renderer) : std::vector<vtkVolume*>();
  const bool positional = frame.Light.IsPositional();
  const glm::dvec3 light = positional ? frame.Light.Position : frame.Light.Direction;
  // The density's version names its grid; its extinction is that times the frame's sigma_0.
  std::vector<double> key = { double(positional), light.x, light.y, light.z,
    double(withVolumes), frame.Density ? double(frame.DensityVersion) : -1.0,
    frame.Density ? frame.SigmaT : 0.0 };
  for (vtkVolume* volume : volumes)
  {
    auto* mapper = vtkAbstractVolumeMapper::SafeDownCast(volume->GetMapper());
    vtkDataObject* input = mapper ? mapper->GetDataObjectInput() : nullptr;
    key.insert(key.end(), { double(reinterpret_cast<std::uintptr_t>(volume)),
      double(volume->GetRedrawMTime()), double(input ? input->GetMTime() : 0) });
  }
  if (key == this->Key)
  {
    return this->Active();
  }
  this->Key = key;
  host.BeginStage("volume transmittance");
  std::vector<pss::PlacedExtinction> placed;
  for (vtkVolume* volume : volumes)
  {
    pss::PlacedExtinction extinction;
    std::string why;
    const bool read = Extinction(volume, extinction, why);
    if (!why.empty())
    {
      host.WarnOnce(why, read ? "volume extinction input" : "volume extinction");
    }
    if (read)
    {
      placed.push_back(std::move(extinction));
    }
  }
  if (frame.Density)
  {
    placed.push_back(frame.Density->Extinction(frame.SigmaT));
  }
  bool& among = this->LightAmongVolumes;
  among = false;
  this->Map = positional
    ? pss::MakePositionalTransmittanceMap(placed, light, pss::MaxTransmittanceTexels, &among)
    : pss::MakeDirectionalTransmittanceMap(placed, light);
  if (among)
  {
    host.WarnOnce(frame.Density
        ? "the light is inside the density volume or among the volumes (within their bounds "
          "seen from it): the grid holds none of its light back, and volumes cast "
          "VolumeShadowThreshold's binary shadow"
        : "the light is among the volumes (within their bounds seen from it): their graded "
          "shadows are not made, they cast VolumeShadowThreshold's binary shadow",
      "light among volumes");
  }
  if (!this->Map.Empty())
  {
    if (!this->Texture)
    {
      this->Texture = vtkSmartPointer<vtkTextureObject>::New();
      this->Texture->SetContext(host.Context());
    }
    const glm::ivec3 n = this->Map.Size;
    this->Texture->Create3DFromRaw(n.x, n.y, n.z, 1, VTK_FLOAT, this->Map.T.data());
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
    this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  }
  host.EndStage();
  return this->Active();
}

TransmittanceMap::Uniforms TransmittanceMap::Bind(const FrameInput& frame)
{
  Uniforms u;
  this->Texture->Activate();
  u.Unit = this->Texture->GetTextureUnit();
  // The shaders' points are relative to the eye.
  const glm::dmat4 eyeToTexture =
    this->Map.WorldToTexture() * glm::translate(glm::dmat4(1.0), frame.Camera.Eye);
  u.EyeToTexture = glm::mat4(eyeToTexture);
  u.TextureToEye = glm::mat4(glm::inverse(eyeToTexture));
  u.Light = glm::vec3(this->Map.Light - frame.Camera.Eye);
  u.Distance = glm::vec3(this->Map.DistanceToTexture());
  return u;
}

void TransmittanceMap::SetUniforms(vtkShaderProgram* program, const FrameInput& frame)
{
  if (!this->Active())
  {
    return;
  }
  Uniforms u = this->Bind(frame);
  program->SetUniformi("pssVolumeTransmittance", u.Unit);
  program->SetUniformMatrix4x4("pssEyeToTransmittance", glm::value_ptr(u.EyeToTexture));
  if (this->Map.Positional)
  {
    program->SetUniform3f("pssTransmittanceLight", glm::value_ptr(u.Light));
    program->SetUniform3f("pssTransmittanceDistance", glm::value_ptr(u.Distance));
  }
}

void TransmittanceMap::SetUniforms(ComputeProgram& program, const FrameInput& frame)
{
  if (!this->Active())
  {
    return;
  }
  const Uniforms u = this->Bind(frame);
  program.SetInt("pssVolumeTransmittance", u.Unit);
  program.SetMat4("pssEyeToTransmittance", glm::value_ptr(u.EyeToTexture));
  if (this->Map.Positional)
  {
    program.SetVec3("pssTransmittanceLight", glm::value_ptr(u.Light));
    program.SetVec3("pssTransmittanceDistance", glm::value_ptr(u.Distance));
  }
  else
  {
    program.SetMat4("pssTransmittanceToEye", glm::value_ptr(u.TextureToEye));
  }
}

void TransmittanceMap::Finish()
{
  if (this->Texture)
  {
    this->Texture->Deactivate();
  }
}

void TransmittanceMap::Release()
{
  this->Texture = nullptr; // frees itself through its resource callback
  this->Map = pss::LightTransmittanceMap();
  this->Key.clear();
  this->LightAmongVolumes = false;
}

} // namespace gl
} // namespace pss
