// A light's shadow maps (pss::gl::ShadowMaps), stage 1a of every method, and the uniforms of
// the light model that read them. Internal to the passes; C++ only.
#ifndef pssStagesShadowMaps_h
#define pssStagesShadowMaps_h

#include "Stages/vtkLightDepthMap.h"
#include "vtkSmartPointer.h"

#include <vector>

class vtkMultiProcessController;
class vtkScatteringVolumeShadow;
class vtkShaderProgram;
class vtkWindow;

namespace pss
{
namespace gl
{
struct FrameInput;

/**
 * The uniforms of pssSceneLight.glsl and pssShadowFaces.glsl for a positional light, in the
 * shaders' eye-relative coordinates: the one place they are made, for every program that
 * reads the light model or its cube faces.
 */
struct PositionalLightUniforms
{
  float Position[3] = { 0, 0, 0 };
  float SpotAxis[3] = { 0, 0, -1 };
  float SpotCos = -2.0f; ///< -2: a point light (no cone)
  float SpotExponent = 1.0f;
  float Attenuation[3] = { 1, 0, 0 };
  float FaceEyeToClip[6 * 16] = {};
  int FaceSlot[6] = { -1, -1, -1, -1, -1, -1 }; ///< frame.Faces index of each cube face, or -1
};
PositionalLightUniforms MakePositionalLightUniforms(const FrameInput& frame);
/// Sets them on a composite program (the face samplers are ShadowMaps::BindFaces').
void SetPositionalLightUniforms(vtkShaderProgram* program, const PositionalLightUniforms& u);

/**
 * One light's depth maps: a directional light's (the standard map, or the rectified map
 * rendered directly) or a positional light's cube faces. Every map is drawn alike, with the
 * pass's controller and volume casters (Configure).
 */
class ShadowMaps
{
public:
  void Configure(vtkMultiProcessController* controller, vtkScatteringVolumeShadow* volumes,
    double volumeThreshold);
  /// The directional light's map.
  vtkLightDepthMap* Directional();
  /// Renders a positional light's cube faces (frame.Faces, in order), @p size texels square;
  /// false if it has none.
  bool RenderFaces(const FrameInput& frame, int size);
  int FaceCount() const { return static_cast<int>(this->Faces.size()); }
  /// Activates the directional map's depth texture and returns its unit.
  int BindDirectional();
  /// Activates each face's depth texture and returns their units (for pssFaceDepth0, ...).
  std::vector<int> BindFaces();
  /// Deactivates what the Bind calls activated.
  void Unbind();

  /// Until the next Configure the maps draw no volume casters (graded volume shadows take
  /// the volumes' transmittance instead).
  void SkipVolumeCasters() { this->VolumeThreshold = 0.0; }

  void Release(vtkWindow* w);
  long long Bytes() const;

private:
  void ConfigureMap(vtkLightDepthMap* map) const;

  vtkSmartPointer<vtkLightDepthMap> DepthMap = vtkSmartPointer<vtkLightDepthMap>::New();
  std::vector<vtkSmartPointer<vtkLightDepthMap>> Faces;
  vtkMultiProcessController* Controller = nullptr;
  vtkScatteringVolumeShadow* Volumes = nullptr;
  double VolumeThreshold = 0.5;
  bool DirectionalBound = false;
  int FacesBound = 0;
};

} // namespace gl
} // namespace pss

#endif
