#include "Stages/DensityTexture.h"

#include "Frame/StageHost.h"
#include "Stages/TransmittanceMap.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pss
{
namespace gl
{

const pss::DensityVolume* DensityTexture::Update(StageHost& host, vtkImageData* image,
  vtkDataArray* density, const glm::dmat4& propToWorld, double scale, double outside)
{
  std::vector<double> key = { double(reinterpret_cast<std::uintptr_t>(image)),
    double(image->GetMTime()), double(reinterpret_cast<std::uintptr_t>(density)),
    double(density->GetMTime()), scale, outside };
  key.insert(key.end(), glm::value_ptr(propToWorld), glm::value_ptr(propToWorld) + 16);
  if (key == this->Key)
  {
    return this->Current();
  }
  this->Key = key;
  this->Valid = false;
  this->Volume = pss::DensityVolume();
  ++this->Made;
  pss::DensityVolume& v = this->Volume;
  v.WorldToGrid = TransmittanceMap::PlaceImage(image, propToWorld, v.Grid);
  const glm::ivec3 n = v.Grid.Dimensions;
  const double* placement = glm::value_ptr(v.WorldToGrid);
  if (!(glm::all(glm::greaterThan(v.Grid.Spacing, glm::dvec3(0.0))) &&
        std::all_of(placement, placement + 16, [](double x) { return std::isfinite(x); })))
  {
    host.WarnOnce("the density volume's spacing is not positive or its placement not "
                  "invertible: the medium is OutsideDensity everywhere",
      "density placement");
    return nullptr;
  }
  if (glm::any(glm::lessThan(n, glm::ivec3(2))) ||
    density->GetNumberOfTuples() != vtkIdType(n.x) * n.y * n.z)
  {
    host.WarnOnce("the density volume has " + std::to_string(n.x) + " x " + std::to_string(n.y) +
        " x " + std::to_string(n.z) +
        " points: it needs at least 2 along each axis, with one value each: the medium is "
        "OutsideDensity everywhere",
      "density grid");
    return nullptr;
  }
  // The grid's values in units of sigma_0; what is not a density (NaN, below 0) is none.
  v.Grid.Sigma.resize(size_t(density->GetNumberOfTuples()));
  vtkIdType bad = 0;
  for (vtkIdType i = 0; i < density->GetNumberOfTuples(); ++i)
  {
    const double rho = density->GetComponent(i, 0);
    const bool usable = rho >= 0.0 && std::isfinite(rho);
    bad += usable ? 0 : 1;
    v.Grid.Sigma[size_t(i)] = usable ? scale * rho : 0.0;
  }
  if (bad > 0)
  {
    host.WarnOnce("the density volume holds " + std::to_string(bad) +
        " values that are NaN, infinite or below 0: they are read as 0",
      "density values");
  }
  v.Outside = scale * outside;
  this->Valid = true;
  return &this->Volume;
}

void DensityTexture::SetUniforms(
  vtkOpenGLRenderWindow* context, vtkShaderProgram* program, const glm::dvec3& eye)
{
  if (!this->Valid)
  {
    return;
  }
  if (!this->Texture || this->Uploaded != this->Made)
  {
    if (!this->Texture)
    {
      this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    }
    this->Texture->SetContext(context);
    const glm::ivec3 n = this->Volume.Grid.Dimensions;
    const std::vector<float> values(this->Volume.Grid.Sigma.begin(), this->Volume.Grid.Sigma.end());
    this->Uploaded = this->Made;
    if (!this->Texture->Create3DFromRaw(n.x, n.y, n.z, 1, VTK_FLOAT, const_cast<float*>(values.data())))
    {
      // A grid beyond the context's 3D texture size (vtkTextureObject reports it): nothing
      // bound, the frame's view of the grid is wrong but finite, as VTK's volume mappers'.
      this->Texture = nullptr;
      return;
    }
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
    this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  }
  if (!this->Texture)
  {
    return;
  }
  this->Texture->Activate();
  // Eye-relative points to the grid's points (0 to n - 1 inside), as pss::DensityVolume reads
  // them: the grid's placement after the eye's translation, in the grid's spacing.
  const pss::ExtinctionGrid& g = this->Volume.Grid;
  const glm::dmat4 eyeToPoints = glm::scale(glm::dmat4(1.0), 1.0 / g.Spacing) *
    glm::translate(glm::dmat4(1.0), -g.Origin) * this->Volume.WorldToGrid *
    glm::translate(glm::dmat4(1.0), eye);
  const glm::mat4 m(eyeToPoints);
  program->SetUniformi("pssDensity", this->Texture->GetTextureUnit());
  program->SetUniformMatrix4x4("pssEyeToDensity", const_cast<float*>(glm::value_ptr(m)));
  program->SetUniformf("pssOutsideDensity", float(this->Volume.Outside));
}

void DensityTexture::Finish()
{
  if (this->Texture)
  {
    this->Texture->Deactivate();
  }
}

void DensityTexture::Release()
{
  this->Texture = nullptr; // frees itself through its resource callback
  this->Uploaded = 0;
}

} // namespace gl
} // namespace pss
