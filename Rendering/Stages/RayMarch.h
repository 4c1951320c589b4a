// The ray march (pss::gl::RayMarch): the reference method, and the stand-in of the others for
// a light they cannot scatter. Internal to the passes; C++ only.
#ifndef pssStagesRayMarch_h
#define pssStagesRayMarch_h

#include "Stages/TransmittanceMap.h"

#include <string>
#include <vector>

class vtkShaderProgram;

namespace pss
{
namespace gl
{
struct FrameInput;
class ShadowMaps;
class StageHost;

/**
 * Its stage 1 renders the light's standard shadow map or cube faces (into the light's
 * ShadowMaps), and for graded volume shadows the volumes' transmittance map towards the light
 * instead of their casters; its composite marches them (pssShadowMarch.glsl,
 * pssCompositeRayMarched.glsl).
 */
class RayMarch
{
public:
  struct Settings
  {
    int Steps = 256;
    bool Shadows = true;
    int ShadowMapSize[2] = { 0, 0 }; ///< 0: pss::StandardShadowMapSize
    /// Volumes attenuate the light by their transmittance (a directional light's; a positional
    /// light's cast their threshold's casters, with a warning).
    bool GradedVolumes = false;
  };

  explicit RayMarch(ShadowMaps& maps)
    : Maps(maps)
  {
  }
  /// Stage 1, unless the maps are those of the frame's key already.
  void Prepare(StageHost& host, const FrameInput& frame, const Settings& settings);
  /// The composite's part (pssInScattered); with the volumes' transmittance where the last
  /// Prepare made their map.
  static std::string Source() { return "#include \"pssCompositeRayMarched.glsl\"\n"; }
  std::string GradedSource() const
  {
    return this->Volumes.Defines() + Source();
  }
  /// Sets its uniforms on @p program and binds the maps, until Finish.
  void SetUniforms(vtkShaderProgram* program, const FrameInput& frame, const Settings& settings);
  void Finish();
  /// The next Prepare renders the maps again (a plan times that second render).
  void Invalidate() { this->Key.clear(); }
  /// Forgets the maps' key (they are released with the light's ShadowMaps).
  void Release()
  {
    this->Key.clear();
    this->Volumes.Release();
  }
  long long Bytes() const { return this->Volumes.Bytes(); }

private:
  ShadowMaps& Maps;
  TransmittanceMap Volumes;
  std::vector<double> Key; ///< the frame key the maps were rendered for
};

} // namespace gl
} // namespace pss

#endif
