// Graded volume shadows (pss::gl::TransmittanceMap): the light-space transmittance map of the
// renderer's volumes as a 3D texture. Internal to the passes; C++ only.
#ifndef pssStagesTransmittanceMap_h
#define pssStagesTransmittanceMap_h

#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include "LightTransmittanceMap.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkRenderer;
class vtkShaderProgram;
class vtkVolume;

namespace pss
{
namespace gl
{
class ComputeProgram;
struct FrameInput;
class StageHost;

/**
 * Each visible vtkVolume with image input becomes its extinction (its scalar opacity per unit
 * distance, pss::OpacityToExtinction, on its points, placed by its matrix and the image's
 * origin, direction and spacing), and all of them one pss::LightTransmittanceMap for the
 * frame's light (directional, or a spot's or point light's), uploaded as an R32F 3D texture.
 * Remade when a volume, its data or transfer function, or the light's direction or position
 * changes: not when the camera moves.
 */
class TransmittanceMap
{
public:
  /// Stage 1's part: the map of the renderer's volumes (where @p volumes) and the frame's
  /// density volume medium (FrameInput::Density); false (and nothing to bind) when neither
  /// holds light back, or the light is among them (LightAmongVolumes).
  bool Prepare(StageHost& host, const FrameInput& frame, bool volumes = true);
  /// Prepare where @p graded or the frame has a density volume (Release otherwise); true
  /// where the volumes' casters are to be left out of the light's depth maps: graded, and the
  /// map stands for them or none holds light back. For a light among the volumes their
  /// threshold casters stay.
  bool ReplacesCasters(StageHost& host, const FrameInput& frame, bool graded);
  /// The last Prepare made no map because the light is within the volumes' bounds seen from it
  /// (pss::MakePositionalTransmittanceMap): their threshold casters stand in.
  bool IsLightAmongVolumes() const { return this->LightAmongVolumes; }
  bool Active() const { return this->Texture != nullptr && !this->Map.Empty(); }
  /// The map itself where active (the tests' oracle reads it), else null.
  const pss::LightTransmittanceMap* Light() const { return this->Active() ? &this->Map : nullptr; }
  /// The lookup's defines (pssVolumeTransmittance.glsl): none where it is not active.
  std::string Defines() const
  {
    return !this->Active() ? ""
      : this->Map.Positional
      ? "#define PSS_VOLUME_TRANSMITTANCE\n#define PSS_VOLUME_TRANSMITTANCE_POSITIONAL\n"
      : "#define PSS_VOLUME_TRANSMITTANCE\n";
  }
  /// Binds the texture and sets pssVolumeTransmittance.glsl's uniforms, until Finish: a
  /// composite's, or the prefilter's (which also walks the map's columns).
  void SetUniforms(vtkShaderProgram* program, const FrameInput& frame);
  void SetUniforms(ComputeProgram& program, const FrameInput& frame);
  void Finish();
  void Release();
  long long Bytes() const { return this->Active() ? 4LL * this->Map.T.size() : 0LL; }

  /// A volume's extinction; false with @p why set for one it cannot read (no image input,
  /// cell scalars, no opacity transfer function); true with @p why set where it read part of
  /// it as empty (scalars that are not finite, opacities below 0 or NaN).
  static bool Extinction(vtkVolume* volume, pss::PlacedExtinction& out, std::string& why);
  /// @p image's points as @p grid's (its dimensions, spacing and origin; not its values) and
  /// world coordinates to the grid's, through @p propToWorld (a prop's matrix) and the image's
  /// origin and direction.
  static glm::dmat4 PlaceImage(vtkImageData* image, const glm::dmat4& propToWorld, pss::ExtinctionGrid& grid);

private:
  struct Uniforms
  {
    int Unit = -1;
    glm::mat4 EyeToTexture{ 1.0f }, TextureToEye{ 1.0f };
    glm::vec3 Light{ 0.0f }, Distance{ 0.0f };
  };
  Uniforms Bind(const FrameInput& frame);

  vtkSmartPointer<vtkTextureObject> Texture;
  pss::LightTransmittanceMap Map;
  std::vector<double> Key; ///< the volumes' times and the light's direction it was made for
  bool LightAmongVolumes = false;
};

} // namespace gl
} // namespace pss

#endif
