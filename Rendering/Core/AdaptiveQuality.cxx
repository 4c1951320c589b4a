#include "AdaptiveQuality.h"

#include <algorithm>
#include <cmath>

namespace pss
{

QualitySettings QualityLevelSettings(QualityLevel level)
{
  QualitySettings s;
  switch (level)
  {
    case QualityLevel::Fast:
      s.Coefficients = 8;
      s.StoragePrecision = 8;
      s.Columns = 256;
      s.Rows = 256;
      break;
    case QualityLevel::Balanced:
      break;
    case QualityLevel::Accurate:
      // The reprojection: at equal columns it measured below the linear map on every scene
      // (docs/accuracy.md); the columns follow M (DefaultRectifiedColumns).
      s.Coefficients = 32;
      s.Reprojection = true;
      break;
  }
  return s;
}

QualityLevel ChooseQualityLevel(
  const SceneComplexity& scene, QualityLevel previous, const AdaptiveThresholds& t)
{
  // Leaving a level for a cheaper one takes the edges a margin below its threshold.
  const double accurate =
    t.AccurateEdges * (previous == QualityLevel::Accurate ? t.Hysteresis : 1.0);
  const double balanced =
    t.BalancedEdges * (previous != QualityLevel::Fast ? t.Hysteresis : 1.0);
  QualityLevel level = scene.ShadowEdges > accurate ? QualityLevel::Accurate
    : scene.ShadowEdges > balanced                  ? QualityLevel::Balanced
                                                    : QualityLevel::Fast;
  if (level == QualityLevel::Fast && scene.AngleToLightAxis < t.NearAxisAngle)
  {
    // The shafts converging on the epipole: Fast 0.38 of the shadow signal, Balanced 0.17.
    level = QualityLevel::Balanced;
  }
  return level;
}

QualityLevel SettleQualityLevel(QualityLevel current, QualityLevel wanted, QualityLevel wantedMapAsks)
{
  return wantedMapAsks == wanted ? wanted : std::max(current, wanted);
}

const char* QualityLevelName(QualityLevel level)
{
  return level == QualityLevel::Fast ? "Fast"
    : level == QualityLevel::Balanced ? "Balanced"
                                      : "Accurate";
}

long long AdaptiveRayBudget(QualityLevel level)
{
  return level == QualityLevel::Accurate ? 1LL << 18 : 1LL << 17;
}

int AdaptiveSampleDistance(QualityLevel level, bool positional, int width, int height)
{
  if (level == QualityLevel::Fast || positional)
  {
    return 1;
  }
  const long long w = std::max(width, 1), h = std::max(height, 1);
  const long long budget = AdaptiveRayBudget(level);
  int n = 1;
  while (n < 8 && ((w + n - 1) / n) * ((h + n - 1) / n) > budget)
  {
    ++n;
  }
  return n;
}

int PositionalMarchSteps(QualityLevel level, bool point)
{
  switch (level)
  {
    case QualityLevel::Fast:
      return 16;
    case QualityLevel::Balanced:
      return point ? 32 : 64;
    default:
      return point ? 48 : 128;
  }
}

TimedAlternative TimedAlternativeFor(QualityLevel level, bool positional, bool graded)
{
  if (positional)
  {
    return TimedAlternative::RayMarch;
  }
  // Balanced's map is the screen's (1024 columns): the min-max march over it is not below
  // Balanced's error on every bench scene (the scaffold's 0.59% against 0.48%), while over
  // Accurate's map it is below Accurate's.
  return level == QualityLevel::Accurate && !graded ? TimedAlternative::MinMaxMarch
                                                       : TimedAlternative::None;
}

bool MarchIsFaster(double prefilteredSeconds, double marchedSeconds)
{
  const auto measured = [](double t) { return std::isfinite(t) && t > 0.0; };
  return measured(prefilteredSeconds) && measured(marchedSeconds) &&
    marchedSeconds * PlanMargin < prefilteredSeconds;
}

} // namespace pss
