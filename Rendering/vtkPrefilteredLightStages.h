// What the prefiltered method keeps for one light between frames
// (vtkPrefilteredScatteringPass::LightStages). Internal to the passes; C++ only.
#ifndef vtkPrefilteredLightStages_h
#define vtkPrefilteredLightStages_h

#include "vtkPrefilteredScatteringPass.h"
#include "vtkRectifiedStages.h"

#include "ScatteringOracle.h"

#include <algorithm>
#include <vector>

/// One light's stage 2: the filtered-basis textures and the quality they were made at.
struct vtkPrefilteredScatteringPass::LightStages : vtkRectifiedScatteringPass::RectifiedStages
{
  pss::gl::ArrayTexture FilteredBasis; ///< RGBA x M/2 layers (3 M/2 + 1 patterned)
  pss::gl::StorageBuffer RowLines; ///< with a light pattern: each row's reference ray
  pss::gl::ComputeProgram PrefilterProgram;
  pss::gl::ComputeProgram MeasureEdgesProgram; ///< the adaptive quality's signal
  pss::gl::StorageBuffer RowEdges;

  int PatternChannels = 0; ///< 0: no pattern; 1 (grey) or 3
  int Coefficients = 16;
  int StoragePrecision = 16;
  int AdaptiveLevel = QUALITY_BALANCED; ///< the adaptive quality's level, kept between frames
  double ShadowEdges = 0.0;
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
