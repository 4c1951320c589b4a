// The tuning knobs' defaults and the presets as settings (PrefilterSettings.h).
#include "PrefilterSettings.h"

#include <gtest/gtest.h>

TEST(PrefilterSettings, DefaultsAreBalancedWithTheMeasuredReconstruction)
{
  const pss::PrefilterSettings s;
  const pss::PrefilterSettings balanced = pss::PresetSettings(pss::QualityLevel::Balanced);
  EXPECT_EQ(s.Coefficients, balanced.Coefficients);
  EXPECT_EQ(s.StoragePrecision, balanced.StoragePrecision);
  EXPECT_EQ(s.ShadowMapSize[0], balanced.ShadowMapSize[0]);
  EXPECT_EQ(s.ShadowMapSize[1], balanced.ShadowMapSize[1]);
  EXPECT_EQ(s.Rectification, balanced.Rectification);
  // The reconstruction docs/accuracy.md measured best: Lanczos on, offset 0.375, 8 pieces.
  EXPECT_TRUE(s.LanczosSigma);
  EXPECT_FALSE(s.RingingSuppression);
  EXPECT_DOUBLE_EQ(s.DepthOffset, 0.375);
  EXPECT_EQ(s.MaximumPieces, 8);
  EXPECT_EQ(s.Regions, 1);
}

TEST(PrefilterSettings, PresetsAreTheAdaptiveLevels)
{
  for (pss::QualityLevel level :
    { pss::QualityLevel::Fast, pss::QualityLevel::Balanced, pss::QualityLevel::Accurate })
  {
    const pss::QualitySettings q = pss::QualityLevelSettings(level);
    const pss::PrefilterSettings s = pss::PresetSettings(level);
    EXPECT_EQ(s.Coefficients, q.Coefficients);
    EXPECT_EQ(s.StoragePrecision, q.StoragePrecision);
    EXPECT_EQ(s.ShadowMapSize[0], q.Columns);
    EXPECT_EQ(s.ShadowMapSize[1], q.Rows);
    EXPECT_EQ(s.Rectification,
      q.Reprojection ? pss::RectificationMode::Reprojection : pss::RectificationMode::Auto);
  }
  EXPECT_EQ(pss::PresetSettings(pss::QualityLevel::Fast).Coefficients, 8);
  EXPECT_EQ(pss::PresetSettings(pss::QualityLevel::Accurate).Coefficients, 32);
}

TEST(PrefilterSettings, APresetKeepsTheEpipoleDisc)
{
  pss::PrefilterSettings mine;
  mine.EpipoleDiscRadius = 9.0;
  mine.EpipoleDiscSteps = 128;
  mine.Coefficients = 64;
  const pss::PrefilterSettings s = pss::PresetSettings(pss::QualityLevel::Fast, mine);
  EXPECT_DOUBLE_EQ(s.EpipoleDiscRadius, 9.0);
  EXPECT_EQ(s.EpipoleDiscSteps, 128);
  EXPECT_EQ(s.Coefficients, 8);
}
