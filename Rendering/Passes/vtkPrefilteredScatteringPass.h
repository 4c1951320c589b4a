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

class vtkPrefilterSettings;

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
  /// Also forgets the timed choices (they are the context's).
  void ReleaseGraphicsResources(vtkWindow* w) override;

  enum Qualities
  {
    QUALITY_FAST = 0,
    QUALITY_BALANCED = 1,
    QUALITY_ACCURATE = 2,
    QUALITY_ADAPTIVE = 3,
    QUALITY_CUSTOM = 4
  };

  ///@{
  /**
   * Adaptive (the default): each time stages 1 and 2 run, Fast, Balanced or Accurate is chosen
   * from the rectified map's shadow edges and the light's angle to the view (docs/accuracy.md).
   * Fast: M 8, 8 bit, a 256x256 map; Balanced: M 16, 16 bit, the map from the screen;
   * Accurate: M 32, the reprojection. At Balanced and Accurate, for a directional light,
   * Adaptive also evaluates at most about 131,000 rays at Balanced and 262,000 at Accurate
   * (ImageSampleDistance at least pss::AdaptiveSampleDistance: 4 and 3 at 1920x1080), where
   * the depth-aware upsampling keeps the error (docs/accuracy.md, "Fewer rays"). Custom:
   * the settings SetSettings gave (which selects it).
   */
  virtual void SetQuality(int quality);
  vtkGetMacro(Quality, int);
  void SetQualityToAdaptive() { this->SetQuality(QUALITY_ADAPTIVE); }
  void SetQualityToFast() { this->SetQuality(QUALITY_FAST); }
  void SetQualityToBalanced() { this->SetQuality(QUALITY_BALANCED); }
  void SetQualityToAccurate() { this->SetQuality(QUALITY_ACCURATE); }
  void SetQualityToCustom() { this->SetQuality(QUALITY_CUSTOM); }
  ///@}

  ///@{
  /**
   * On (the default): in the adaptive quality, a spot or point light is ray-marched instead
   * (equi-angular, at pss::PositionalMarchSteps, at or below its level's error), and a
   * directional light at Accurate composites with the min-max march over the same rectified
   * map (vtkMinMaxScatteringPass's, at a smaller error than M 32), where that times at least
   * 1.1x faster (pss::TimedAlternativeFor). Both are timed once per view size, level and kind
   * of light, on the first light's composite of the first such frame (a plan, as FFTW makes;
   * docs/performance.md); not across the ranks of a Controller. Off: the prefiltered method
   * always.
   */
  vtkSetMacro(TimedMethodChoice, bool);
  vtkGetMacro(TimedMethodChoice, bool);
  vtkBooleanMacro(TimedMethodChoice, bool);
  ///@}
  ///@{
  /**
   * The tuning knobs (vtkPrefilterSettings: the rectified map, the Fourier basis and the
   * reconstruction), copied in and out, each value checked as the settings' setters check
   * it. SetSettings selects the Custom quality.
   */
  void SetSettings(vtkPrefilterSettings* settings);
  void GetSettings(vtkPrefilterSettings* settings);
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /// The same as the core's struct.
  void SetSettings(const pss::PrefilterSettings& settings);
  const pss::PrefilterSettings& GetSettings() const { return this->Settings; }
  ///@}
#endif

protected:
  vtkPrefilteredScatteringPass();
  ~vtkPrefilteredScatteringPass() override;

  const pss::RectifiedMapSettings& GetMapSettings() const override { return this->Settings; }
  bool SupportsGradedVolumeShadows() const override { return true; }
  MapQuality GetMapQuality() override;
  bool RefineMapQuality(const FrameInput& frame, MapQuality& quality, std::vector<float>& rowRays) override;
  bool ProcessRows(const FrameInput& frame) override;
  const char* RowStageName() override;
  std::string GetRowCompositeDefines() override;
  std::string GetRowCompositeSource() override;
  void SetRowCompositeUniforms(vtkShaderProgram* program, const FrameInput& frame) override;
  void FinishRowComposite() override;
  int GetFrameSampleDistance(const FrameInput& frame) override;
  pss::gl::LightMethod ChooseMethod(const FrameInput& frame) override;
  std::string RayMarchedBecause(const FrameInput& frame) const override;
  bool GetCompositePlan(const FrameInput& frame, CompositePlan& plan) override;

  /// Each light's stages 1 and 2 (Prefiltered/PrefilteredLightStages.h).
  struct LightStages;
  std::unique_ptr<MethodState> NewMethodState() const override;
  /// The first light's quality level, M, shadow edges and timed choice.
  void ReportFrame(vtkScatteringFrameReport* report) override;
  /// The current light's.
  LightStages& L();
  /// The first light's, null before a frame.
  const LightStages* FirstLight() const;

  int Quality = QUALITY_ADAPTIVE;
  bool TimedMethodChoice = true;
  /// The tuning knobs, their defaults written once (PrefilterSettings.h).
  pss::PrefilterSettings Settings;

private:
  vtkPrefilteredScatteringPass(const vtkPrefilteredScatteringPass&) = delete;
  void operator=(const vtkPrefilteredScatteringPass&) = delete;
  friend class vtkScatteringReadBack;
  /// The last frame's reconstruction (vtkScatteringReadBack::Reconstruction).
  pss::Reconstruction GetReconstruction() const;
  bool ReadFilteredBasis(pss::FilteredBasis& out);

  /// A preset's (the adaptive mode's level's) stage 1.
  static MapQuality LevelQuality(int preset);
  /// The adaptive mode's signals of the map stage 1 rendered.
  pss::SceneComplexity MeasureScene(const FrameInput& frame);
  /// Stage 2: the filtered-basis textures.
  bool Prefilter(const FrameInput& frame);
  /// The reconstruction for a perspective or a parallel camera (GetReconstruction).
  pss::Reconstruction ReconstructionFor(bool parallelCamera) const;

  /// The timed choices of this context: prefiltered over marched seconds, per view size,
  /// level and kind of light.
  struct MethodPlans;
  std::unique_ptr<MethodPlans> Plans;
};

#endif
