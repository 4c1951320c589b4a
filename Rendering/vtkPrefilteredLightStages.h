// What the prefiltered method keeps for one light between frames
// (vtkPrefilteredScatteringPass::LightStages). Internal to the passes; C++ only.
#ifndef vtkPrefilteredLightStages_h
#define vtkPrefilteredLightStages_h

#include "vtkPrefilteredScatteringPass.h"

#include "vtkScatteringGL.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include "Rectification.h"
#include "ScatteringOracle.h"

#include <algorithm>
#include <memory>
#include <vector>

/// One light's stages 1 and 2: their GL objects, the rectification they used, their cache key.
struct vtkPrefilteredScatteringPass::LightStages : vtkScatteringPass::MethodState
{
  vtkSmartPointer<vtkTextureObject> RectifiedShadowMap; ///< R32F, columns x rows (resampled)
  pss::gl::ArrayTexture FilteredBasis; ///< RGBA x M/2 layers (3 M/2 + 1 patterned)
  pss::gl::StorageBuffer RowRays;
  pss::gl::StorageBuffer RowLines; ///< with a light pattern: each row's reference ray
  vtkSmartPointer<vtkTextureObject> RowFormsTexture; ///< each row's reference form, rows x 1 RGBA32F
  pss::gl::ComputeProgram RectifyProgram;
  pss::gl::ComputeProgram RectifyPositionalProgram;
  pss::gl::ComputeProgram PrefilterProgram;
  pss::gl::ComputeProgram MeasureEdgesProgram; ///< the adaptive quality's signal
  pss::gl::StorageBuffer RowEdges;

  /// The light is ray-marched this frame (no compute shaders, or a light the method cannot
  /// scatter: RayMarchedBecause).
  bool RayMarched = false;
  std::unique_ptr<pss::Rectification> Rectification;
  std::vector<double> RowForms; ///< each row's 4 texel-distance numbers (TexelDistanceForm)
  bool Linear = false;
  bool Parallel = false;
  bool Positional = false;
  bool EpipoleDisc = false;
  int PatternChannels = 0; ///< 0: no pattern; 1 (grey) or 3
  int ShadowMapSize[2] = { 0, 0 };
  int Coefficients = 16;
  int StoragePrecision = 16;
  int AdaptiveLevel = PRESET_BALANCED; ///< the adaptive mode's level, kept between frames
  double ShadowEdges = 0.0;
  std::vector<double> PrefilterKey;
  int PrefilterCount = 0;
  // What the composite bound, released by FinishComposite.
  bool LightDepthBound = false;
  bool RowFormsBound = false;
  int BasisTextureUnit = -1;

  /// Stage 1 rendered the rectified map itself (linear, parallel): no resampling stage.
  bool RenderedDirectly() const { return !this->Positional && (this->Linear || this->Parallel); }
  /// 0: the reprojection, 1: linear (Sec. 6.1), 2: the parallel camera's, 3: positional (6.2).
  int RectificationKind() const
  {
    return this->Positional ? 3 : this->Parallel ? 2 : this->Linear ? 1 : 0;
  }
  void Release(bool contextCurrent) override;
  long long Bytes() const override;
};

/// The uniform int[4] of region starts (Sec. 5), padded with @p columns; returns the count.
inline int RegionStartUniform(int columns, int regions, int out[4])
{
  const std::vector<int> starts = pss::RegionStarts(columns, regions);
  std::fill(out, out + 4, columns);
  std::copy(starts.begin(), starts.end(), out);
  return int(starts.size()) - 1;
}

#endif
