// What the prefiltered method keeps for one light between frames
// (vtkPrefilteredScatteringPass::LightStages). Internal to the passes; C++ only.
#ifndef pssPrefilteredLightStages_h
#define pssPrefilteredLightStages_h

#include "MinMax/MinMaxTrees.h"
#include "vtkPrefilteredScatteringPass.h"
#include "Rectified/RectifiedStages.h"

#include "ScatteringOracle.h"

#include <algorithm>
#include <vector>

namespace pss
{
namespace gl
{
class LightPatternTexture;
}
}

/**
 * One light's stage 2 (Prefiltered/Prefilter.cxx): the filtered-basis textures, each row's
 * Fourier prefix sums over the rectified shadow map, the quality they were made at, and the
 * adaptive quality's measurement of the map.
 */
struct vtkPrefilteredScatteringPass::LightStages : vtkRectifiedScatteringPass::RectifiedStages
{
  /// The adaptive mode's signals of the map stage 1 rendered (the shadow edges per row, the
  /// view's angle to the light axis).
  pss::SceneComplexity MeasureScene(
    pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, const FrameInput& frame);
  /// Stage 2 in @p regionCount regions (Sec. 5), empty texels at the reconstruction's
  /// @p depthOffset; @p pattern: the light's, with frame.Light.HasPattern() only.
  bool Prefilter(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps,
    pss::gl::LightPatternTexture& pattern, const FrameInput& frame, int regionCount,
    double depthOffset);

  pss::gl::ArrayTexture FilteredBasis; ///< RGBA x M/2 layers (3 M/2 + 1 patterned)
  pss::gl::StorageBuffer RowLines; ///< with a light pattern: each row's reference ray
  pss::gl::ComputeProgram PrefilterProgram;
  pss::gl::ComputeProgram MeasureEdgesProgram; ///< the adaptive quality's signal
  pss::gl::StorageBuffer RowEdges;

  int PatternChannels = 0; ///< 0: no pattern; 1 (grey) or 3
  /// In a density volume medium the composite reads the volumes' transmittance map in each
  /// segment's weight (pssFractionInMedium) and the prefilter grades nothing.
  bool TransmittanceInWeights = false;
  int Coefficients = 16;
  int StoragePrecision = 16;
  int AdaptiveLevel = QUALITY_BALANCED; ///< the adaptive quality's level, kept between frames
  double ShadowEdges = 0.0;
  pss::RefusedLevelChange Refused; ///< a change of level whose map disagreed
  /// The min-max march's trees, where Method draws or times it instead of the filtered basis
  /// (the timed choice at Accurate, pss::TimedAlternative::MinMaxMarch).
  double PlanTreesSeconds = 0.0;
  pss::gl::MinMaxTrees Trees;
  int BasisTextureUnit = -1; ///< bound by the composite, released by FinishRowComposite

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
