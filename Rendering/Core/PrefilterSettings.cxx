#include "PrefilterSettings.h"

#include "FourierBasis.h"

#include <sstream>

namespace pss
{

namespace
{

/// One number into [lo, hi]: a NaN keeps @p current's, with the messages the passes give.
template <typename T>
T Checked(const char* name, T value, T current, T lo, T hi, std::vector<SettingsProblem>& problems)
{
  std::ostringstream message;
  if (value != value)
  {
    message << name << " cannot be NaN: kept " << current;
    problems.push_back({ true, message.str() });
    return current;
  }
  if (value >= lo && value <= hi)
  {
    return value;
  }
  const T clamped = value < lo ? lo : hi;
  message << name << " " << value << " is outside [" << lo << ", " << hi << "]: clamped to "
          << clamped;
  problems.push_back({ false, message.str() });
  return clamped;
}

} // namespace

bool operator==(const RectifiedMapSettings& a, const RectifiedMapSettings& b)
{
  return a.ShadowMapSize[0] == b.ShadowMapSize[0] && a.ShadowMapSize[1] == b.ShadowMapSize[1] &&
    a.Rectification == b.Rectification && a.EpipoleDiscRadius == b.EpipoleDiscRadius &&
    a.EpipoleDiscSteps == b.EpipoleDiscSteps;
}

bool operator==(const FilteredBasisSettings& a, const FilteredBasisSettings& b)
{
  return a.Coefficients == b.Coefficients && a.StoragePrecision == b.StoragePrecision &&
    a.Regions == b.Regions && a.RingingSuppression == b.RingingSuppression &&
    a.DepthOffset == b.DepthOffset && a.LanczosSigma == b.LanczosSigma &&
    a.MaximumPieces == b.MaximumPieces;
}

bool operator==(const PrefilterSettings& a, const PrefilterSettings& b)
{
  return static_cast<const RectifiedMapSettings&>(a) == b &&
    static_cast<const FilteredBasisSettings&>(a) == b;
}

RectifiedMapSettings CheckSettings(const RectifiedMapSettings& requested,
  const RectifiedMapSettings& current, std::vector<SettingsProblem>& problems)
{
  using R = SettingsRanges;
  RectifiedMapSettings s = requested;
  s.ShadowMapSize[0] = Checked("ShadowMapSize[0]", requested.ShadowMapSize[0],
    current.ShadowMapSize[0], 0, R::MaximumShadowMapSize, problems);
  s.ShadowMapSize[1] = Checked("ShadowMapSize[1]", requested.ShadowMapSize[1],
    current.ShadowMapSize[1], 0, R::MaximumShadowMapSize, problems);
  s.Rectification = RectificationMode(Checked("Rectification", int(requested.Rectification),
    int(current.Rectification), int(RectificationMode::Auto), int(RectificationMode::Reprojection),
    problems));
  s.EpipoleDiscRadius = Checked("EpipoleDiscRadius", requested.EpipoleDiscRadius,
    current.EpipoleDiscRadius, 0.0, R::MaximumEpipoleDiscRadius, problems);
  s.EpipoleDiscSteps = Checked("EpipoleDiscSteps", requested.EpipoleDiscSteps,
    current.EpipoleDiscSteps, R::MinimumEpipoleDiscSteps, R::MaximumEpipoleDiscSteps, problems);
  return s;
}

FilteredBasisSettings CheckSettings(const FilteredBasisSettings& requested,
  const FilteredBasisSettings& current, std::vector<SettingsProblem>& problems)
{
  using R = SettingsRanges;
  FilteredBasisSettings s = requested;
  if (!IsSupportedCoefficientCount(requested.Coefficients))
  {
    problems.push_back({ true,
      "NumberOfCoefficients must be 8, 16, 32 or 64, not " + std::to_string(requested.Coefficients) });
    s.Coefficients = current.Coefficients;
  }
  const int bits = requested.StoragePrecision;
  if (bits != 8 && bits != 16 && bits != 32)
  {
    problems.push_back({ true, "StoragePrecision must be 8, 16 or 32 bits, not " + std::to_string(bits) });
    s.StoragePrecision = current.StoragePrecision;
  }
  s.Regions = Checked("NumberOfRegions", requested.Regions, current.Regions, 1, R::MaximumRegions, problems);
  s.DepthOffset = Checked("DepthOffset", requested.DepthOffset, current.DepthOffset, 0.0,
    R::MaximumDepthOffset, problems);
  s.MaximumPieces = Checked("MaximumPieces", requested.MaximumPieces, current.MaximumPieces, 1,
    R::MaximumPieces, problems);
  return s;
}

PrefilterSettings CheckSettings(const PrefilterSettings& requested,
  const PrefilterSettings& current, std::vector<SettingsProblem>& problems)
{
  PrefilterSettings s;
  static_cast<RectifiedMapSettings&>(s) = CheckSettings(
    static_cast<const RectifiedMapSettings&>(requested), current, problems);
  static_cast<FilteredBasisSettings&>(s) = CheckSettings(
    static_cast<const FilteredBasisSettings&>(requested), current, problems);
  return s;
}

PrefilterSettings PresetSettings(QualityLevel level, const RectifiedMapSettings& disc)
{
  const QualitySettings q = QualityLevelSettings(level);
  PrefilterSettings s;
  s.Coefficients = q.Coefficients;
  s.StoragePrecision = q.StoragePrecision;
  s.ShadowMapSize[0] = q.Columns;
  s.ShadowMapSize[1] = q.Rows;
  s.Rectification = q.Reprojection ? RectificationMode::Reprojection : RectificationMode::Auto;
  s.EpipoleDiscRadius = disc.EpipoleDiscRadius;
  s.EpipoleDiscSteps = disc.EpipoleDiscSteps;
  return s;
}

} // namespace pss
