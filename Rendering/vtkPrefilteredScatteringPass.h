/**
 * @class   vtkPrefilteredScatteringPass
 * @brief   God rays in constant time per pixel: prefiltered single scattering (Klehm, Seidel,
 *          Eisemann, I3D 2014) for a directional, spot or point light.
 *
 * Each frame, after its delegate rendered the scene (vtkScatteringPass), for each light:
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
 * @sa vtkRectifiedScatteringPass (stage 1) vtkRayMarchedScatteringPass (the reference)
 */
#ifndef vtkPrefilteredScatteringPass_h
#define vtkPrefilteredScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkRectifiedScatteringPass.h"

#include <memory> // for std::unique_ptr

#ifndef __VTK_WRAP__
namespace pss
{
struct FilteredBasis;
struct Reconstruction;
struct SceneComplexity;
}
#endif

class PSSRENDERINGSCATTERING_EXPORT vtkPrefilteredScatteringPass : public vtkRectifiedScatteringPass
{
public:
  static vtkPrefilteredScatteringPass* New();
  vtkTypeMacro(vtkPrefilteredScatteringPass, vtkRectifiedScatteringPass);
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
  int GetNumberOfCoefficients() const { return this->Settings.Coefficients; }
  ///@}

  ///@{
  /**
   * Bits per stored filtered-basis value: 8 or 16 (signed normalised) or 32 (float); the sums
   * are accumulated in fp32. Default 16; other values are refused with an error.
   */
  void SetStoragePrecision(int bits);
  int GetStoragePrecision() const { return this->Settings.StoragePrecision; }
  ///@}

  ///@{
  /// Independent regions per row (Sec. 5), each restarting the prefix sum: one more lookup
  /// per region. Default 1, range [1, 3].
  virtual void SetNumberOfRegions(int regions);
  int GetNumberOfRegions() const { return this->Settings.Regions; }
  ///@}

  ///@{
  /// Ringing suppression (Sec. 4.2): 1.04 (V - 0.5) + 0.52 before the clamp; hides the ripple
  /// at small M but biases the result (docs/accuracy.md). Default off.
  void SetRingingSuppression(bool on);
  bool GetRingingSuppression() const { return this->Settings.RingingSuppression; }
  void RingingSuppressionOn() { this->SetRingingSuppression(true); }
  void RingingSuppressionOff() { this->SetRingingSuppression(false); }
  ///@}

  ///@{
  /**
   * Annen et al.'s depth offset (Sec. 4.2), in units of 1/M of the rectified depth range: the
   * ray's depth moves towards the light before its coefficients are taken, so that a ray's own
   * surface does not shadow it (docs/accuracy.md). Default 0.375, range [0, 2].
   */
  virtual void SetDepthOffset(double offset);
  double GetDepthOffset() const { return this->Settings.DepthOffset; }
  ///@}

  ///@{
  /**
   * Lanczos' sigma factors on the ray coefficients (pss::LanczosSigma; not in the paper): the
   * series' 9% overshoot falls to 1.2% for a shadow edge about twice as soft. A parallel
   * camera takes ringing suppression instead (GetReconstruction). Default on.
   */
  void SetLanczosSigma(bool on);
  bool GetLanczosSigma() const { return this->Settings.LanczosSigma; }
  void LanczosSigmaOn() { this->SetLanczosSigma(true); }
  void LanczosSigmaOff() { this->SetLanczosSigma(false); }
  ///@}

  ///@{
  /**
   * The most pieces a view ray is evaluated in where its transmittance differs from its row's
   * reference ray's (pss::Reconstruction; a thick medium needs them, docs/accuracy.md); one
   * lookup each. Not used with several regions or a parallel camera. Default 8, range [1, 16].
   */
  virtual void SetMaximumPieces(int pieces);
  int GetMaximumPieces() const { return this->Settings.MaximumPieces; }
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

#ifndef __VTK_WRAP__
  /// Every knob of pss::PrefilterSettings, and QualityMode to Fixed (as ApplyPreset does).
  void SetSettings(const pss::PrefilterSettings& settings) override;
  /// For tests, with the context current after a frame: the GPU's filtered-basis textures
  /// read back into the core's type.
  bool ReadFilteredBasis(pss::FilteredBasis& out);
#endif

protected:
  vtkPrefilteredScatteringPass();
  ~vtkPrefilteredScatteringPass() override;

  MapQuality GetMapQuality() override;
  bool RefineMapQuality(const FrameInput& frame, MapQuality& quality, std::vector<float>& rowRays) override;
  bool ProcessRows(const FrameInput& frame) override { return this->Prefilter(frame); }
  const char* RowStageName() const override { return "prefilter"; }
  std::string GetRowCompositeDefines() override;
  std::string GetRowCompositeSource() override;
  void SetRowCompositeUniforms(vtkShaderProgram* program, const FrameInput& frame) override;
  void FinishRowComposite() override;

  /// Each light's stages 1 and 2 (vtkPrefilteredLightStages.h).
  struct LightStages;
  std::unique_ptr<MethodState> NewMethodState() const override;
  /// The current light's.
  LightStages& L();
  /// The first light's, null before a frame.
  const LightStages* FirstLight() const;

  int QualityMode = QUALITY_ADAPTIVE;

private:
  vtkPrefilteredScatteringPass(const vtkPrefilteredScatteringPass&) = delete;
  void operator=(const vtkPrefilteredScatteringPass&) = delete;

  /// A preset's (the adaptive mode's level's) stage 1.
  static MapQuality LevelQuality(int preset);
  /// The adaptive mode's signals of the map stage 1 rendered.
  pss::SceneComplexity MeasureScene(const FrameInput& frame, const std::vector<float>& rowRays);
  /// Stage 2: the filtered-basis textures.
  bool Prefilter(const FrameInput& frame);
  /// The reconstruction for a perspective or a parallel camera (GetReconstruction).
  pss::Reconstruction ReconstructionFor(bool parallelCamera) const;
};

#endif
