/**
 * @file PrefilterSettings.h
 * @brief The tuning knobs of the methods over a rectified shadow map, with their defaults:
 * what a pass's Custom quality, the presets (PresetSettings), the CLI's expert flags and the
 * benchmark set as a whole. The min-max method has the rectified map's (RectifiedMapSettings),
 * the prefiltered method those and the filtered basis's (PrefilterSettings). Ranges and
 * meanings: vtkRectifiedMapSettings and vtkPrefilterSettings.
 */
#ifndef pss_PrefilterSettings_h
#define pss_PrefilterSettings_h

#include "AdaptiveQuality.h"
#include "RectificationSelection.h"

#include <string>
#include <vector>

namespace pss
{

/// The rectified shadow map (stage 1) and the composite's epipole disc: both methods over it.
struct RectifiedMapSettings
{
  int ShadowMapSize[2] = { 0, 0 }; ///< columns, rows; 0: from the screen
  RectificationMode Rectification = RectificationMode::Auto;
  double EpipoleDiscRadius = 4.0; ///< degrees
  int EpipoleDiscSteps = 64;
};

/// The Fourier basis (stage 2, the filtered-basis texture) and the reconstruction (the
/// composite): the prefiltered method's only.
struct FilteredBasisSettings
{
  int Coefficients = 16;     ///< M
  int StoragePrecision = 16; ///< bits per filtered-basis value
  int Regions = 1;
  bool RingingSuppression = false;
  double DepthOffset = 0.375; ///< in 1/M of the rectified depth range
  bool LanczosSigma = true;
  int MaximumPieces = 8;
};

/// Every knob of the prefiltered method.
struct PrefilterSettings
  : RectifiedMapSettings
  , FilteredBasisSettings
{
};

bool operator==(const RectifiedMapSettings& a, const RectifiedMapSettings& b);
bool operator==(const FilteredBasisSettings& a, const FilteredBasisSettings& b);
bool operator==(const PrefilterSettings& a, const PrefilterSettings& b);
inline bool operator!=(const RectifiedMapSettings& a, const RectifiedMapSettings& b)
{
  return !(a == b);
}
inline bool operator!=(const FilteredBasisSettings& a, const FilteredBasisSettings& b)
{
  return !(a == b);
}
inline bool operator!=(const PrefilterSettings& a, const PrefilterSettings& b)
{
  return !(a == b);
}

/// The ranges CheckSettings keeps the numbers in (M and the precision take the listed values).
struct SettingsRanges
{
  static constexpr int MaximumShadowMapSize = 8192; ///< each of columns and rows
  static constexpr double MaximumEpipoleDiscRadius = 20.0;
  static constexpr int MinimumEpipoleDiscSteps = 8;
  static constexpr int MaximumEpipoleDiscSteps = 1024;
  static constexpr int MaximumRegions = 3;
  static constexpr double MaximumDepthOffset = 2.0;
  static constexpr int MaximumPieces = 16;
};

/// What CheckSettings did to one value: refused it (an error; the current value kept) or
/// clamped it into its range (a warning).
struct SettingsProblem
{
  bool Refused;
  std::string Message;
};

///@{
/**
 * @p requested as the pass can run it, starting from @p current: a NaN, an M other than 8, 16,
 * 32 or 64 and a precision other than 8, 16 or 32 bits are refused (@p current's kept); a
 * number outside SettingsRanges is clamped. Each appends one message to @p problems.
 */
RectifiedMapSettings CheckSettings(const RectifiedMapSettings& requested,
  const RectifiedMapSettings& current, std::vector<SettingsProblem>& problems);
FilteredBasisSettings CheckSettings(const FilteredBasisSettings& requested,
  const FilteredBasisSettings& current, std::vector<SettingsProblem>& problems);
PrefilterSettings CheckSettings(const PrefilterSettings& requested,
  const PrefilterSettings& current, std::vector<SettingsProblem>& problems);
///@}

/// A preset's settings (the adaptive mode's levels, QualityLevelSettings) with the default
/// reconstruction; the epipole disc is @p disc's.
PrefilterSettings PresetSettings(
  QualityLevel level, const RectifiedMapSettings& disc = RectifiedMapSettings());

} // namespace pss

#endif
