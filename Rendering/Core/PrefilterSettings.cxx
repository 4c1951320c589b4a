#include "PrefilterSettings.h"

namespace pss
{

PrefilterSettings PresetSettings(QualityLevel level, const PrefilterSettings& disc)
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
