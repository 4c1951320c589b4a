// What one frame's scattering stages need (vtkScatteringPass::FrameInput), computed once per
// frame from the renderer, its camera and its light. Internal to the passes; C++ only.
#ifndef vtkScatteringFrameInput_h
#define vtkScatteringFrameInput_h

#include "vtkScatteringPass.h"

#include "EpipolarGeometry.h"
#include "LightShadowProjection.h"
#include "SceneLight.h"

#include <glm/glm.hpp>

#include <vector>

class vtkRenderer;

/**
 * The uniforms of pssSceneLight.glsl and pssShadowFaces.glsl for a positional light, in the
 * shaders' eye-relative coordinates: the one place they are made, for every program that
 * reads the light model or its cube faces.
 */
struct vtkScatteringPass::PositionalLightUniforms
{
  float Position[3] = { 0, 0, 0 };
  float SpotAxis[3] = { 0, 0, -1 };
  float SpotCos = -2.0f; ///< -2: a point light (no cone)
  float SpotExponent = 1.0f;
  float Attenuation[3] = { 1, 0, 0 };
  float FaceEyeToClip[6 * 16] = {};
  int FaceSlot[6] = { -1, -1, -1, -1, -1, -1 }; ///< frame.Faces index of each cube face, or -1
};

struct vtkScatteringPass::FrameInput
{
  vtkRenderer* Renderer = nullptr;
  int Width = 0;
  int Height = 0;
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

#endif
