/**
 * @file Stages/DensityTexture.h
 * @brief A density volume medium on the GPU (pss::DensityVolume in the core): from the user's
 * vtkImageData to the core's grid, its R32F 3D texture, and the uniforms of pssMedium.glsl
 * under PSS_DENSITY_VOLUME. One per pass. Internal to the passes; C++ only.
 */
#ifndef pssStagesDensityTexture_h
#define pssStagesDensityTexture_h

#include "DensityVolume.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;

namespace pss
{
namespace gl
{
class StageHost;

class DensityTexture
{
public:
  /**
   * The core's density of @p values, a point array of @p image placed in the world by
   * @p propToWorld (a volume's matrix, or the identity), times @p scale, @p outside beyond its
   * bounds: cached on the image, the array, their MTimes and the rest. Null, with one warning
   * through @p host, for a grid of fewer than 2 points along an axis, a spacing that is not
   * positive or a placement that is not invertible; values that are NaN or below 0 are read
   * as 0, with one warning.
   */
  const pss::DensityVolume* Update(StageHost& host, vtkImageData* image, vtkDataArray* values,
    const glm::dmat4& propToWorld, double scale, double outside);
  /// The last Update's grid (null where it had none); a new one gets a new Version.
  const pss::DensityVolume* Current() const { return this->Valid ? &this->Volume : nullptr; }
  unsigned long Version() const { return this->Made; }

  /// Uploads the grid where it changed, binds it and sets pssMedium.glsl's uniforms for a
  /// frame whose eye is at @p eye; until Finish.
  void SetUniforms(vtkOpenGLRenderWindow* context, vtkShaderProgram* program, const glm::dvec3& eye);
  void Finish();
  void Release();
  long long Bytes() const { return this->Valid ? 4LL * (long long)this->Volume.Grid.Sigma.size() : 0LL; }

private:
  /// What the grid was read from: the image and array (not held: compared with the next
  /// only; a new object at a freed one's address has a later MTime, as vtkObject's
  /// constructor calls Modified), their MTimes, the placement, scale and outside density.
  std::vector<double> Key;
  pss::DensityVolume Volume;
  bool Valid = false;
  unsigned long Made = 0, Uploaded = 0;
  vtkSmartPointer<vtkTextureObject> Texture;
};

} // namespace gl
} // namespace pss

#endif
