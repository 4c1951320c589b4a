/**
 * @file PrefilterSettings.h
 * @brief The prefiltered method's tuning knobs in one place, with their defaults: what the
 * pass's Custom quality, the presets (PresetSettings), the CLI's expert flags and the benchmark
 * set as a whole. Ranges and meanings: vtkPrefilteredScatteringPass and
 * vtkRectifiedScatteringPass (the min-max method reads the rectified map's part).
 */
#ifndef pss_PrefilterSettings_h
#define pss_PrefilterSettings_h

#include "AdaptiveQuality.h"
#include "RectificationSelection.h"

namespace pss
{

struct PrefilterSettings
{
  // The rectified shadow map (stage 1), for both methods over it.
  int ShadowMapSize[2] = { 0, 0 }; ///< columns, rows; 0: from the screen
  RectificationMode Rectification = RectificationMode::Auto;
  double EpipoleDiscRadius = 4.0; ///< degrees
  int EpipoleDiscSteps = 64;
  // The Fourier basis (stage 2) and the reconstruction (the composite).
  int Coefficients = 16;    ///< M
  int StoragePrecision = 16; ///< bits per filtered-basis value
  int Regions = 1;
  bool RingingSuppression = false;
  double DepthOffset = 0.375; ///< in 1/M of the rectified depth range
  bool LanczosSigma = true;
  int MaximumPieces = 8;
};

/// A preset's settings (the adaptive mode's levels, QualityLevelSettings) with the default
/// reconstruction; the epipole disc is @p disc's.
PrefilterSettings PresetSettings(QualityLevel level, const PrefilterSettings& disc = PrefilterSettings());

} // namespace pss

#endif
