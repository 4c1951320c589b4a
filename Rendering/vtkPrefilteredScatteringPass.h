/**
 * @class   vtkPrefilteredScatteringPass
 * @brief   God rays in constant time per pixel: prefiltered single scattering (Klehm, Seidel,
 *          Eisemann, I3D 2014) for a directional, spot or point light.
 *
 * Each frame, after its delegate rendered the scene (vtkScatteringPass):
 *  1. the *rectified shadow map* (Sec. 3.2): rows are epipolar slices, columns run along the
 *     view rays from the eye outwards, depth is a function of a view ray's angle to the light.
 *     With the linear rectification (Sec. 6.1) the shadow map is rendered directly through its
 *     matrix (vtkLightDepthMap, depth clamped); with the reprojection, a standard shadow map is
 *     resampled by a compute pass. Rectification chooses (Auto: linear where it is sound);
 *  2. a compute pass, one invocation per row and region, *prefilters* it (Sec. 4.1, 5): the
 *     Fourier basis of each texel's depth, weighted by the transmittance with the slice's
 *     Delta_opt, summed into normalised prefix sums, the *filtered-basis textures*;
 *  3. the composite evaluates, per pixel, the *ray coefficients* a_k, fetches the filtered
 *     basis at the first hit, and takes one dot product per region (Sec. 4.2, 5).
 * Stages 1 and 2 are skipped when light, geometry, camera and parameters are unchanged.
 *
 * A spot or point light (Sec. 6.2) is rectified around its position
 * (pss::PositionalRectification): its cube-face shadow maps are resampled into the rectified
 * map, and the composite factors the visibility out of the exact unshadowed in-scattering
 * (the falloff and phase vary along the ray) in 8 pieces of the lit part of each ray. A
 * parallel camera's view of a positional light is ray-marched.
 *
 * The formulas are those of the GPU-free core (Rendering/Core), which the tests compare with
 * the GPU's textures texel by texel.
 *
 * @sa vtkRayMarchedScatteringPass (the reference) vtkScatteringPass (medium parameters)
 */
#ifndef vtkPrefilteredScatteringPass_h
#define vtkPrefilteredScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkScatteringPass.h"

#include <memory> // for std::unique_ptr

#ifndef __VTK_WRAP__
namespace pss
{
class Rectification;
struct EpipolarFrame;
struct FilteredBasis;
struct ReprojectionBounds;
struct Reconstruction;
struct RectifiedShadowMap;
struct SceneComplexity;
namespace gl
{
class ArrayTexture;
class ComputeProgram;
class StorageBuffer;
}
}
#endif


class PSSRENDERINGSCATTERING_EXPORT vtkPrefilteredScatteringPass : public vtkScatteringPass
{
public:
  static vtkPrefilteredScatteringPass* New();
  vtkTypeMacro(vtkPrefilteredScatteringPass, vtkScatteringPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum QualityModes
  {
    QUALITY_FIXED = 0,
    QUALITY_ADAPTIVE = 1
  };

  ///@{
  /**
   * Adaptive (the default): each time stages 1 and 2 run, one of the presets' settings is
   * chosen from the shadow edges of the rectified map and the light's angle to the view
   * (pss::ChooseQualityLevel; docs/accuracy.md). Fixed: the parameters as set.
   */
  virtual void SetQualityMode(int mode);
  vtkGetMacro(QualityMode, int);
  void SetQualityModeToFixed() { this->SetQualityMode(QUALITY_FIXED); }
  void SetQualityModeToAdaptive() { this->SetQualityMode(QUALITY_ADAPTIVE); }
  ///@}

  /// The preset the adaptive mode chose for the last frame (PRESET_FAST, PRESET_BALANCED or
  /// PRESET_ACCURATE), or -1 in Fixed mode.
  int GetLastFrameQualityLevel() const;
  /// M the last frame used (NumberOfCoefficients, or the adaptive mode's choice).
  int GetLastFrameCoefficients() const;
  /// The adaptive mode's signal of the last frame: shadow edges per rectified row
  /// (pss::RowShadowEdges, transmittance-weighted), measured on the map it rendered first.
  double GetLastFrameShadowEdges() const;

  ///@{
  /**
   * M, the Fourier frequencies: 8, 16, 32 or 64 (2M values per texel). More is sharper
   * shadows at more memory and prefilter time. Default 16, the paper's; other values are
   * refused with an error.
   */
  void SetNumberOfCoefficients(int m);
  vtkGetMacro(NumberOfCoefficients, int);
  ///@}

  ///@{
  /**
   * Rectified shadow map size: columns along the view rays, rows (epipolar slices). 0 derives
   * it from the screen (Sec. 5; pss::DefaultRectifiedColumns). Default (0, 0), range
   * [0, 8192] each, at most the largest texture the OpenGL makes (with a warning).
   */
  void SetShadowMapSize(int columns, int rows);
  void SetShadowMapSize(const int size[2]) { this->SetShadowMapSize(size[0], size[1]); }
  vtkGetVector2Macro(ShadowMapSize, int);
  ///@}

  ///@{
  /**
   * Bits per stored filtered-basis value: 8 or 16 (signed normalised) or 32 (float); the sums
   * are accumulated in fp32. Default 16; other values are refused with an error.
   */
  void SetStoragePrecision(int bits);
  vtkGetMacro(StoragePrecision, int);
  ///@}

  ///@{
  /// Independent regions per row (Sec. 5), each restarting the prefix sum: one more lookup
  /// per region. Default 1, range [1, 3].
  virtual void SetNumberOfRegions(int regions);
  vtkGetMacro(NumberOfRegions, int);
  ///@}

  ///@{
  /// Ringing suppression (Sec. 4.2): 1.04 (V - 0.5) + 0.52 before the clamp; hides the ripple
  /// at small M but biases the result (docs/accuracy.md). Default off.
  vtkSetMacro(RingingSuppression, bool);
  vtkGetMacro(RingingSuppression, bool);
  vtkBooleanMacro(RingingSuppression, bool);
  ///@}

  enum RectificationModes
  {
    RECTIFICATION_AUTO = 0,
    RECTIFICATION_LINEAR = 1,
    RECTIFICATION_REPROJECTION = 2
  };

  ///@{
  /**
   * Auto (the default) renders the map rectified through the linear matrix (Sec. 6.1) while
   * every view ray stays clear of the light's axis, and resamples a standard map
   * (reprojection, Sec. 3.2) otherwise (pss::SelectRectification); Linear, Reprojection force one.
   */
  virtual void SetRectification(int mode);
  vtkGetMacro(Rectification, int);
  void SetRectificationToAuto() { this->SetRectification(RECTIFICATION_AUTO); }
  void SetRectificationToLinear() { this->SetRectification(RECTIFICATION_LINEAR); }
  void SetRectificationToReprojection() { this->SetRectification(RECTIFICATION_REPROJECTION); }
  ///@}

  ///@{
  /**
   * Annen et al.'s depth offset (Sec. 4.2), in units of 1/M of the rectified depth range: the
   * ray's depth moves towards the light before its coefficients are taken, so that a ray's own
   * surface does not shadow it (docs/accuracy.md). Default 0.375, range [0, 2].
   */
  virtual void SetDepthOffset(double offset);
  vtkGetMacro(DepthOffset, double);
  ///@}

  ///@{
  /**
   * Lanczos' sigma factors on the ray coefficients (pss::LanczosSigma; not in the paper): the
   * series' 9% overshoot falls to 1.2% for a shadow edge about twice as soft. A parallel
   * camera takes ringing suppression instead (GetReconstruction). Default on.
   */
  vtkSetMacro(LanczosSigma, bool);
  vtkGetMacro(LanczosSigma, bool);
  vtkBooleanMacro(LanczosSigma, bool);
  ///@}

  ///@{
  /**
   * The most pieces a view ray is evaluated in where its transmittance differs from its row's
   * reference ray's (pss::Reconstruction; a thick medium needs them, docs/accuracy.md); one
   * lookup each. Not used with several regions or a parallel camera. Default 8, range [1, 16].
   */
  virtual void SetMaximumPieces(int pieces);
  vtkGetMacro(MaximumPieces, int);
  ///@}

#ifndef __VTK_WRAP__
  /**
   * The reconstruction of the last frame, as the core's oracle takes it: these parameters
   * for a perspective camera; a parallel camera's frames take the paper's: ringing
   * suppression where RingingSuppression or LanczosSigma is on (the default), neither
   * Lanczos' factors nor the depth offset (which measured worse there), and one lookup (its
   * rays share their row's weights).
   */
  pss::Reconstruction GetReconstruction() const;
#endif

  ///@{
  /**
   * Radius in degrees of the disc around the epipole and anti-epipole where the composite
   * ray-marches the standard shadow map (the reprojection collapses there; EpipoleDisc.h).
   * Compiled out where the light's axis is off screen. 0: off. Default 4, range [0, 20].
   */
  virtual void SetEpipoleDiscRadius(double degrees);
  vtkGetMacro(EpipoleDiscRadius, double);
  ///@}

  ///@{
  /**
   * Ray-marching steps per view ray inside the epipole disc (SetEpipoleDiscRadius). Default
   * 64, range [8, 1024].
   */
  virtual void SetEpipoleDiscSteps(int steps);
  vtkGetMacro(EpipoleDiscSteps, int);
  ///@}

  enum Presets
  {
    PRESET_FAST = 0,
    PRESET_BALANCED = 1,
    PRESET_ACCURATE = 2
  };

  /**
   * Sets the quality parameters to a preset (docs/performance.md, "Presets";
   * pss::QualityLevelSettings) and QualityMode to Fixed. Fast: M 8, 8 bit, a 256x256 map;
   * Balanced: M 16, 16 bit, the map from the screen; Accurate: M 32, 16 bit, the reprojection.
   * Each resets the reconstruction to its defaults and leaves the medium as it is.
   */
  void ApplyPreset(int preset);

  // The last frame's results below are its first light's.
  /// True if the last frame used the linear rectification.
  bool GetLastFrameLinear() const;
  /**
   * True if the last frame's camera had parallel projection: its rays are parallel, the
   * epipolar slices parallel planes, and the shadow map is rendered rectified through one
   * affine matrix whatever Rectification says (pss::ParallelRectification).
   */
  bool GetLastFrameParallel() const;
  /// True if the last frame's composite ray-marched a disc around the epipole or the
  /// anti-epipole (SetEpipoleDiscRadius): the light's axis was within its radius of the view.
  bool GetLastFrameEpipoleDisc() const;
  /// True if the last frame's light was positional (spot or point): the rectification around
  /// its position (pss::PositionalRectification, Sec. 6.2), resampled from its cube faces.
  bool GetLastFramePositional() const;

  /// Size of the rectified shadow map the last frame used (columns, rows).
  int* GetLastShadowMapSize() VTK_SIZEHINT(2);
  /// Times stages 1 and 2 ran (they are skipped when nothing changed).
  int GetPrefilterCount() const;

  /**
   * True if the last frame's light was ray marched: because this OpenGL has no compute
   * shaders (below 4.3, or PSS_SIMULATE_GL_VERSION lowers it), or because the method cannot
   * scatter that light (a positional light seen by a parallel camera; for the min-max method,
   * positional and patterned lights). The pass says so once and ray-marches that light as
   * vtkRayMarchedScatteringPass does at its defaults.
   */
  bool GetLastFrameRayMarched() const;

#ifndef __VTK_WRAP__
  ///@{
  /**
   * For tests, with the render window's context current, after a frame: the rectification
   * of the last frame, each row's reference-ray texel distances (Sec. 4.1) as the 4 numbers
   * of pss::Rectification::TexelDistanceForm per row, and the GPU's rectified shadow map and
   * filtered-basis textures read back into the core's types.
   */
  const pss::Rectification* GetLastRectification() const;
  const std::vector<double>& GetRowTexelDistanceForms() const;
  bool ReadRectifiedShadowMap(pss::RectifiedShadowMap& out);
  bool ReadFilteredBasis(pss::FilteredBasis& out);
  ///@}
#endif

protected:
  vtkPrefilteredScatteringPass();
  ~vtkPrefilteredScatteringPass() override;

  bool PrepareScattering(const vtkRenderState* s, const FrameInput& frame) override;
  ///@{
  /**
   * For a method over the same rectified shadow map (vtkMinMaxScatteringPass): stage 2 on the
   * map (the prefilter here) and its stage's name; the composite's shared part
   * (pssRectifiedRay.glsl, with the epipole disc where the frame needs it) and its uniforms
   * (the rectification, the row forms, the disc); why a light is ray-marched instead (empty:
   * it is not).
   */
  virtual bool ProcessRows(const FrameInput& frame) { return this->Prefilter(frame); }
  virtual const char* RowStageName() const { return "prefilter"; }
  std::string GetRectifiedRaySource();
  void SetRectifiedRayUniforms(vtkShaderProgram* program, const FrameInput& frame);
  virtual std::string RayMarchedBecause(const FrameInput& frame) const;
  /// The rectified shadow map stage 2 reads (R32F or the linear depth texture).
  vtkTextureObject* GetRectifiedShadowMap();
  ///@}
  std::string GetCompositeDefines() override;
  std::string GetScatteredFractionSource() override;
  void SetScatteredFractionUniforms(vtkShaderProgram* program, const FrameInput& frame) override;
  void FinishComposite() override;
  bool SupportsPositionalLights() const override { return true; }

  /// Each light's stages 1 and 2 (vtkPrefilteredLightStages.h).
  struct LightStages;
  std::unique_ptr<MethodState> NewMethodState() const override;
  /// The current light's.
  LightStages& L();
  /// The first light's, null before a frame.
  const LightStages* FirstLight() const;

  int NumberOfCoefficients = 16;
  int ShadowMapSize[2] = { 0, 0 };
  int StoragePrecision = 16;
  int NumberOfRegions = 1;
  bool RingingSuppression = false;
  int Rectification = RECTIFICATION_AUTO;
  double DepthOffset = 0.375;
  bool LanczosSigma = true;
  int MaximumPieces = 8;
  double EpipoleDiscRadius = 4.0;
  int EpipoleDiscSteps = 64;
  int QualityMode = QUALITY_ADAPTIVE;

private:
  vtkPrefilteredScatteringPass(const vtkPrefilteredScatteringPass&) = delete;
  void operator=(const vtkPrefilteredScatteringPass&) = delete;

  /// The parameters one frame's stages use: the pass's (Fixed) or a preset's (Adaptive).
  struct FrameQuality
  {
    int Coefficients;
    int StoragePrecision;
    int Columns; ///< 0: from the screen
    int Rows;
    int Rectification;
  };
  FrameQuality FixedQuality() const;
  static FrameQuality LevelQuality(int preset);
  /// Stage 1 at these settings: the rectification, its row forms (@p rowRays) and the map.
  bool RenderRectifiedMap(const FrameInput& frame, const FrameQuality& quality, std::vector<float>& rowRays);
  /// Stage 1 around a positional light (Sec. 6.2).
  bool RenderPositionalMap(const FrameInput& frame, const FrameQuality& quality, std::vector<float>& rowRays);
  /// The adaptive mode's signals of the map stage 1 rendered.
  pss::SceneComplexity MeasureScene(const FrameInput& frame, const std::vector<float>& rowRays);
  bool Rectify(const FrameInput& frame);
  bool RectifyPositional(const FrameInput& frame);
  void AllocateRectifiedShadowMap(int columns, int rows);
  /// Each row's reference-ray texel distances (RowForms), as the prefilter's buffer, uploaded
  /// to it (RowRays).
  std::vector<float> MakeRowForms(const pss::Rectification& rect, int columns, int rows);
  /// Makes the row forms' texture and runs stage 2.
  bool FinishPrefilter(const FrameInput& frame, const std::vector<float>& rowRays);
  static void SetSliceUniforms(vtkShaderProgram* program, const pss::EpipolarFrame& frame,
    const pss::ReprojectionBounds& bounds, double margin);
  bool Prefilter(const FrameInput& frame);
  /// The reconstruction for a perspective or a parallel camera (GetReconstruction).
  pss::Reconstruction ReconstructionFor(bool parallelCamera) const;
  /// The light is ray-marched (LightStages::RayMarched): the ray march at its defaults.
  static RayMarchSettings StandInRayMarch() { return RayMarchSettings(); }
};

#endif
