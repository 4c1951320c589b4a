// What one frame's scattering stages need (pss::gl::FrameInput), computed once per frame from
// the renderer, its camera and its light. Internal to the passes; C++ only.
#ifndef pssFrameInput_h
#define pssFrameInput_h

#include "DensityVolume.h"
#include "EpipolarGeometry.h"
#include "HeightFog.h"
#include "LightShadowProjection.h"
#include "SceneLight.h"

#include <glm/glm.hpp>

#include <vector>

class vtkImageData;
class vtkLight;
class vtkMultiProcessController;
class vtkRenderState;
class vtkRenderer;

namespace pss
{
namespace gl
{
class DensityTexture;
class LightPatternTexture;
class StageHost;

struct FrameInput
{
  vtkRenderer* Renderer = nullptr;
  int Width = 0;
  int Height = 0;
  /// The frame's first scattering light (whose composite writes every pixel; the others add).
  bool FirstLight = true;
  /// The largest texture side this context makes (pss::gl::Capabilities); the passes clamp
  /// their maps to it (ClampTextureSize).
  int MaxTextureSize = 16384;
  /// The camera frustum, its far plane at MaxDistance where that is nearer.
  pss::CameraFrustum Camera;
  /// The scattering light (the one light model of every pass): its Direction is the way a
  /// directional light travels (a spot's axis), its Irradiance E = Intensity * DiffuseColor.
  pss::SceneLight Light;
  /// A positional light's shadow faces (MakePositionalShadowFaces); empty for a directional one.
  std::vector<pss::PositionalShadowFace> Faces;
  /// False for a medium that only absorbs (albedo or ScatteringScale 0): the composite
  /// attenuates, and the subclass's stages do not run.
  bool InScattering = true;
  /// sigma_t per world unit: Extinction, or OpticalDepth along the longest view ray through
  /// the visible props (MediumScale.h).
  double SigmaT = 0.0;
  /// Height fog (vtkScatteringMedium DENSITY_HEIGHT_FOG): sigma_t falls with height from
  /// SigmaT at the fog's base (Fog.Sigma0 is SigmaT), in world coordinates.
  bool HeightFog = false;
  pss::HeightFog Fog;
  /// A density volume medium (vtkScatteringMedium DENSITY_VOLUME): rho in units of SigmaT,
  /// held by the pass's DensityTexture, and that grid's version; null where the medium is
  /// not one, or its volume could not be read (then OutsideDensity everywhere: a homogeneous
  /// medium of that density, SigmaT already scaled).
  const pss::DensityVolume* Density = nullptr;
  unsigned long DensityVersion = 0;
  /// The factor on E sigma_s f F per channel that the composite applies (ScatteringScale,
  /// albedo, the light's E, and pi unless ScatteringOnly).
  glm::dvec3 RadianceScale{ 0.0 };
  /// Camera clip space to world coordinates relative to the eye (the shaders work relative
  /// to the eye, so that scenes far from the origin keep their precision).
  glm::dmat4 ClipToEye{ 1.0 };
  bool HasSceneBounds = false;
  double SceneBounds[6] = { 0, 0, 0, 0, 0, 0 };
  /// The light's standard shadow map (Sec. 3.2) and its matrix from eye-relative world.
  pss::DirectionalShadowProjection Shadow;
  glm::dmat4 LightEyeToClip{ 1.0 };
  /**
   * What the light-space stages (shadow map, rectification, prefilter) depend on: the
   * geometry's latest change, the pass's parameters, the size, the camera and the light.
   * When it equals the last frame's, their results are still right.
   */
  std::vector<double> Key;
};

/// What a frame is made from: the renderer, its light, and the pass's parameters.
struct FrameRequest
{
  const vtkRenderState* State = nullptr;
  vtkLight* Light = nullptr; ///< null: none on (and then no scattering, only attenuation)
  int Width = 0;
  int Height = 0;
  int MaxTextureSize = 16384;
  /// The medium: vtkScatteringPass's parameters of the same names, which hold the defaults
  /// (the pass sets every one).
  bool AbsoluteExtinction, ScatteringOnly;
  double OpticalDepth, Extinction, Albedo, Anisotropy, MaxDistance, ScatteringScale;
  /// Height fog: its scale height (0: a quarter of the props' extent along FogUp), base and up.
  bool HeightFog = false;
  double ScaleHeight = 0.0, FogBase = 0.0;
  glm::dvec3 FogUp{ 0.0, 1.0, 0.0 };
  /// A density volume: the image, its array (null: the active scalars), the scale and the
  /// outside density, and the pass's texture to hold it.
  bool DensityVolume = false;
  vtkImageData* DensityImage = nullptr;
  const char* DensityArray = nullptr;
  double DensityScale = 1.0, OutsideDensity = 0.0;
  DensityTexture* Density = nullptr;
  /// The light's pattern (none: nullptr), the width of a directional one, and the light's
  /// texture to hold it.
  vtkImageData* PatternImage = nullptr;
  double PatternWidth = 0.0;
  LightPatternTexture* Pattern = nullptr;
  /// The processes the bounds and time stamps are reduced over (collective).
  vtkMultiProcessController* Controller = nullptr;
  /// The pass's modification time: a parameter's change is one of the key's.
  double ParametersTime = 0.0;
  const char* PassName = "";
  bool SupportsPositionalLights = false;
  /// The first light speaks for the medium (its diagnostics).
  bool FirstLight = true;
};

/**
 * The frame's input for a request: the medium's sigma_t from the scene's bounds (reduced over
 * the ranks), the camera and light in the core's types, the light's pattern, the cache key of
 * the light-space stages, and the medium's diagnostics (the first light's). False (after a
 * warning where one is due) to render without scattering.
 */
bool MakeFrameInput(StageHost& host, const FrameRequest& request, FrameInput& frame);

} // namespace gl
} // namespace pss

#endif
