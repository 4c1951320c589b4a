/**
 * @class   vtkScatteringFrameReport
 * @brief   What a scattering pass did in its last frame: read it back, never set it.
 *
 * vtkScatteringPass::GetLastFrame() returns the pass's report, filled at the end of each
 * Render: whether the frame scattered and how many lights, the medium it used, the method its
 * first light was drawn with and why, and each stage's time when the pass's Timing is on.
 * What a method does not have reads as its default (false, 0; QualityLevel -1).
 *
 * @sa vtkScatteringPass vtkPrefilteredScatteringPass
 */
#ifndef vtkScatteringFrameReport_h
#define vtkScatteringFrameReport_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for the stages' names
#include <vector> // for the stages

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringFrameReport : public vtkObject
{
public:
  static vtkScatteringFrameReport* New();
  vtkTypeMacro(vtkScatteringFrameReport, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True if the frame added scattering (false: it only copied the scene).
  vtkGetMacro(Scattered, bool);
  /// Lights the frame scattered (0 to vtkScatteringPass::MAXIMUM_NUMBER_OF_LIGHTS).
  vtkGetMacro(LightCount, int);
  /// sigma_t per world unit the frame used (either extinction mode); 0 without scattering.
  vtkGetMacro(EffectiveExtinction, double);
  /// The height fog's scale height in world units the frame used (the medium's, or the one
  /// derived from the props' bounds); 0 for a homogeneous medium.
  vtkGetMacro(ScaleHeight, double);
  /// The ImageSampleDistance the first light used (the method may choose more).
  vtkGetMacro(ImageSampleDistance, int);

  ///@{
  /**
   * The first light over the rectified map (prefiltered and min-max passes): ray-marched
   * instead (a light or frame the method cannot scatter, or the timed choice); the
   * rectification's kind (linear, parallel camera, positional light; else the
   * reprojection); the epipole's disc ray-marched; the light's shadow map size; how many
   * times its prefilter has run (the cache's count).
   */
  vtkGetMacro(RayMarched, bool);
  vtkGetMacro(Linear, bool);
  vtkGetMacro(Parallel, bool);
  vtkGetMacro(Positional, bool);
  vtkGetMacro(EpipoleDisc, bool);
  vtkGetVector2Macro(ShadowMapSize, int);
  vtkGetMacro(PrefilterCount, int);
  ///@}

  ///@{
  /**
   * The prefiltered pass's first light: the adaptive quality's level (QUALITY_FAST, _BALANCED
   * or _ACCURATE; -1 unless Quality is adaptive), the Fourier coefficients M used, the shadow
   * edges per rectified row measured, the min-max march kept by the timed choice, and that
   * choice's measured speed-up of the kept method over the prefiltered one with the march steps
   * it timed (0 where no choice was timed).
   */
  vtkGetMacro(QualityLevel, int);
  vtkGetMacro(Coefficients, int);
  vtkGetMacro(ShadowEdges, double);
  vtkGetMacro(MinMax, bool);
  vtkGetMacro(MarchSpeedup, double);
  vtkGetMacro(TimedMarchSteps, int);
  ///@}

  ///@{
  /**
   * The stages timed (with the pass's Timing on): names ("scene", "shadow map",
   * "rectification", "prefilter", "composite"; a further light's prefixed "light 2 "),
   * milliseconds, and whether the timer queries or the wall clock measured them (llvmpipe's
   * queries read 0). An index out of range reads 0 (nullptr for a name).
   */
  int GetNumberOfStages() const { return static_cast<int>(this->Stages.size()); }
  const char* GetStageName(int i) const;
  double GetStageMilliseconds(int i) const;
  double GetStageWallMilliseconds(int i) const;
  double GetStageQueryMilliseconds(int i) const;
  const char* GetStageTimerKind() const { return this->StageTimerKind.c_str(); }
  ///@}

protected:
  vtkScatteringFrameReport() = default;
  ~vtkScatteringFrameReport() override = default;

private:
  vtkScatteringFrameReport(const vtkScatteringFrameReport&) = delete;
  void operator=(const vtkScatteringFrameReport&) = delete;
  // The passes write it, at the end of each frame.
  friend class vtkScatteringPass;
  friend class vtkRectifiedScatteringPass;
  friend class vtkPrefilteredScatteringPass;
  /// Back to what a frame that did nothing reports.
  void Clear();

  struct Stage
  {
    std::string Name;
    double Milliseconds, WallMilliseconds, QueryMilliseconds;
  };
  bool Scattered = false;
  int LightCount = 0;
  double EffectiveExtinction = 0.0;
  double ScaleHeight = 0.0;
  int ImageSampleDistance = 1;
  bool RayMarched = false;
  bool Linear = false;
  bool Parallel = false;
  bool Positional = false;
  bool EpipoleDisc = false;
  int ShadowMapSize[2] = { 0, 0 };
  int PrefilterCount = 0;
  int QualityLevel = -1;
  int Coefficients = 0;
  double ShadowEdges = 0.0;
  bool MinMax = false;
  double MarchSpeedup = 0.0;
  int TimedMarchSteps = 0;
  std::vector<Stage> Stages;
  std::string StageTimerKind;
};

#endif
