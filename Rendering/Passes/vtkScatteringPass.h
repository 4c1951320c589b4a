/**
 * @class   vtkScatteringPass
 * @brief   Base of the single-scattering passes: renders the scene, then adds the light
 *          in-scattered by its medium (vtkScatteringMedium) from the renderer's lights.
 *
 * A vtkImageProcessingPass: its delegate renders the scene into textures, the method computes
 * the in-scattered light per pixel, and the composite writes colour and depth:
 *
 *   L = L_surface exp(-sigma_t s) + pi * ScatteringScale * E * albedo * f * F
 *
 * with F the scattered fraction along the pixel's ray up to its surface (docs/physics.md; in
 * a height fog exp(-sigma_t s) is the fog's transmittance).
 * Every light that is on and is not a headlight scatters (directional, spot and point), up
 * to MAXIMUM_NUMBER_OF_LIGHTS, each through its own stages. In vacuum the pass copies the
 * scene. A parameter outside its range is clamped with one warning; a NaN is refused with an
 * error. docs/usage.md has the parameters in detail; GetLastFrame() what a frame did.
 *
 * @sa vtkPrefilteredScatteringPass vtkMinMaxScatteringPass vtkRayMarchedScatteringPass
 */
#ifndef vtkScatteringPass_h
#define vtkScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkImageProcessingPass.h"
#include "vtkScatteringFrameReport.h" // for GetLastFrame
#include "vtkScatteringMedium.h"      // for GetMedium

#include <memory> // for std::unique_ptr
#include <string> // for the method's sources
#include <vector> // for lights

#ifndef __VTK_WRAP__
namespace pss::gl
{
struct FrameInput;
class LightPatternTexture;
class RayMarch;
class ShadowMaps;
class StageHost;
}
#endif
class vtkInformationObjectBaseKey;
class vtkLight;
class vtkMultiProcessController;
class vtkShaderProgram;

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringPass : public vtkImageProcessingPass
{
public:
  vtkTypeMacro(vtkScatteringPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The medium the pass renders (its density, albedo and phase function). Every pass makes
   * its own; passes given the same one render the same medium. nullptr is refused.
   */
  void SetMedium(vtkScatteringMedium* medium);
  vtkScatteringMedium* GetMedium() { return this->Medium; }
  ///@}

  ///@{
  /// Longest distance from the eye over which light scatters, in world units; 0: up to the
  /// far clipping plane. Default 0, range [0, 1e30].
  virtual void SetMaxDistance(double distance);
  vtkGetMacro(MaxDistance, double);
  ///@}

  ///@{
  /// Factor on the in-scattered light; 1 is the physical medium on VTK's shading scale
  /// (GetSurfaceShadingFactor). Default 2, range [0, 1e6].
  virtual void SetScatteringScale(double scale);
  vtkGetMacro(ScatteringScale, double);
  ///@}

  /// pi: VTK shades a white Lambertian surface under irradiance E as E, not E / pi, and the
  /// composite puts the medium on that scale.
  static double GetSurfaceShadingFactor();

  enum OutputModes
  {
    OUTPUT_IMAGE = 0,          ///< the scene with its in-scattered light (the default)
    OUTPUT_IN_SCATTERING = 1,  ///< the in-scattered radiance alone
    OUTPUT_HIERARCHY_STEPS = 2 ///< the min-max march's steps per pixel
  };
  ///@{
  /**
   * What the pass writes. IN_SCATTERING: times ScatteringScale, without the pi, the image the
   * accuracy tests compare (capture it in float: vtkScatteringCapturePass). HIERARCHY_STEPS:
   * the min-max pass's loop iterations per pixel in every channel; the other passes write
   * IN_SCATTERING's image, with one warning. Default OUTPUT_IMAGE.
   */
  virtual void SetOutputMode(int mode);
  vtkGetMacro(OutputMode, int);
  void SetOutputModeToImage() { this->SetOutputMode(OUTPUT_IMAGE); }
  void SetOutputModeToInScattering() { this->SetOutputMode(OUTPUT_IN_SCATTERING); }
  void SetOutputModeToHierarchySteps() { this->SetOutputMode(OUTPUT_HIERARCHY_STEPS); }
  ///@}

  ///@{
  /**
   * Pixels between the rays that evaluate the in-scattering, as vtkGPUVolumeRayCastMapper's:
   * one ray per N x N block, blended by depth; pixels with no near ray evaluate their own
   * (compute shaders). Default 1, range [1, 8]. The prefiltered pass's adaptive quality may
   * choose more (GetLastFrame()->GetImageSampleDistance(); docs/usage.md).
   */
  virtual void SetImageSampleDistance(int distance);
  vtkGetMacro(ImageSampleDistance, int);
  ///@}

  ///@{
  /// Time each stage of a frame (glFinish around it, a GL timer query inside), into
  /// GetLastFrame(). Default off.
  vtkSetMacro(Timing, bool);
  vtkGetMacro(Timing, bool);
  vtkBooleanMacro(Timing, bool);
  ///@}

  /**
   * The key of a vtkLight's information that holds the pattern (gobo) it projects into the
   * medium: a 2D vtkImageData of 1 to 4 components (unsigned char read as /255). A spot's
   * spans its cone, a directional light's tiles LightTextureWidth; a point light projects
   * none (one warning).
   */
  static vtkInformationObjectBaseKey* LIGHT_TEXTURE();
  ///@{
  /// Width in world units of a directional light's pattern; 0: the diagonal of the visible
  /// props' bounds. Default 0, range [0, 1e30].
  virtual void SetLightTextureWidth(double width);
  vtkGetMacro(LightTextureWidth, double);
  ///@}

  ///@{
  /// The processes that render one image together (pvbatch, pvserver under MPI), over which
  /// the pass reduces what it derives from the scene (docs/parallel.md). Default the global
  /// controller at construction; nullptr for processes rendering images of their own.
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// The most lights that scatter at once; beyond them, one warning.
  enum
  {
    MAXIMUM_NUMBER_OF_LIGHTS = 4
  };

  /// What the last frame did, filled by each Render (vtkScatteringFrameReport).
  vtkScatteringFrameReport* GetLastFrame() { return this->LastFrame; }
  /// Texture memory the pass holds now, in bytes.
  long long GetTextureMemoryBytes();

  /// The pass's or its medium's, whichever changed last.
  vtkMTimeType GetMTime() override;

  void Render(const vtkRenderState* s) override;
  /// Releases the GL objects in the context that made them, whichever window @p w VTK names
  /// (raw ones are abandoned where that context is gone); the pass also does it when that
  /// window is deleted or it renders in another, so no order of teardown touches a lost window.
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkScatteringPass();
  ~vtkScatteringPass() override;

  // The method's part: stages before the composite, and its part of the composite program.
#ifndef __VTK_WRAP__
  /// What a frame's stages need, in world units, computed once by Render.
  using FrameInput = pss::gl::FrameInput;
#endif
  /// The stages before the composite; false (after an error or warning) renders the frame
  /// without scattering.
  virtual bool PrepareScattering(const vtkRenderState* s, const FrameInput& frame) = 0;
  /// GLSL of the uniforms and of vec3 pssInScattered(vec3 origin, vec3 omega, float s), the
  /// in-scattered radiance along the pixel's ray (pssCompositeCommon.glsl).
  virtual std::string GetScatteredFractionSource() = 0;
  /// Preprocessor definitions ahead of every part of the composite program (none by default).
  virtual std::string GetCompositeDefines() { return std::string(); }
  /// Sets the uniforms of GetScatteredFractionSource() and binds its textures.
  virtual void SetScatteredFractionUniforms(vtkShaderProgram* program, const FrameInput& frame) = 0;
  /// Releases the textures bound by SetScatteredFractionUniforms.
  virtual void FinishComposite() {}
  /// The frame's ImageSampleDistance: the parameter's, unless the method chooses more.
  virtual int GetFrameSampleDistance(const FrameInput&) { return this->ImageSampleDistance; }
  /// A choice made by timing the first light's composite (Frame/MethodState.h); none here.
  struct CompositePlan;
  virtual bool GetCompositePlan(const FrameInput& frame, CompositePlan& plan);
  /// Writes the method's part of the last frame's report (its first light's).
  virtual void ReportFrame(vtkScatteringFrameReport*) {}
  /// What the method can do; a frame asking for more is drawn without it, with a warning.
  virtual bool SupportsPositionalLights() const { return false; }
  virtual bool SupportsHierarchySteps() const { return false; }
  virtual bool SupportsGradedVolumeShadows() const { return false; }

  /// Only the in-scattered light is written (OutputMode IN_SCATTERING or HIERARCHY_STEPS).
  bool ScatteringOnly() const { return this->OutputMode != OUTPUT_IMAGE; }
  /// The frame's volumes shadow by their transmittance: the method grades them, the medium's
  /// VolumeShadowMode asks for it, and the view is serial.
  bool GradesVolumeShadows() const;

  /// Sets @p member, calling Modified on a change: a NaN is refused with an error naming
  /// @p name, a value outside [@p min, @p max] clamped with a warning. Every setter uses it.
  template <typename T>
  void SetParameter(const char* name, T value, T min, T max, T& member);

  ///@{
  /// The current light's stage objects: what the method keeps for it between frames (made
  /// by NewMethodState on first use; Frame/MethodState.h), its shadow maps, its ray march
  /// (the stand-in for a light the method cannot scatter), its pattern's texture, and what
  /// they ask of the pass (context, BeginStage/EndStage, warnings once, errors).
  struct MethodState;
  virtual std::unique_ptr<MethodState> NewMethodState() const;
  MethodState* GetMethodState();
  MethodState* GetMethodStateOf(int index) const; ///< light @p index's, null if none yet
  pss::gl::ShadowMaps& GetShadowMaps();
  pss::gl::RayMarch& GetRayMarch();
  pss::gl::LightPatternTexture& GetLightPattern();
  pss::gl::StageHost& GetStageHost();
  ///@}

  vtkScatteringMedium* Medium;
  double MaxDistance = 0.0;
  double ScatteringScale = 2.0;
  int OutputMode = OUTPUT_IMAGE;
  int ImageSampleDistance = 1;
  bool Timing = false;
  double LightTextureWidth = 0.0;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkScatteringPass(const vtkScatteringPass&) = delete;
  void operator=(const vtkScatteringPass&) = delete;
  friend class vtkScatteringReadBack;
  /// The context, scene textures, lights' states, upsampling, timer and warnings; what the
  /// stage objects ask of the pass (Frame/PassHost.h).
  class Host;
  struct LightState;
  std::unique_ptr<Host> Internal;
  vtkScatteringFrameReport* LastFrame;
  int ReadSilhouettePixelCount();

  // A frame: the first light decides whether it scatters; the others add theirs.
  void ReportLastFrame(); ///< fills LastFrame, wherever Render ends
  bool MakeFrame(const vtkRenderState* s, vtkLight* light, int width, int height,
    int maxTextureSize, FrameInput& frame);
  void CompositeLight(const FrameInput& frame);
  void ScatterFurtherLights(
    const vtkRenderState* s, const std::vector<vtkLight*>& lights, int maxTextureSize);
};

#endif
