#include "vtkScatteringPass.h"

#include "vtkScatteringFrameInput.h"
#include "vtkLightDepthMap.h"
#include "vtkScatteringLightState.h"
#include "vtkScatteringVolumeShadow.h"
#include "vtkScatteringColorRangePass.h"
#include "vtkScatteringDelegateTarget.h"
#include "vtkScatteringGL.h"
#include "vtkScatteringGeometry.h"
#include "vtkScatteringLightPattern.h"
#include "vtkScatteringUpsampling.h"
#include "vtkScatteringParallel.h"

#include "DepthAwareUpsampling.h"
#include "MediumScale.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOutputWindow.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "pssCompositeCommon.h"
#include "pssLightPattern.h"
#include "pssScatteringCommon.h"
#include "pssSceneLight.h"
#include "pssFindSilhouettes.h"
#include "pssShadowFaces.h"
#include "pssViewRay.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <chrono>

namespace
{
double NowMilliseconds()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

bool IsFinite(const glm::dmat4& m)
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      if (!std::isfinite(m[c][r]))
      {
        return false;
      }
    }
  }
  return true;
}

/// The factor on E sigma_s f F per channel: ScatteringScale, albedo, E, and pi unless
/// ScatteringOnly (vtkScatteringPass::GetSurfaceShadingFactor).
glm::dvec3 InScatteringScale(vtkScatteringPass* pass, const glm::dvec3& irradiance)
{
  const double shading = pass->GetScatteringOnly() ? 1.0 : vtkScatteringPass::GetSurfaceShadingFactor();
  return shading * pass->GetScatteringScale() * pass->GetAlbedo() * irradiance;
}
}

template <typename T>
void vtkScatteringPass::SetParameter(const char* name, T value, T min, T max, T& member)
{
  // vtkSetClampMacro lets a NaN through (every comparison with it is false) and clamps
  // silently: here a bad value gets one clear message, and never reaches a frame.
  if (value != value)
  {
    vtkErrorMacro(<< name << " cannot be NaN: kept " << member);
    return;
  }
  if (value < min || value > max)
  {
    const T clamped = value < min ? min : max;
    vtkWarningMacro(<< name << " " << value << " is outside [" << min << ", " << max
                    << "]: clamped to " << clamped);
    value = clamped;
  }
  if (member != value)
  {
    member = value;
    this->Modified();
  }
}
template void vtkScatteringPass::SetParameter<int>(
  const char*, int, int, int, int&);
template void vtkScatteringPass::SetParameter<double>(
  const char*, double, double, double, double&);

void vtkScatteringPass::SetExtinctionMode(int mode)
{
  this->SetParameter("ExtinctionMode", mode, int(EXTINCTION_RELATIVE), int(EXTINCTION_ABSOLUTE),
    this->ExtinctionMode);
}
void vtkScatteringPass::SetOpticalDepth(double depth)
{
  this->SetParameter("OpticalDepth", depth, 0.0, 1e4, this->OpticalDepth);
}
void vtkScatteringPass::SetExtinction(double sigmaT)
{
  this->SetParameter("Extinction", sigmaT, 0.0, 1e6, this->Extinction);
}
void vtkScatteringPass::SetAlbedo(double albedo)
{
  this->SetParameter("Albedo", albedo, 0.0, 1.0, this->Albedo);
}
void vtkScatteringPass::SetAnisotropy(double g)
{
  this->SetParameter("Anisotropy", g, -0.99, 0.99, this->Anisotropy);
}
void vtkScatteringPass::SetImageSampleDistance(int distance)
{
  this->SetParameter("ImageSampleDistance", distance, 1, 8, this->ImageSampleDistance);
}
void vtkScatteringPass::SetMaxDistance(double distance)
{
  this->SetParameter("MaxDistance", distance, 0.0, 1e30, this->MaxDistance);
}
void vtkScatteringPass::SetScatteringScale(double scale)
{
  this->SetParameter("ScatteringScale", scale, 0.0, 1e6, this->ScatteringScale);
}

vtkInformationKeyMacro(vtkScatteringPass, LIGHT_TEXTURE, ObjectBase);

vtkCxxSetObjectMacro(vtkScatteringPass, LightTexture, vtkImageData);
vtkCxxSetObjectMacro(vtkScatteringPass, Controller, vtkMultiProcessController);

void vtkScatteringPass::SetLightTextureWidth(double width)
{
  this->SetParameter("LightTextureWidth", width, 0.0, 1e30, this->LightTextureWidth);
}

void vtkScatteringPass::SetVolumeShadowThreshold(double threshold)
{
  this->SetParameter("VolumeShadowThreshold", threshold, 0.0, 1.0, this->VolumeShadowThreshold);
}

vtkScatteringPass::vtkScatteringPass()
  // Half float colour: a tone-mapping pass after this one gets the scene's full range.
  : Scene(new pss::gl::DelegateTarget(GL_RGBA16F))
  , VolumeShadow(vtkSmartPointer<vtkScatteringVolumeShadow>::New())
  , Upsampling(new pss::gl::Upsampling)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkScatteringPass::~vtkScatteringPass()
{
  this->SetLightTexture(nullptr);
  this->SetController(nullptr);
}

void vtkScatteringPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->Stages.clear();
  if (!this->DelegatePass)
  {
    vtkWarningMacro("no delegate pass: nothing to render");
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (this->Context && this->Context != window)
  {
    // Resources live in one context; a pass moved to another window starts afresh.
    this->ReleaseGraphicsResources(this->Context);
  }
  this->Context = window;
  if (this->GetMTime() != this->WarnedAtMTime)
  {
    // A parameter changed: the user is acting, and a condition that holds again deserves
    // its warning again.
    this->Warned.clear();
    this->WarnedAtMTime = this->GetMTime();
  }
  const pss::gl::Capabilities gl = pss::gl::QueryCapabilities();
  const int* actual = window->GetActualSize();
  if (actual[0] > gl.MaxTextureSize || actual[1] > gl.MaxTextureSize)
  {
    // The scene's colour and depth cannot be textures this large: the frame is the
    // delegate's own, without scattering.
    this->WarnOnce("the window (" + std::to_string(actual[0]) + "x" + std::to_string(actual[1]) +
        ") is larger than the largest texture this OpenGL makes (" +
        std::to_string(gl.MaxTextureSize) + "): rendering the scene without scattering",
      "window size");
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    this->LastFrameScattered = false;
    this->EffectiveExtinction = 0.0;
    return;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);

  this->BeginStage("scene");
  this->NumberOfRenderedProps += this->Scene->Render(s, this->DelegatePass);
  vtkInformation* info = renderer->GetInformation();
  if (info->Has(vtkScatteringColorRangePass::COLOR_SCALE()))
  {
    // Under IceT the ranks' colours were divided by this to pass its 8 bits: restore them.
    this->Scene->MultiplyColor(float(info->Get(vtkScatteringColorRangePass::COLOR_SCALE())));
    info->Remove(vtkScatteringColorRangePass::COLOR_SCALE());
  }
  if (auto* depth = vtkTextureObject::SafeDownCast(info->Get(vtkScatteringColorRangePass::SCENE_DEPTH())))
  {
    // A blended composite carries no depth: the ranks' nearest surfaces, reduced.
    this->Scene->CopyDepthFrom(depth);
    info->Remove(vtkScatteringColorRangePass::SCENE_DEPTH());
  }
  this->EndStage();
  const int* viewport = this->Scene->GetLastViewport();
  const int x = viewport[0], y = viewport[1], width = viewport[2], height = viewport[3];

  // The first light's frame decides whether the frame scatters; the others add theirs.
  const std::vector<vtkLight*> lights = vtkScatteringGeometry::FindScatteringLights(renderer);
  this->CurrentLight = 0;
  FrameInput frame;
  frame.MaxTextureSize = gl.MaxTextureSize;
  const bool scatter =
    this->MakeFrameInput(s, lights.empty() ? nullptr : lights[0], width, height, frame) &&
    (!frame.InScattering || this->PrepareScattering(s, frame));
  state->vtkglViewport(x, y, width, height);
  state->vtkglScissor(x, y, width, height);
  this->BeginStage("composite");
  if (scatter)
  {
    this->Composite(frame);
  }
  else
  {
    // No scattering this frame: the scene as it is (or, scattering only, black).
    this->Scene->CopyToFramebuffer(this->ScatteringOnly);
  }
  this->EndStage();
  this->LastFrameScattered = scatter;
  this->LastFrameLightCount = scatter && frame.InScattering ? 1 : 0;
  if (scatter && frame.InScattering)
  {
    this->ScatterFurtherLights(s, lights, gl.MaxTextureSize);
  }

  for (Stage& stage : this->Stages)
  {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(stage.Query, GL_QUERY_RESULT, &ns);
    stage.QueryMilliseconds = 1e-6 * double(ns);
  }
  vtkOpenGLCheckErrorMacro("failed after Render");
}

bool vtkScatteringPass::MakeFrameInput(
  const vtkRenderState* s, vtkLight* light, int width, int height, FrameInput& frame)
{
  const bool vacuum = this->ExtinctionMode == EXTINCTION_ABSOLUTE ? this->Extinction <= 0.0
                                                                   : this->OpticalDepth <= 0.0;
  const bool first = this->CurrentLight == 0;
  if (first)
  {
    this->EffectiveExtinction = 0.0;
  }
  if (vacuum)
  {
    return false; // no medium: copying the scene is the whole frame
  }
  // A medium that scatters nothing (albedo 0, a pure absorber, or ScatteringScale 0) still
  // attenuates: the composite runs without the subclass's stages.
  frame.InScattering = this->Albedo > 0.0 && this->ScatteringScale > 0.0;
  vtkRenderer* renderer = s->GetRenderer();
  if (!frame.InScattering)
  {
    light = nullptr;
  }
  if (!light && frame.InScattering)
  {
    this->WarnOnce(vtkScatteringGeometry::DescribeMissingLight(renderer) +
        "; rendering without scattering", "no light");
    return false;
  }
  if (light && light->GetPositional() && !this->SupportsPositionalLights())
  {
    this->WarnOnce(std::string(this->GetClassName()) +
      " does not scatter positional (point and spot) lights: rendering without scattering");
    return false;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  double direction[3] = { 0.0, 0.0, -1.0 }; // for an absorbing medium, any
  if (light && !vtkScatteringGeometry::GetLightTravelDirection(light, direction))
  {
    this->WarnOnce("the light's position and focal point coincide: it has no direction");
    return false;
  }
  frame.Renderer = renderer;
  frame.Width = width;
  frame.Height = height;
  const double aspect = renderer->GetTiledAspectRatio();
  frame.Camera = vtkScatteringGeometry::GetCameraFrustum(camera, aspect);
  if (this->MaxDistance > 0.0)
  {
    frame.Camera.Far =
      std::max(std::min(frame.Camera.Far, this->MaxDistance), 1.001 * frame.Camera.Near);
  }
  if (light)
  {
    frame.Light = vtkScatteringGeometry::GetSceneLight(light);
  }

  const glm::dmat4 worldToClip = ToGlm(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  frame.ClipToEye = glm::translate(glm::dmat4(1.0), -frame.Camera.Eye) * glm::inverse(worldToClip);

  renderer->ComputeVisiblePropBounds(frame.SceneBounds);
  frame.HasSceneBounds = vtkMath::AreBoundsInitialized(frame.SceneBounds);
  if (frame.HasSceneBounds &&
    !std::all_of(frame.SceneBounds, frame.SceneBounds + 6, [](double b) { return std::isfinite(b); }))
  {
    // A prop with NaN or infinite points: its bounds would make the medium and the light's
    // frustum NaN. The camera's clipping range stands in for them.
    this->WarnOnce("the visible props' bounds are not finite (a prop has NaN or infinite "
                   "coordinates): the medium and the light's frustum follow the clipping range",
      "bounds");
    frame.HasSceneBounds = false;
  }
  // Under MPI: every rank's pieces (collective, vtkScatteringParallel.h).
  pss::parallel::ReduceBounds(this->Controller, frame.SceneBounds, frame.HasSceneBounds);
  frame.SigmaT = this->ExtinctionMode == EXTINCTION_ABSOLUTE
    ? this->Extinction
    : pss::ExtinctionFromOpticalDepth(this->OpticalDepth,
        frame.HasSceneBounds ? pss::DistanceToFarthestCorner(frame.Camera.Eye, frame.SceneBounds) : 0.0,
        frame.Camera.Far - frame.Camera.Near);
  if (!(frame.SigmaT > 0.0 && std::isfinite(frame.SigmaT)))
  {
    return false; // a scene without extent and a degenerate camera: vacuum
  }
  const double* bounds = frame.HasSceneBounds ? frame.SceneBounds : nullptr;
  if (frame.Light.IsPositional())
  {
    frame.Faces = pss::MakePositionalShadowFaces(frame.Light, frame.Camera, bounds);
  }
  else
  {
    frame.Shadow = pss::MakeDirectionalShadowProjection(frame.Camera, frame.Light.Direction, bounds);
    frame.LightEyeToClip =
      frame.Shadow.WorldToClip * glm::translate(glm::dmat4(1.0), frame.Camera.Eye);
  }
  const bool facesFinite = std::all_of(frame.Faces.begin(), frame.Faces.end(),
    [](const pss::PositionalShadowFace& f) { return IsFinite(f.WorldToClip); });
  if (!IsFinite(frame.ClipToEye) || !IsFinite(frame.LightEyeToClip) || !facesFinite)
  {
    this->WarnOnce("the camera or light matrices are not finite (degenerate camera or scene "
                   "bounds): rendering without scattering");
    return false;
  }

  vtkMTimeType geometryTime = renderer->GetViewProps()->GetMTime();
  vtkCollectionSimpleIterator it;
  renderer->GetViewProps()->InitTraversal(it);
  while (vtkProp* p = renderer->GetViewProps()->GetNextProp(it))
  {
    geometryTime = std::max(geometryTime, p->GetRedrawMTime());
  }
  // Under MPI the ranks' time stamps differ: their sum changes when any rank's geometry does,
  // and is the same on every rank, which must all decide alike whether to re-render the maps.
  const double geometryChange = pss::parallel::Sum(this->Controller, double(geometryTime));
  if (light)
  {
    this->AttachLightPattern(light, frame);
  }
  const pss::CameraFrustum& c = frame.Camera;
  frame.Key = { geometryChange, double(this->GetMTime()), double(width), double(height),
    c.ViewAngle, c.Aspect, c.Near, c.Far, c.WindowCenter.x, c.WindowCenter.y, double(c.Parallel),
    c.ParallelScale, frame.SigmaT };
  const pss::SceneLight& l = frame.Light;
  for (const glm::dvec3& v : { c.Eye, c.Forward, c.Up, l.Direction, l.Position, l.Attenuation })
  {
    frame.Key.insert(frame.Key.end(), { v.x, v.y, v.z });
  }
  frame.Key.insert(frame.Key.end(), { double(l.Type), l.ConeAngle, l.Exponent });
  if (l.HasPattern())
  {
    // The pattern's identity (its storage, remade when its image changes) and its placement.
    frame.Key.insert(frame.Key.end(), { double(reinterpret_cast<std::uintptr_t>(l.Pattern.get())),
      l.PatternWidth, l.PatternCenter.x, l.PatternCenter.y, l.PatternCenter.z });
  }
  if (first)
  {
    // The first light speaks for the medium: a further light would repeat its warnings.
    this->EffectiveExtinction = frame.SigmaT;
    this->DiagnoseMedium(frame);
  }
  return true;
}

vtkImageData* vtkScatteringPass::LightTextureOf(vtkLight* light) const
{
  vtkInformation* info = light->GetInformation();
  return info && info->Has(LIGHT_TEXTURE()) ? vtkImageData::SafeDownCast(info->Get(LIGHT_TEXTURE()))
    : this->CurrentLight == 0               ? this->LightTexture
                                            : nullptr;
}

void vtkScatteringPass::AttachLightPattern(vtkLight* light, FrameInput& frame)
{
  vtkImageData* image = this->LightTextureOf(light);
  if (!image)
  {
    return;
  }
  if (frame.Light.Type == pss::LightType::Point)
  {
    this->WarnOnce("a point light (cone angle above 90) cannot project a light texture: it "
                   "scatters without one (make it a spot, or use a directional light)",
      "point pattern");
    return;
  }
  std::string error, warning;
  frame.Light.Pattern = this->Current().Pattern.FromImage(image, error, warning);
  if (!frame.Light.Pattern)
  {
    // An error, said once until a parameter changes (as WarnOnce says its warnings).
    if (this->Warned.insert("pattern error " + error).second)
    {
      vtkErrorMacro(<< error << ": the light scatters without it");
    }
    return;
  }
  if (!warning.empty())
  {
    this->WarnOnce(warning);
  }
  if (frame.Light.Type == pss::LightType::Directional)
  {
    pss::PlaceDirectionalPattern(frame.Light, frame.Camera,
      frame.HasSceneBounds ? frame.SceneBounds : nullptr, this->LightTextureWidth);
  }
}

double vtkScatteringPass::GetSurfaceShadingFactor()
{
  return vtkMath::Pi();
}

void vtkScatteringPass::DiagnoseMedium(const FrameInput& frame)
{
  // Say once why an image looks as it does. Bounds from the box and the camera only
  // (MediumScale.h): they are sure when they speak, and cost no read-back.
  const char* remedy = this->ExtinctionMode == EXTINCTION_ABSOLUTE
    ? "Extinction (per world unit; or use the relative mode, OpticalDepth)"
    : "OpticalDepth";
  const double nearest =
    frame.HasSceneBounds ? pss::NearestRayDistance(frame.Camera, frame.SceneBounds) : 0.0;
  if (pss::IsMediumOpaque(frame.SigmaT, nearest))
  {
    this->WarnOnce(std::string("the medium is effectively opaque: the transmittance to every "
                               "visible prop is under 1e-3 (sigma_t ") +
        std::to_string(frame.SigmaT) + " per world unit, the nearest prop " +
        std::to_string(nearest) + " units away); lower " + remedy,
      "opaque");
    return;
  }
  if (!frame.InScattering || frame.Light.IsPositional())
  {
    // An absorbing medium: invisible in-scattering is what was asked for. A positional light:
    // its falloff can make it brighter or dimmer than the bound says, which is then not sure.
    return;
  }
  // The frame's far plane is already at MaxDistance where that is nearer.
  const double longest = frame.Camera.LongestRay();
  const glm::dvec3 scale = InScatteringScale(this, frame.Light.Irradiance);
  const double brightest = pss::MaxInScatteredRadiance(
    std::max({ scale.x, scale.y, scale.z }), frame.SigmaT, this->Anisotropy, longest);
  if (brightest < pss::InvisibleRadiance)
  {
    this->WarnOnce(std::string("the in-scattered light is under 1/255 everywhere (at most ") +
        std::to_string(brightest) + "): raise " + remedy + " or ScatteringScale",
      "invisible");
  }
}

namespace
{
// The uniforms of pssViewRay.glsl, on a composite program (current) or on the compute pass
// that lists the silhouettes: one function for both kinds of program.
struct ViewRayUniforms
{
  ViewRayUniforms(const glm::dmat4& clipToEye, double sigmaT, double maxDistance, bool parallel,
    const glm::dvec3& forward, const int* viewport, int sampleDistance, const int* lowSize,
    int depthUnit, int lowUnit)
    : ClipToEye(clipToEye)
    , SigmaT(float(sigmaT))
    , MaxDistance(float(maxDistance))
    , Parallel(parallel ? 1 : 0)
    , ViewDirection{ float(forward.x), float(forward.y), float(forward.z) }
    , Viewport(viewport)
    , SampleDistance(sampleDistance)
    , LowSize(lowSize)
    , DepthUnit(depthUnit)
    , LowUnit(lowUnit)
  {
  }
  glm::mat4 ClipToEye;
  float SigmaT;
  float MaxDistance; ///< 0: the far plane
  int Parallel;
  float ViewDirection[3];
  const int* Viewport; ///< x, y, width, height
  int SampleDistance;
  const int* LowSize;
  int DepthUnit; ///< the scene depth's texture unit
  int LowUnit;   ///< the low-resolution texture's (any sampler2D unit where it is unused)

  template <typename SetInt, typename SetIVec2, typename SetFloat, typename SetVec3, typename SetMat4>
  void Set(SetInt setInt, SetIVec2 setIVec2, SetFloat setFloat, SetVec3 setVec3, SetMat4 setMat4) const
  {
    setInt("pssSceneDepth", this->DepthUnit);
    setMat4("pssClipToEye", glm::value_ptr(this->ClipToEye));
    setFloat("pssSigmaT", this->SigmaT);
    setFloat("pssMaxDistance", this->MaxDistance);
    setInt("pssParallel", this->Parallel);
    setVec3("pssViewDirection", this->ViewDirection);
    setIVec2("pssViewportOrigin", this->Viewport);
    setIVec2("pssViewportSize", this->Viewport + 2);
    setInt("pssSampleDistance", this->SampleDistance);
    setInt("pssLowResolution", this->LowUnit);
    setIVec2("pssLowResolutionSize", this->LowSize);
    setFloat("pssUpsamplingTolerance", float(pss::UpsamplingOpticalDepthTolerance));
  }
  void Set(vtkShaderProgram* p) const
  {
    this->Set([p](const char* n, int v) { p->SetUniformi(n, v); },
      [p](const char* n, const int* v) { p->SetUniform2i(n, v); },
      [p](const char* n, float v) { p->SetUniformf(n, v); },
      [p](const char* n, const float* v) { p->SetUniform3f(n, v); },
      [p](const char* n, const float* v) { p->SetUniformMatrix4x4(n, const_cast<float*>(v)); });
  }
  void Set(pss::gl::ComputeProgram& p) const
  {
    this->Set([&p](const char* n, int v) { p.SetInt(n, v); },
      [&p](const char* n, const int* v) { p.SetIVec2(n, v); },
      [&p](const char* n, float v) { p.SetFloat(n, v); },
      [&p](const char* n, const float* v) { p.SetVec3(n, v); },
      [&p](const char* n, const float* v) { p.SetMat4(n, v); });
  }
};
}

vtkOpenGLQuadHelper* vtkScatteringPass::ReadyComposite(CompositeKind kind, const FrameInput& frame)
{
  static const char* const main[COMPOSITE_KINDS] = { "  pssComposite(texCoord);\n",
    "  pssEvaluateLowResolution(texCoord);\n", "  pssCompositeUpsampled(texCoord);\n" };
  // A medium that only absorbs needs no fraction, and the blend of the low-resolution
  // texture none either: none of the subclass's textures (whose samplers would otherwise
  // share unit 0 with the scene's, an error at draw time).
  const bool fraction = frame.InScattering && kind != COMPOSITE_UPSAMPLED;
  const std::string defines = pss::gl::LightPatternTexture::Define(frame.Light) +
    (fraction ? this->GetCompositeDefines() : std::string());
  const std::string fractionSource = fraction ? this->GetScatteredFractionSource()
    : "vec3 pssInScattered(vec3 origin, vec3 omega, float s) { return vec3(0.0); }\n";
  // Rebuilt only when the subclass's part (its defines, M, the method) or the light pattern's
  // define changes; the common parts are fixed.
  LightState::CompositeProgram& composite = this->Current().Programs[kind];
  if (composite.Quad && defines + fractionSource != composite.Source)
  {
    delete composite.Quad;
    composite.Quad = nullptr;
  }
  if (!composite.Quad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl",
      defines + pssScatteringCommon + pssLightPattern + pssViewRay + pssCompositeCommon +
        pssSceneLight + pssShadowFaces + fractionSource);
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", main[kind]);
    composite.Source = defines + fractionSource;
    composite.FragmentCode = fs;
    composite.Quad = new vtkOpenGLQuadHelper(this->Context,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    this->Context->GetShaderCache()->ReadyShaderProgram(composite.Quad->Program);
  }
  if (!composite.Quad->Program || !composite.Quad->Program->GetCompiled())
  {
    vtkErrorMacro("could not build the composite shader program");
    return nullptr;
  }
  return composite.Quad;
}

void vtkScatteringPass::SetCompositeUniforms(vtkShaderProgram* program, const FrameInput& frame,
  const int viewport[4], const int lowSize[2])
{
  const int depthUnit = this->Scene->Depth()->GetTextureUnit();
  vtkTextureObject* low = this->Upsampling->LowResolution();
  ViewRayUniforms(frame.ClipToEye, frame.SigmaT, this->MaxDistance, frame.Camera.Parallel,
    frame.Camera.Forward, viewport, this->ImageSampleDistance, lowSize, depthUnit,
    low && low->GetTextureUnit() >= 0 ? low->GetTextureUnit() : depthUnit)
    .Set(program);

  program->SetUniformi("pssSceneColor", this->Scene->Color()->GetTextureUnit());
  program->SetUniformi("pssScatteringOnly", this->ScatteringOnly ? 1 : 0);
  program->SetUniformi("pssAdditive", this->CurrentLight > 0 ? 1 : 0);
  const float light[3] = { float(frame.Light.Direction.x), float(frame.Light.Direction.y),
    float(frame.Light.Direction.z) };
  program->SetUniform3f("pssLight", light);
  glm::dvec3 scale = InScatteringScale(this, frame.Light.Irradiance);
  if (frame.InScattering && frame.Light.HasPattern())
  {
    scale *= pss::gl::LightPatternTexture::TextureScale(*frame.Light.Pattern);
  }
  const float radiance[3] = { float(scale.x), float(scale.y), float(scale.z) };
  program->SetUniform3f("pssRadianceScale", radiance);
  program->SetUniformf("pssAnisotropy", float(this->Anisotropy));
}

void vtkScatteringPass::DrawWithScatteredFraction(
  vtkShaderProgram* program, const FrameInput& frame, const std::function<void()>& draw)
{
  const bool patterned = frame.InScattering && frame.Light.HasPattern();
  if (patterned)
  {
    const int unit = this->Current().Pattern.Activate(this->Context, frame.Light);
    pss::gl::LightPatternTexture::Set(
      program, pss::gl::LightPatternTexture::MakeUniforms(frame.Light, frame.Camera.Eye), unit);
  }
  if (frame.InScattering)
  {
    this->SetScatteredFractionUniforms(program, frame);
  }
  draw();
  if (frame.InScattering)
  {
    this->FinishComposite();
  }
  if (patterned)
  {
    this->Current().Pattern.Deactivate();
  }
}

bool vtkScatteringPass::PrepareUpsampling(const FrameInput& frame, const int viewport[4],
  const int lowSize[2], vtkOpenGLQuadHelper* lowResolution)
{
  // 1. The in-scattering of one ray per block (DepthAwareUpsampling.h SamplePixel).
  this->Upsampling->RenderLowResolution(this->Context, lowSize[0], lowSize[1], [&] {
    vtkShaderProgram* program = lowResolution->Program;
    this->Context->GetShaderCache()->ReadyShaderProgram(program);
    this->SetCompositeUniforms(program, frame, viewport, lowSize);
    this->DrawWithScatteredFraction(program, frame, [lowResolution] { lowResolution->Render(); });
  });
  // 2. The pixels none of whose taps is near their ray.
  vtkTextureObject* low = this->Upsampling->LowResolution();
  low->Activate();
  std::string error;
  const bool listed = this->Upsampling->FindSilhouettes(this->Context,
    std::string("#version 430\n") + pssViewRay + pssFindSilhouettes, viewport[2], viewport[3],
    [&](pss::gl::ComputeProgram& program) {
      ViewRayUniforms(frame.ClipToEye, frame.SigmaT, this->MaxDistance, frame.Camera.Parallel,
        frame.Camera.Forward, viewport, this->ImageSampleDistance, lowSize,
        this->Scene->Depth()->GetTextureUnit(), low->GetTextureUnit())
        .Set(program);
    },
    error);
  low->Deactivate();
  if (!listed)
  {
    vtkErrorMacro("could not build the silhouettes' compute program: " << error);
  }
  return listed;
}

void vtkScatteringPass::Composite(const FrameInput& frame)
{
  vtkOpenGLState* state = this->Context->GetState();
  vtkTextureObject* color = this->Scene->Color();
  vtkTextureObject* depth = this->Scene->Depth();
  int viewport[4];
  state->vtkglGetIntegerv(GL_VIEWPORT, viewport); // vtkOpenGLState's cache: no GL round trip
  // Fewer rays (ImageSampleDistance) only where there is in-scattering to evaluate; the list
  // of silhouettes needs compute shaders.
  int f = frame.InScattering ? this->ImageSampleDistance : 1;
  if (f > 1 && !pss::gl::QueryCapabilities().HasComputeShaders())
  {
    this->WarnOnce("ImageSampleDistance " + std::to_string(f) + " needs OpenGL 4.3 (compute "
      "shaders): every pixel evaluates its own ray", "sample distance");
    f = 1;
  }
  this->LastFrameUpsampled = false;
  vtkOpenGLQuadHelper* full = this->ReadyComposite(COMPOSITE_FULL, frame);
  vtkOpenGLQuadHelper* lowResolution = f > 1 ? this->ReadyComposite(COMPOSITE_LOW_RESOLUTION, frame) : nullptr;
  vtkOpenGLQuadHelper* upsampled = f > 1 ? this->ReadyComposite(COMPOSITE_UPSAMPLED, frame) : nullptr;
  vtkShaderProgram* points = f > 1 && full
    ? this->Context->GetShaderCache()->ReadyShaderProgram(pss::gl::Upsampling::PointsVertexShader(),
        this->Current().Programs[COMPOSITE_FULL].FragmentCode.c_str(), "")
    : nullptr;
  if (!full)
  {
    return;
  }
  if (f > 1 && (!lowResolution || !upsampled || !points || !points->GetCompiled()))
  {
    vtkErrorMacro("could not build the upsampling's shader programs: every pixel evaluates its own ray");
    f = 1;
  }
  color->Activate();
  depth->Activate();
  const int lowSize[2] = { pss::LowResolutionSize(viewport[2], f), pss::LowResolutionSize(viewport[3], f) };
  const bool upsampling = f > 1 && this->PrepareUpsampling(frame, viewport, lowSize, lowResolution);

  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  if (this->CurrentLight > 0)
  {
    // A further light: its in-scattering added onto the frame, colour only.
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFunc(GL_ONE, GL_ONE);
  }
  else
  {
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglDisable(GL_BLEND);
    state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  }
  if (!upsampling)
  {
    this->Context->GetShaderCache()->ReadyShaderProgram(full->Program);
    this->SetCompositeUniforms(full->Program, frame, viewport, lowSize);
    this->DrawWithScatteredFraction(full->Program, frame, [full] { full->Render(); });
  }
  else
  {
    // 3. Each pixel the blend, but the listed ones, which the full program draws as points:
    // every pixel written once.
    vtkTextureObject* low = this->Upsampling->LowResolution();
    vtkTextureObject* flags = this->Upsampling->SilhouetteFlags();
    low->Activate();
    flags->Activate();
    this->Context->GetShaderCache()->ReadyShaderProgram(upsampled->Program);
    this->SetCompositeUniforms(upsampled->Program, frame, viewport, lowSize);
    upsampled->Program->SetUniformi("pssSilhouetteFlags", flags->GetTextureUnit());
    upsampled->Render();
    flags->Deactivate();
    low->Deactivate();
    this->Context->GetShaderCache()->ReadyShaderProgram(points);
    this->SetCompositeUniforms(points, frame, viewport, lowSize);
    this->DrawWithScatteredFraction(
      points, frame, [this, points] { this->Upsampling->DrawSilhouettes(this->Context, points); });
    this->LastFrameUpsampled = true;
  }
  depth->Deactivate();
  color->Deactivate();
}

int vtkScatteringPass::ReadSilhouettePixelCount()
{
  return this->LastFrameUpsampled ? this->Upsampling->ReadSilhouetteCount() : -1;
}

void vtkScatteringPass::ScatterFurtherLights(
  const vtkRenderState* s, const std::vector<vtkLight*>& lights, int maxTextureSize)
{
  const size_t count = std::min(lights.size(), size_t(MAXIMUM_NUMBER_OF_LIGHTS));
  if (lights.size() > count)
  {
    this->WarnOnce(std::to_string(lights.size()) + " lights are on: the first " +
        std::to_string(count) + " scatter (MAXIMUM_NUMBER_OF_LIGHTS), the others light the "
        "surfaces only",
      "lights");
  }
  const int* viewport = this->Scene->GetLastViewport();
  vtkOpenGLState* state = this->Context->GetState();
  for (size_t i = 1; i < count; ++i)
  {
    this->CurrentLight = int(i);
    FrameInput frame;
    frame.MaxTextureSize = maxTextureSize;
    const bool scatter = this->MakeFrameInput(s, lights[i], viewport[2], viewport[3], frame) &&
      frame.InScattering && this->PrepareScattering(s, frame);
    state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    state->vtkglScissor(viewport[0], viewport[1], viewport[2], viewport[3]);
    if (scatter)
    {
      this->BeginStage("composite");
      this->Composite(frame);
      this->EndStage();
      ++this->LastFrameLightCount;
    }
  }
  this->CurrentLight = 0;
}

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

void vtkScatteringPass::WarnOnce(const std::string& message, const char* key)
{
  if (this->Warned.insert(key ? key : message).second)
  {
    vtkWarningMacro(<< message);
  }
}

int vtkScatteringPass::ClampTextureSize(const char* what, int size, const FrameInput& frame)
{
  if (size <= frame.MaxTextureSize)
  {
    return size;
  }
  this->WarnOnce(std::string(what) + " of " + std::to_string(size) +
      " texels is larger than the largest texture this OpenGL makes: clamped to " +
      std::to_string(frame.MaxTextureSize),
    what);
  return frame.MaxTextureSize;
}

void vtkScatteringPass::BeginStage(const char* name)
{
  if (!this->Timing)
  {
    return;
  }
  Stage stage;
  // A further light's stages carry its number: "light 2 shadow map".
  stage.Name = this->CurrentLight > 0 ? "light " + std::to_string(this->CurrentLight + 1) + " " + name : name;
  if (this->QueryPool.size() <= this->Stages.size())
  {
    GLuint q = 0;
    glGenQueries(1, &q);
    this->QueryPool.push_back(q);
  }
  stage.Query = this->QueryPool[this->Stages.size()];
  glFinish();
  stage.WallStart = NowMilliseconds();
  glBeginQuery(GL_TIME_ELAPSED, stage.Query);
  this->Stages.push_back(stage);
}

void vtkScatteringPass::EndStage()
{
  if (!this->Timing || this->Stages.empty())
  {
    return;
  }
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  this->Stages.back().WallMilliseconds = NowMilliseconds() - this->Stages.back().WallStart;
}

const char* vtkScatteringPass::GetStageName(int i) const
{
  return i >= 0 && i < this->GetNumberOfStages() ? this->Stages[i].Name.c_str() : nullptr;
}

const char* vtkScatteringPass::GetStageTimerKind() const
{
  // A timer query that reads about 0 while the wall clock measured the stage measures
  // nothing (Mesa llvmpipe runs compute synchronously, outside its queries): trust the
  // queries only when every stage's reads at least 5% of its wall-clock time.
  const bool queries = !this->Stages.empty() &&
    std::all_of(this->Stages.begin(), this->Stages.end(),
      [](const Stage& s) { return s.QueryMilliseconds >= 0.05 * s.WallMilliseconds; });
  return queries ? "timer query" : "wall clock";
}

double vtkScatteringPass::GetStageMilliseconds(int i) const
{
  if (i < 0 || i >= this->GetNumberOfStages())
  {
    return 0.0;
  }
  return std::string(this->GetStageTimerKind()) == "timer query" ? this->Stages[i].QueryMilliseconds
                                                                 : this->Stages[i].WallMilliseconds;
}

double vtkScatteringPass::GetStageWallMilliseconds(int i) const
{
  return i >= 0 && i < this->GetNumberOfStages() ? this->Stages[i].WallMilliseconds : 0.0;
}

double vtkScatteringPass::GetStageQueryMilliseconds(int i) const
{
  return i >= 0 && i < this->GetNumberOfStages() ? this->Stages[i].QueryMilliseconds : 0.0;
}

long long vtkScatteringPass::GetTextureMemoryBytes()
{
  long long bytes = this->Scene->Bytes() + this->Upsampling->Bytes();
  for (const auto& light : this->Lights)
  {
    bytes += light->Bytes();
  }
  return bytes;
}

void vtkScatteringPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  // VTK calls this with the context current, or (ParaView tearing a view down) after the
  // window has been finalized. VTK's own GL objects free themselves through their resource
  // callbacks when they are deleted; raw GL objects are deleted only with a live context.
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(w);
  const bool contextCurrent = window && window->IsCurrent();
  for (const auto& light : this->Lights)
  {
    light->Release(w, contextCurrent);
  }
  this->VolumeShadow->ReleaseGraphicsResources(w);
  this->Upsampling->Release(contextCurrent);
  this->LastFrameUpsampled = false;
  this->Scene->Release();
  if (!this->QueryPool.empty() && contextCurrent)
  {
    glDeleteQueries(static_cast<GLsizei>(this->QueryPool.size()), this->QueryPool.data());
  }
  this->QueryPool.clear();
  this->Stages.clear();
  this->Context = nullptr;
}

void vtkScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExtinctionMode: "
     << (this->ExtinctionMode == EXTINCTION_ABSOLUTE ? "Absolute" : "Relative") << "\n";
  os << indent << "OpticalDepth: " << this->OpticalDepth << "\n";
  os << indent << "Extinction: " << this->Extinction << "\n";
  os << indent << "EffectiveExtinction: " << this->EffectiveExtinction << "\n";
  os << indent << "Albedo: " << this->Albedo << "\n";
  os << indent << "Anisotropy: " << this->Anisotropy << "\n";
  os << indent << "MaxDistance: " << this->MaxDistance << "\n";
  os << indent << "ScatteringScale: " << this->ScatteringScale << "\n";
  os << indent << "ScatteringOnly: " << (this->ScatteringOnly ? "On" : "Off") << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "Timing: " << (this->Timing ? "On" : "Off") << "\n";
  os << indent << "LightTexture: " << this->LightTexture << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "LightTextureWidth: " << this->LightTextureWidth
     << (this->LightTextureWidth > 0.0 ? "" : " (0: the props' bounds' diagonal)") << "\n";
  os << indent << "VolumeShadowThreshold: " << this->VolumeShadowThreshold
     << (this->VolumeShadowThreshold > 0.0 ? "" : " (volumes cast no shadow)") << "\n";
  os << indent << "LastFrameScattered: " << (this->LastFrameScattered ? "yes" : "no") << "\n";
  os << indent << "LastFrameLightCount: " << this->LastFrameLightCount << "\n";
}
