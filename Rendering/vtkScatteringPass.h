/**
 * @class   vtkScatteringPass
 * @brief   Base of the single-scattering passes: renders the scene, then adds the light
 *          in-scattered by a homogeneous medium from the renderer's light.
 *
 * A vtkImageProcessingPass: its delegate renders the scene (colour and depth) into textures;
 * the subclass computes the scattered fraction per pixel; the composite writes, per pixel,
 *
 *   L = L_surface exp(-sigma_t s) + pi * ScatteringScale * E * albedo * f * F
 *
 * with F = Integral_0^s sigma_t exp(-sigma_t t) V(t) dt the scattered fraction, s the distance
 * from the eye to the first surface (or the far plane, or MaxDistance when that is set and
 * shorter), E = Intensity * DiffuseColor of the light, f the Henyey-Greenstein phase function
 * (docs/physics.md; for a positional light E and f vary along the ray and its light is
 * attenuated on its way from the light); the scattering-only output drops the pi (see
 * ScatteringScale).
 * Colour and depth are written, so passes after it keep working.
 *
 * The medium is stated relative to the scene by default (ExtinctionMode, OpticalDepth), so
 * that a scene in any unit shows its geometry and its shafts; one warning says when the medium
 * hides every surface or scatters too little to see (a bound from the scene's box, no
 * read-back).
 *
 * Every light of the renderer that is switched on and is not a headlight scatters, up to
 * MAXIMUM_NUMBER_OF_LIGHTS (vtkScatteringGeometry::FindScatteringLights), each through its own
 * stages, their in-scattering added (the first by this pass, each further one by a pass of
 * the same class it keeps). A light is directional, or VTK's positional
 * light as a spot (cone angle 90 or less) or a point light, with its cone, exponent and
 * attenuation (pss::SceneLight; a subclass says whether it scatters positional lights,
 * SupportsPositionalLights). A degenerate configuration gets one warning and the frame is
 * rendered without scattering. Perspective and parallel cameras both work (a parallel camera's rays
 * start on its plane: s is measured from there). No work the frame does not need: with no
 * medium (Extinction or OpticalDepth 0) the pass only copies the scene; a medium that only
 * absorbs (Albedo or ScatteringScale 0) attenuates the scene, with no shadow map and no
 * scattering light needed.
 *
 * Every parameter has a range (stated with it): a value outside it is clamped to the range
 * with one warning naming the parameter, a NaN is refused with an error and the value kept
 * (SetParameter); no parameter a setter takes can make a frame non-finite.
 *
 * With Timing on, each stage is bracketed by glFinish and timed by the wall clock and by a
 * GL timer query (GetStageMilliseconds, GetStageTimerKind); off, nothing is measured.
 *
 * @sa vtkPrefilteredScatteringPass vtkRayMarchedScatteringPass
 */
#ifndef vtkScatteringPass_h
#define vtkScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkImageProcessingPass.h"
#include "vtkSmartPointer.h" // for members

#include <functional> // for DrawWithScatteredFraction
#include <memory>     // for std::unique_ptr
#include <set>    // for WarnOnce
#include <string> // for stage names
#include <vector> // for stage times

#ifndef __VTK_WRAP__
namespace pss
{
namespace gl
{
class DelegateTarget;
class LightPatternTexture;
class Upsampling;
}
}
#endif
class vtkImageData;
class vtkInformationObjectBaseKey;
class vtkLight;
class vtkLightDepthMap;
class vtkMultiProcessController;
class vtkScatteringVolumeShadow;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringPass : public vtkImageProcessingPass
{
public:
  vtkTypeMacro(vtkScatteringPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the medium's extinction is stated (ExtinctionMode).
  enum ExtinctionModes
  {
    EXTINCTION_RELATIVE = 0, ///< OpticalDepth across the visible scene (the default)
    EXTINCTION_ABSOLUTE = 1  ///< Extinction per world unit
  };

  ///@{
  /**
   * How the medium is stated. EXTINCTION_RELATIVE (the default): by OpticalDepth, the optical
   * depth along the longest view ray through the visible props (from the eye to the farthest
   * corner of their bounds), from which the pass derives sigma_t every frame; the same settings
   * then look the same for a scene in Angstrom or in parsec, and from any camera distance (the
   * medium follows the view: use the absolute mode for a medium fixed in the scene while the
   * camera moves). EXTINCTION_ABSOLUTE: by Extinction, sigma_t per world unit.
   * GetEffectiveExtinction tells the sigma_t either gave in the last frame.
   */
  virtual void SetExtinctionMode(int mode);
  vtkGetMacro(ExtinctionMode, int);
  void SetExtinctionModeToRelative() { this->SetExtinctionMode(EXTINCTION_RELATIVE); }
  void SetExtinctionModeToAbsolute() { this->SetExtinctionMode(EXTINCTION_ABSOLUTE); }
  ///@}

  ///@{
  /**
   * Optical depth sigma_t * D of the medium along the longest view ray through the visible
   * props, D the distance from the eye to the farthest corner of their bounds (the camera's
   * clipping range where there are no visible props), used when ExtinctionMode is
   * EXTINCTION_RELATIVE. Default 1: the farthest surface keeps at least e^-1 = 37% of its
   * light, nearer ones more, and shafts read (chosen by looking at the built-in scenes and
   * users' scenes at 0.15 to 2; docs/usage.md). Range [0, 1e4]; 0 is vacuum.
   */
  virtual void SetOpticalDepth(double depth);
  vtkGetMacro(OpticalDepth, double);
  ///@}

  ///@{
  /**
   * Extinction coefficient sigma_t of the medium, per world unit, used when ExtinctionMode is
   * EXTINCTION_ABSOLUTE. Default 0.05, range [0, 1e6]. 0 is vacuum: no scattering, no
   * attenuation.
   */
  virtual void SetExtinction(double sigmaT);
  vtkGetMacro(Extinction, double);
  ///@}

  /// sigma_t per world unit that the last frame used (from either mode); 0 when it had no
  /// scattering.
  vtkGetMacro(EffectiveExtinction, double);

  ///@{
  /// Single-scattering albedo rho = sigma_s / sigma_t. Default 1 (no absorption), range [0, 1].
  virtual void SetAlbedo(double albedo);
  vtkGetMacro(Albedo, double);
  ///@}

  ///@{
  /**
   * Henyey-Greenstein anisotropy g: 0 scatters isotropically, g > 0 forward (brightest when
   * looking into the light). Default 0, range [-0.99, 0.99].
   */
  virtual void SetAnisotropy(double g);
  vtkGetMacro(Anisotropy, double);
  ///@}

  ///@{
  /**
   * Longest distance from the eye over which light scatters, in world units; 0 means up to
   * the far clipping plane. Default 0, range [0, 1e30].
   */
  virtual void SetMaxDistance(double distance);
  vtkGetMacro(MaxDistance, double);
  ///@}

  ///@{
  /**
   * Factor on the in-scattered light. Default 2 (1 is the physical medium on VTK's shading
   * scale; 2 lets shafts read beside lit surfaces, chosen with OpticalDepth by looking at the
   * images). The scattering-only output is
   * ScatteringScale times the physical in-scattered radiance of docs/physics.md, in the
   * light's units (E = Intensity x DiffuseColor). The composite shows it on the scale of VTK's
   * surface shading, which lights a white surface facing a light of intensity I with I: that
   * is pi times the physical radiance of a white Lambertian surface (E / pi), so the composite
   * adds SurfaceShadingFactor (pi) times the scattering-only value. Range [0, 1e6].
   */
  virtual void SetScatteringScale(double scale);
  vtkGetMacro(ScatteringScale, double);
  ///@}

  ///@{
  /**
   * Write only the in-scattered term (no surface colour, no attenuation): the image the
   * accuracy tests and the benchmark compare. Use a float framebuffer to keep its values
   * (vtkScatteringCapturePass). Default off.
   */
  vtkSetMacro(ScatteringOnly, bool);
  vtkGetMacro(ScatteringOnly, bool);
  vtkBooleanMacro(ScatteringOnly, bool);
  ///@}

  ///@{
  /**
   * Pixels between the rays that evaluate the in-scattering, along each axis, as
   * vtkGPUVolumeRayCastMapper's ImageSampleDistance (an integer here). Default 1: every pixel
   * evaluates its own ray. N > 1: one ray per N x N block (the block's centre) evaluates it,
   * into a texture of 1/N the viewport's size, and every pixel blends the four around it with
   * their bilinear weights, keeping those whose rays end within
   * pss::UpsamplingOpticalDepthTolerance of optical depth from its own; a pixel with none of
   * them near (a feature thinner than the block) evaluates its own ray
   * (DepthAwareUpsampling.h). The scene, its attenuation and the silhouettes stay sharp; the
   * shafts' edges blur over the block. The composite then costs about 1/N^2 of its per-pixel
   * evaluation, plus the silhouettes' pixels and two cheap full-resolution passes (the blend,
   * and the compute pass that lists the silhouettes; docs/accuracy.md, "Fewer rays"). Needs
   * OpenGL 4.3 (compute shaders): below it, one warning and every pixel evaluates its ray.
   * Range [1, 8].
   */
  virtual void SetImageSampleDistance(int distance);
  vtkGetMacro(ImageSampleDistance, int);
  ///@}
  /**
   * The pixels of the last frame that evaluated their own ray at ImageSampleDistance N > 1,
   * read back from the GPU (the window's context current): for tests and reports. -1 where
   * the last frame evaluated every pixel.
   */
  int ReadSilhouettePixelCount();

  ///@{
  /// Measure the time of each stage (see the class documentation). Default off.
  vtkSetMacro(Timing, bool);
  vtkGetMacro(Timing, bool);
  vtkBooleanMacro(Timing, bool);
  ///@}

  ///@{
  /**
   * The stages timed in the last frame (with Timing on): names ("scene", "shadow map",
   * "rectification" (reprojection only), "prefilter", "composite"; for the ray-marched pass
   * the march is its composite), milliseconds, and how they were measured: "timer query", or
   * "wall clock" where the timer queries read about 0 (under 5% of the wall clock: Mesa
   * llvmpipe runs compute synchronously and its queries measure nothing). The wall-clock and
   * query times are both kept (GetStageWallMilliseconds, GetStageQueryMilliseconds).
   */
  int GetNumberOfStages() const { return static_cast<int>(this->Stages.size()); }
  const char* GetStageName(int i) const;
  double GetStageMilliseconds(int i) const;
  const char* GetStageTimerKind() const;
  double GetStageWallMilliseconds(int i) const;
  double GetStageQueryMilliseconds(int i) const;
  ///@}

  /**
   * The factor, pi, between the composite's in-scattered light and the physical one: VTK's
   * shading shows a white Lambertian surface under irradiance E as E instead of E / pi, and the
   * composite puts the medium on that same scale (see ScatteringScale).
   */
  static double GetSurfaceShadingFactor();

  /// True if the last frame added scattering (false: it only copied the scene).
  vtkGetMacro(LastFrameScattered, bool);

  ///@{
  /**
   * A pattern the scattering light projects (a gobo, Sec. 6.2): a 2D image (1 to 4
   * components of any type: unsigned char is read as value / 255, unsigned short as value /
   * 65535, others as they are; one component is grey, alpha is ignored) that weights the light
   * along each light ray, one factor per colour channel, in the prefix sums of the prefiltered
   * pass and in the march of the ray-marched one. A spot's image spans its cone's diameter
   * (black outside the image); a directional light's is LightTextureWidth wide and tiles the
   * plane; a point light cannot project one (a warning). Its frame: the light's axis with world
   * +Y as up (+Z for an axis near Y; pss::SceneLight). It applies to the renderer's first
   * scattering light; any light carries its own through the LIGHT_TEXTURE() key of its
   * vtkLight::GetInformation(), which takes precedence, as the only way for the second and
   * later lights. Only the medium shows the pattern: VTK's surface shading does not (its
   * lights have no texture). Costs only where set: the prefiltered pass then keeps three
   * filtered bases (one per channel) and fetches three times as much. Default none.
   */
  virtual void SetLightTexture(vtkImageData* image);
  vtkGetObjectMacro(LightTexture, vtkImageData);
  ///@}
  ///@{
  /**
   * Width in world units of a directional light's pattern, across its light rays, centred on
   * the visible props' bounds (the camera's focal region without props). Default 0: the
   * diagonal of those bounds, so that the image spans the scene once. Range [0, 1e30].
   */
  virtual void SetLightTextureWidth(double width);
  vtkGetMacro(LightTextureWidth, double);
  ///@}

  ///@{
  /**
   * Volumes (vtkVolume with vtkImageData point scalars) cast shadows into the medium where
   * their scalar opacity reaches this fraction of their transfer function's largest opacity:
   * the surfaces where it crosses that value are drawn into the light depth maps, rebuilt when
   * the volume's data or transfer function changes (vtkScatteringVolumeShadow). A binary
   * shadow: partial transmittance and gradient opacity are not modelled. Default 0.5, range
   * [0, 1]; 0 turns volume shadows off (volumes let the light through).
   */
  virtual void SetVolumeShadowThreshold(double threshold);
  vtkGetMacro(VolumeShadowThreshold, double);
  ///@}
  ///@{
  /**
   * The processes that render one image together (ParaView's pvbatch and pvserver under MPI):
   * each draws its own pieces, and the pass reduces what it derives from the scene over them
   * (the light depth maps by their minimum, the props' bounds, whether the geometry changed;
   * docs/parallel.md), collectively, so that every one must render the same frames. Default:
   * vtkMultiProcessController::GetGlobalController() at construction, as VTK's parallel classes
   * take it; set nullptr for processes that render images of their own. With one process
   * nothing is reduced.
   */
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}
  /// The key of a vtkLight's information that holds its pattern (a vtkImageData), which
  /// overrides LightTexture for that light.
  static vtkInformationObjectBaseKey* LIGHT_TEXTURE();
  /// The most lights that scatter at once: the renderer's first lights that are on and are not
  /// headlights; beyond them, one warning and the rest are left out.
  enum
  {
    MAXIMUM_NUMBER_OF_LIGHTS = 4
  };
  /// Lights the last frame scattered (0 to MAXIMUM_NUMBER_OF_LIGHTS).
  vtkGetMacro(LastFrameLightCount, int);

  /// Texture memory held by the pass's own targets, in bytes.
  long long GetTextureMemoryBytes();

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkScatteringPass();
  ~vtkScatteringPass() override;

  /// What a frame's scattering stages need, in world units, computed once by Render.
  struct FrameInput;
  struct PositionalLightUniforms;
  /// The uniforms of a positional light and its cube faces for @p frame.
  static PositionalLightUniforms MakePositionalLightUniforms(const FrameInput& frame);
  /// Sets them on a composite program (pssSceneLight.glsl, pssShadowFaces.glsl's matrices and
  /// slots; the face samplers are the caller's).
  static void SetPositionalLightUniforms(vtkShaderProgram* program, const PositionalLightUniforms& u);
  /// The light pattern's texture (pssLightPattern.glsl), for the stages that read it; with
  /// frame.Light.HasPattern() only.
  pss::gl::LightPatternTexture& GetLightPattern();

  /**
   * The subclass's stages before the composite (shadow map, rectification, prefilter).
   * Returns false (after an error or warning macro) to render the frame without scattering.
   */
  virtual bool PrepareScattering(const vtkRenderState* s, const FrameInput& frame) = 0;
  /**
   * GLSL declaring the uniforms and defining vec3 pssInScattered(vec3 origin, vec3 omega,
   * float s), the in-scattered radiance along the pixel's ray (pssCompositeCommon.glsl).
   */
  virtual std::string GetScatteredFractionSource() = 0;
  /// Preprocessor definitions of what the frame holds, ahead of every part of the composite
  /// program that scatters (none by default).
  virtual std::string GetCompositeDefines() { return std::string(); }
  /// Sets the uniforms of GetScatteredFractionSource() and binds its textures.
  virtual void SetScatteredFractionUniforms(vtkShaderProgram* program, const FrameInput& frame) = 0;
  /// True if the subclass scatters positional (spot and point) lights; else a frame with one
  /// is rendered without scattering, with a warning.
  virtual bool SupportsPositionalLights() const { return false; }
  /// Releases the textures bound by SetScatteredFractionUniforms.
  virtual void FinishComposite() {}

  /// Stage timing: call BeginStage before and EndStage after each stage.
  void BeginStage(const char* name);
  void EndStage();

  /**
   * Sets @p member to @p value and calls Modified when it changes: a NaN is refused with an
   * error naming @p name (the value is kept); a value outside [@p min, @p max] is clamped, with
   * a warning. The setters of every pass's parameters go through it.
   */
  template <typename T>
  void SetParameter(const char* name, T value, T min, T max, T& member);

  /**
   * What a method keeps for one light between frames (its maps, textures, caches, the last
   * frame's results): every light that scatters has its own, made by NewMethodState, and the
   * stages of a frame work on the current light's (GetMethodState).
   */
  struct MethodState
  {
    virtual ~MethodState() = default;
    /// Releases its GL objects; raw ones are deleted only when @p contextCurrent (else their
    /// context is gone, and they with it).
    virtual void Release(bool contextCurrent) { (void)contextCurrent; }
    /// Texture memory it holds, in bytes.
    virtual long long Bytes() const { return 0; }
  };
  virtual std::unique_ptr<MethodState> NewMethodState() const { return nullptr; }
  /// The current light's state (made on first use), null for a method without one.
  MethodState* GetMethodState();
  /// The state of light @p index (0: the first), null where it has none yet.
  MethodState* GetMethodStateOf(int index) const;
  /// Which of the frame's scattering lights the stages are working on (0: the first).
  int GetCurrentLight() const { return this->CurrentLight; }

  ///@{
  /**
   * The ray march (the reference method, and the stand-in of a method for a light it cannot
   * scatter): its stage 1 renders the current light's standard shadow map or cube faces, and
   * its composite marches them (pssShadowMarch.glsl, pssCompositeRayMarched.glsl).
   */
  struct RayMarchSettings
  {
    int Steps = 256;
    bool Shadows = true;
    int ShadowMapSize[2] = { 0, 0 }; ///< 0: 2048 for a directional map, 1024 for a cube face
  };
  bool PrepareRayMarch(const FrameInput& frame, const RayMarchSettings& settings);
  static std::string GetRayMarchSource();
  void SetRayMarchUniforms(vtkShaderProgram* program, const FrameInput& frame, const RayMarchSettings& settings);
  void FinishRayMarch();
  ///@}

  /// The current light's standard (or rectified) depth map.
  vtkLightDepthMap* GetLightDepthMap();
  /**
   * A positional light's shadow maps (the one shadow path of every pass): renders the depth
   * map of each of the frame's cube faces (FrameInput::Faces), @p size texels square, and
   * returns false if there are none. GetShadowFace(i) is the map of frame.Faces[i].
   */
  bool RenderShadowFaces(const FrameInput& frame, int size);
  vtkLightDepthMap* GetShadowFace(int i);
  int GetNumberOfShadowFaces();
  /**
   * A warning, once: a message (or, given, a @p key for messages whose numbers vary) is not
   * repeated until a parameter of the pass changes.
   */
  void WarnOnce(const std::string& message, const char* key = nullptr);
  /// The light texture @p light projects: its LIGHT_TEXTURE, else the pass's LightTexture
  /// for the first light, else none.
  vtkImageData* LightTextureOf(vtkLight* light) const;
  /// @p size, or the largest texture this OpenGL makes if that is smaller (with a warning
  /// naming @p what).
  int ClampTextureSize(const char* what, int size, const FrameInput& frame);
  vtkOpenGLRenderWindow* GetContext() { return this->Context; }

  int ExtinctionMode = EXTINCTION_RELATIVE;
  double OpticalDepth = 1.0;
  double Extinction = 0.05;
  double Albedo = 1.0;
  double Anisotropy = 0.0;
  double MaxDistance = 0.0;
  double ScatteringScale = 2.0;
  bool ScatteringOnly = false;
  int ImageSampleDistance = 1;
  bool Timing = false;
  vtkImageData* LightTexture = nullptr;
  double LightTextureWidth = 0.0;
  double VolumeShadowThreshold = 0.5;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkScatteringPass(const vtkScatteringPass&) = delete;
  void operator=(const vtkScatteringPass&) = delete;

  /// The frame's input for @p light (null: none, for a medium that only absorbs); false to
  /// render the light (the first: the frame) without scattering.
  bool MakeFrameInput(const vtkRenderState* s, vtkLight* light, int width, int height, FrameInput& frame);
  /// Gives frame.Light the pattern of @p light (its LIGHT_TEXTURE, or LightTexture for the
  /// first light), placed for the frame; reports an image it cannot use.
  void AttachLightPattern(vtkLight* light, FrameInput& frame);
  /// The opaque and invisible warnings, from bounds of the frame's look.
  void DiagnoseMedium(const FrameInput& frame);

  void Composite(const FrameInput& frame);
  /// The composite's programs: every pixel its own ray (ImageSampleDistance 1, and, drawn as
  /// points, the pixels that evaluate their own ray at N > 1); at N > 1 the low-resolution
  /// evaluation and the blend (vtkScatteringUpsampling.h).
  enum CompositeKind
  {
    COMPOSITE_FULL = 0,
    COMPOSITE_LOW_RESOLUTION,
    COMPOSITE_UPSAMPLED,
    COMPOSITE_KINDS
  };
  /// The program of @p kind for @p frame, built when its source changed; null after an error.
  vtkOpenGLQuadHelper* ReadyComposite(CompositeKind kind, const FrameInput& frame);
  /// Sets the uniforms of the composite's fragment programs on @p program.
  void SetCompositeUniforms(vtkShaderProgram* program, const FrameInput& frame,
    const int viewport[4], const int lowSize[2]);
  /// Draws with @p program, current, the subclass's fraction (its uniforms, textures and the
  /// light's pattern bound for the draw only); @p draw issues the draw call.
  void DrawWithScatteredFraction(
    vtkShaderProgram* program, const FrameInput& frame, const std::function<void()>& draw);
  /// ImageSampleDistance N > 1: the low-resolution evaluation and the list of the pixels that
  /// evaluate their own ray; false (after an error) to composite every pixel.
  bool PrepareUpsampling(const FrameInput& frame, const int viewport[4], const int lowSize[2],
    vtkOpenGLQuadHelper* lowResolution);
  /// The second and later lights, each through its own stages, their in-scattering added
  /// onto the frame by an additive composite.
  void ScatterFurtherLights(
    const vtkRenderState* s, const std::vector<vtkLight*>& lights, int maxTextureSize);

  vtkOpenGLRenderWindow* Context = nullptr;
  std::unique_ptr<pss::gl::DelegateTarget> Scene; ///< the delegate's colour and depth
  /// Volumes' shadow casters, shared by every light's depth maps.
  vtkSmartPointer<vtkScatteringVolumeShadow> VolumeShadow;
  /// Each scattering light's maps, pattern, composite programs and method state
  /// (vtkScatteringLightState.h), and the one the stages work on.
  struct LightState;
  std::vector<std::unique_ptr<LightState>> Lights;
  int CurrentLight = 0;
  LightState& Current();
  /// The lights share one: they composite one after the other.
  std::unique_ptr<pss::gl::Upsampling> Upsampling; ///< ImageSampleDistance > 1
  bool LastFrameUpsampled = false;
  std::set<std::string> Warned; ///< WarnOnce's keys since WarnedAtMTime
  vtkMTimeType WarnedAtMTime = 0;
  double EffectiveExtinction = 0.0;
  bool LastFrameScattered = false;
  int LastFrameLightCount = 0;

  struct Stage
  {
    std::string Name;
    double WallMilliseconds = 0.0;
    double QueryMilliseconds = 0.0;
    unsigned int Query = 0;
    double WallStart = 0.0;
  };
  std::vector<Stage> Stages;
  std::vector<unsigned int> QueryPool;
};

#endif
