/**
 * @class   vtkScatteringPass
 * @brief   Base of the single-scattering passes: renders the scene, then adds the light
 *          in-scattered by a homogeneous medium from the renderer's lights.
 *
 * A vtkImageProcessingPass: its delegate renders the scene into textures, the method computes
 * the in-scattered light per pixel, and the composite writes colour and depth:
 *
 *   L = L_surface exp(-sigma_t s) + pi * ScatteringScale * E * albedo * f * F
 *
 * with F the scattered fraction along the pixel's ray up to its surface (docs/physics.md).
 * Every light that is on and is not a headlight scatters, up to MAXIMUM_NUMBER_OF_LIGHTS,
 * each through its own stages (directional, spot and point lights; perspective and parallel
 * cameras). A frame does only the work it needs: in vacuum the pass copies the scene; a
 * medium that only absorbs attenuates it. A parameter outside its range is clamped with one
 * warning; a NaN is refused with an error. docs/usage.md has the parameters in detail.
 *
 * @sa vtkPrefilteredScatteringPass vtkMinMaxScatteringPass vtkRayMarchedScatteringPass
 */
#ifndef vtkScatteringPass_h
#define vtkScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkImageProcessingPass.h"

#include <functional> // for the composite's plan
#include <memory>     // for std::unique_ptr
#include <string> // for the method's sources
#include <vector> // for lights

#ifndef __VTK_WRAP__
namespace pss
{
namespace gl
{
struct FrameInput;
class LightPatternTexture;
class RayMarch;
class ShadowMaps;
class StageHost;
}
}
#endif
class vtkImageData;
class vtkInformationObjectBaseKey;
class vtkLight;
class vtkMultiProcessController;
class vtkShaderProgram;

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
   * Relative: the medium follows the scene and the view (OpticalDepth); absolute: sigma_t per
   * world unit (Extinction), fixed in the scene. Default EXTINCTION_RELATIVE.
   */
  virtual void SetExtinctionMode(int mode);
  vtkGetMacro(ExtinctionMode, int);
  void SetExtinctionModeToRelative() { this->SetExtinctionMode(EXTINCTION_RELATIVE); }
  void SetExtinctionModeToAbsolute() { this->SetExtinctionMode(EXTINCTION_ABSOLUTE); }
  ///@}

  ///@{
  /**
   * Optical depth along the longest view ray through the visible props (eye to the farthest
   * corner of their bounds), in the relative mode: the farthest surface keeps at least
   * e^-OpticalDepth of its light. Default 1, range [0, 1e4]; 0 is vacuum.
   */
  virtual void SetOpticalDepth(double depth);
  vtkGetMacro(OpticalDepth, double);
  ///@}

  ///@{
  /// Extinction sigma_t per world unit, in the absolute mode. Default 0.05, range [0, 1e6];
  /// 0 is vacuum.
  virtual void SetExtinction(double sigmaT);
  vtkGetMacro(Extinction, double);
  ///@}

  /// sigma_t per world unit the last frame used (either mode); 0 when it had no scattering.
  vtkGetMacro(EffectiveExtinction, double);

  ///@{
  /// Single-scattering albedo sigma_s / sigma_t. Default 1 (no absorption), range [0, 1].
  virtual void SetAlbedo(double albedo);
  vtkGetMacro(Albedo, double);
  ///@}

  ///@{
  /// Henyey-Greenstein anisotropy g: 0 isotropic, g > 0 forward (brightest looking into the
  /// light). Default 0, range [-0.99, 0.99].
  virtual void SetAnisotropy(double g);
  vtkGetMacro(Anisotropy, double);
  ///@}

  ///@{
  /// Longest distance from the eye over which light scatters, in world units; 0: up to the
  /// far clipping plane. Default 0, range [0, 1e30].
  virtual void SetMaxDistance(double distance);
  vtkGetMacro(MaxDistance, double);
  ///@}

  ///@{
  /**
   * Factor on the in-scattered light: 1 is the physical medium on VTK's shading scale (which
   * shows a white surface facing a light of intensity I as I, pi times its radiance; see
   * GetSurfaceShadingFactor). Default 2, range [0, 1e6].
   */
  virtual void SetScatteringScale(double scale);
  vtkGetMacro(ScatteringScale, double);
  ///@}

  ///@{
  /// Write only the in-scattered radiance (times ScatteringScale, without the pi): the image
  /// the accuracy tests compare; use a float target (vtkScatteringCapturePass). Default off.
  vtkSetMacro(ScatteringOnly, bool);
  vtkGetMacro(ScatteringOnly, bool);
  vtkBooleanMacro(ScatteringOnly, bool);
  ///@}

  ///@{
  /**
   * Pixels between the rays that evaluate the in-scattering, as vtkGPUVolumeRayCastMapper's:
   * N > 1 evaluates one ray per N x N block and blends it by depth, and pixels with no near
   * ray evaluate their own (needs compute shaders). Default 1, range [1, 8]. The prefiltered
   * pass's adaptive quality (its default) uses at least pss::AdaptiveSampleDistance at its
   * Balanced and Accurate levels for a directional light: at most 2^17 rays at Balanced and
   * 2^18 at Accurate, so 4 and 3 at 1920x1080. A point or spot light in view peaks at the
   * light, where N > 1 loses the peak.
   */
  virtual void SetImageSampleDistance(int distance);
  vtkGetMacro(ImageSampleDistance, int);
  ///@}

  /// The ImageSampleDistance the last frame's first light used.
  vtkGetMacro(LastFrameImageSampleDistance, int);

  ///@{
  /// Time each stage of a frame (glFinish around it, a GL timer query inside). Default off.
  vtkSetMacro(Timing, bool);
  vtkGetMacro(Timing, bool);
  vtkBooleanMacro(Timing, bool);
  ///@}

  ///@{
  /**
   * The stages timed in the last frame: names ("scene", "shadow map", "rectification",
   * "prefilter", "composite"; a further light's prefixed "light 2 "), milliseconds, and
   * whether the timer queries or the wall clock measured them (llvmpipe's queries read 0).
   */
  int GetNumberOfStages() const;
  const char* GetStageName(int i) const;
  double GetStageMilliseconds(int i) const;
  const char* GetStageTimerKind() const;
  double GetStageWallMilliseconds(int i) const;
  double GetStageQueryMilliseconds(int i) const;
  ///@}

  /// pi: VTK shades a white Lambertian surface under irradiance E as E, not E / pi, and the
  /// composite puts the medium on that scale.
  static double GetSurfaceShadingFactor();

  /// True if the last frame added scattering (false: it only copied the scene).
  vtkGetMacro(LastFrameScattered, bool);

  ///@{
  /**
   * A pattern (gobo) the first light projects into the medium: a 2D image of 1 to 4
   * components (unsigned char read as /255). A spot's spans its cone, a directional light's
   * tiles LightTextureWidth; a light's own LIGHT_TEXTURE() overrides it. Default none.
   */
  virtual void SetLightTexture(vtkImageData* image);
  vtkGetObjectMacro(LightTexture, vtkImageData);
  ///@}
  ///@{
  /// Width in world units of a directional light's pattern; 0: the diagonal of the visible
  /// props' bounds. Default 0, range [0, 1e30].
  virtual void SetLightTextureWidth(double width);
  vtkGetMacro(LightTextureWidth, double);
  ///@}

  ///@{
  /**
   * Volumes cast shadows into the medium where their scalar opacity reaches this fraction of
   * their transfer function's largest (a binary shadow). Default 0.5, range [0, 1]; 0: volumes
   * cast none.
   */
  virtual void SetVolumeShadowThreshold(double threshold);
  vtkGetMacro(VolumeShadowThreshold, double);
  ///@}

  enum VolumeShadowModes
  {
    VOLUME_SHADOWS_THRESHOLD = 0,
    VOLUME_SHADOWS_GRADED = 1
  };
  ///@{
  /**
   * How volumes shadow the medium. GRADED (the default): the light is attenuated by the
   * volumes' transmittance, exp(-integral of the extinction their scalar opacity per unit
   * distance gives; docs/physics.md), so that a thin volume casts a faint shaft and a dense one
   * a dark one. THRESHOLD: the binary shadow of VolumeShadowThreshold. The
   * ray-marched and prefiltered passes grade them (directional, spot and point lights, serial
   * views); the min-max pass casts THRESHOLD's shadow, with one warning. VolumeShadowThreshold
   * 0 turns both off.
   */
  virtual void SetVolumeShadowMode(int mode);
  vtkGetMacro(VolumeShadowMode, int);
  void SetVolumeShadowModeToThreshold() { this->SetVolumeShadowMode(VOLUME_SHADOWS_THRESHOLD); }
  void SetVolumeShadowModeToGraded() { this->SetVolumeShadowMode(VOLUME_SHADOWS_GRADED); }
  ///@}
  ///@{
  /**
   * The processes that render one image together (pvbatch, pvserver under MPI): what the pass
   * derives from the scene is reduced over them, collectively (docs/parallel.md). Default the
   * global controller at construction; nullptr for processes rendering images of their own.
   */
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}
  /// The key of a vtkLight's information that holds its own pattern (a vtkImageData).
  static vtkInformationObjectBaseKey* LIGHT_TEXTURE();
  /// The most lights that scatter at once; beyond them, one warning.
  enum
  {
    MAXIMUM_NUMBER_OF_LIGHTS = 4
  };
  /// Lights the last frame scattered (0 to MAXIMUM_NUMBER_OF_LIGHTS).
  vtkGetMacro(LastFrameLightCount, int);

  /// Texture memory held by the pass, in bytes.
  long long GetTextureMemoryBytes();

  void Render(const vtkRenderState* s) override;
  /**
   * Releases the pass's GL objects in the context they were made in (the last frame's window,
   * made current for it), whichever window @p w VTK names; raw GL objects are abandoned, not
   * touched, where that context is gone. The pass also does it by itself when that window is
   * deleted or the pass renders in another, so that no order of a script's or an
   * application's teardown can make it touch a window that is gone.
   */
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkScatteringPass();
  ~vtkScatteringPass() override;

#ifndef __VTK_WRAP__
  /// What a frame's scattering stages need, in world units, computed once by Render.
  using FrameInput = pss::gl::FrameInput;
#endif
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
  /// The frame's ImageSampleDistance: the parameter's, unless the method chooses more.
  virtual int GetFrameSampleDistance(const FrameInput& frame)
  {
    (void)frame;
    return this->ImageSampleDistance;
  }
  /**
   * A choice the method makes by timing the first light's composite once, as FFTW plans:
   * each candidate's set-up (drawn in turn, every one at full size after a warm-up draw of
   * one pixel that builds its program), and what to keep given their seconds. The last
   * candidate should be the likelier one: the kept one is drawn again unless it was last.
   */
  struct CompositePlan
  {
    std::vector<std::function<void()>> Candidates;
    std::function<int(const std::vector<double>& seconds)> Keep; ///< returns the kept index
  };
  /// False (the default): no plan this frame.
  virtual bool GetCompositePlan(const FrameInput& frame, CompositePlan& plan)
  {
    (void)frame;
    (void)plan;
    return false;
  }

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
  /// True where the method grades volume shadows (VOLUME_SHADOWS_GRADED).
  virtual bool SupportsGradedVolumeShadows() const { return false; }
  /// This frame's volumes shadow by their transmittance: the method grades them, the mode asks
  /// for it, the threshold is not 0, and the view is serial.
  bool GradesVolumeShadows() const;
  /// The current light's state (made on first use), null for a method without one.
  MethodState* GetMethodState();
  /// The state of light @p index (0: the first), null where it has none yet.
  MethodState* GetMethodStateOf(int index) const;

  ///@{
  /**
   * The current light's stage objects: its shadow maps (the one shadow path of every
   * method), its ray march (the reference method, and the stand-in of a method for a light
   * it cannot scatter), and what they ask of the pass (its context, the stage timer's
   * BeginStage and EndStage, warnings once, errors).
   */
  pss::gl::ShadowMaps& GetShadowMaps();
  pss::gl::RayMarch& GetRayMarch();
  pss::gl::StageHost& GetStageHost();
  ///@}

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
  int VolumeShadowMode = VOLUME_SHADOWS_GRADED;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkScatteringPass(const vtkScatteringPass&) = delete;
  void operator=(const vtkScatteringPass&) = delete;
  friend class vtkScatteringReadBack;
  /// The pass's context, scene textures, lights' states (LightState), upsampling, timer and
  /// warnings; what the stage objects ask of it (vtkScatteringPassHost.h).
  class Host;
  struct LightState;
  std::unique_ptr<Host> Internal;
  int ReadSilhouettePixelCount();
  /// Makes @p window the one the pass's GL objects live in, observing its deletion.
  void WatchWindow(vtkOpenGLRenderWindow* window);
  void WindowDeleted(vtkObject* window, unsigned long, void*);

  /// The current light's frame input (pss::gl::MakeFrameInput) for @p light; false to
  /// render the light (the first: the frame) without scattering.
  bool MakeFrame(const vtkRenderState* s, vtkLight* light, int width, int height,
    int maxTextureSize, FrameInput& frame);
  /// The light texture @p light projects: its LIGHT_TEXTURE, else the pass's LightTexture
  /// for the first light, else none.
  vtkImageData* LightTextureOf(vtkLight* light) const;
  /// The current light's composite (pss::gl::Composite).
  void CompositeLight(const FrameInput& frame);
  /// The second and later lights, each through its own stages, their in-scattering added
  /// onto the frame by an additive composite.
  void ScatterFurtherLights(
    const vtkRenderState* s, const std::vector<vtkLight*>& lights, int maxTextureSize);

  double EffectiveExtinction = 0.0;
  bool LastFrameScattered = false;
  int LastFrameLightCount = 0;
  int LastFrameImageSampleDistance = 1;
};

#endif
