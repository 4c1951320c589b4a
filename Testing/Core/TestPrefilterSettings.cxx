// The tuning knobs' defaults and the presets as settings (PrefilterSettings.h).
#include "PrefilterSettings.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(PrefilterSettings, CheckKeepsValidSettingsAsTheyAre)
{
  pss::PrefilterSettings s = pss::PresetSettings(pss::QualityLevel::Accurate);
  s.Regions = 3;
  s.DepthOffset = 2.0;
  s.MaximumPieces = 1;
  s.ShadowMapSize[0] = 8192;
  std::vector<pss::SettingsProblem> problems;
  const pss::PrefilterSettings checked = pss::CheckSettings(s, pss::PrefilterSettings(), problems);
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(checked.Coefficients, 32);
  EXPECT_EQ(checked.Regions, 3);
  EXPECT_DOUBLE_EQ(checked.DepthOffset, 2.0);
  EXPECT_EQ(checked.MaximumPieces, 1);
  EXPECT_EQ(checked.ShadowMapSize[0], 8192);
  EXPECT_EQ(checked.Rectification, pss::RectificationMode::Reprojection);
}

TEST(PrefilterSettings, CheckRefusesWhatNoPassRunsAndClampsTheRest)
{
  pss::PrefilterSettings current;
  current.Coefficients = 32;
  current.DepthOffset = 0.5;
  pss::PrefilterSettings s;
  s.Coefficients = 7;           // refused: current's 32 kept
  s.StoragePrecision = 12;      // refused: current's 16 kept
  s.DepthOffset = std::nan(""); // refused: current's 0.5 kept
  s.Regions = 7;                // clamped to 3
  s.MaximumPieces = 0;          // clamped to 1
  s.ShadowMapSize[0] = -4;      // clamped to 0
  s.ShadowMapSize[1] = 9000;    // clamped to 8192
  s.EpipoleDiscRadius = 45.0;   // clamped to 20
  s.EpipoleDiscSteps = 2;       // clamped to 8
  s.Rectification = pss::RectificationMode(7); // clamped to Reprojection
  std::vector<pss::SettingsProblem> problems;
  const pss::PrefilterSettings c = pss::CheckSettings(s, current, problems);
  EXPECT_EQ(c.Coefficients, 32);
  EXPECT_EQ(c.StoragePrecision, 16);
  EXPECT_DOUBLE_EQ(c.DepthOffset, 0.5);
  EXPECT_EQ(c.Regions, 3);
  EXPECT_EQ(c.MaximumPieces, 1);
  EXPECT_EQ(c.ShadowMapSize[0], 0);
  EXPECT_EQ(c.ShadowMapSize[1], 8192);
  EXPECT_DOUBLE_EQ(c.EpipoleDiscRadius, 20.0);
  EXPECT_EQ(c.EpipoleDiscSteps, 8);
  EXPECT_EQ(c.Rectification, pss::RectificationMode::Reprojection);
  ASSERT_EQ(problems.size(), 10u);
  int refused = 0;
  for (const pss::SettingsProblem& p : problems)
  {
    refused += p.Refused;
  }
  EXPECT_EQ(refused, 3);
  EXPECT_EQ(problems[5].Message, "NumberOfCoefficients must be 8, 16, 32 or 64, not 7");
  EXPECT_EQ(problems[7].Message, "NumberOfRegions 7 is outside [1, 3]: clamped to 3");
  // A checked value is what a second check keeps, without a word.
  problems.clear();
  pss::CheckSettings(c, c, problems);
  EXPECT_TRUE(problems.empty());
}

TEST(PrefilterSettings, TheWholeIsCheckedAsItsTwoParts)
{
  // The min-max method checks the map's part alone; the prefiltered method the whole.
  pss::PrefilterSettings s;
  s.ShadowMapSize[0] = 9000;   // clamped to 8192
  s.EpipoleDiscRadius = std::nan(""); // refused: 4 kept
  s.Coefficients = 7;          // refused: 16 kept
  s.Regions = 9;               // clamped to 3
  const pss::PrefilterSettings current;
  std::vector<pss::SettingsProblem> whole, map, basis;
  const pss::PrefilterSettings checked = pss::CheckSettings(s, current, whole);
  const pss::RectifiedMapSettings m =
    pss::CheckSettings(static_cast<const pss::RectifiedMapSettings&>(s), current, map);
  const pss::FilteredBasisSettings b =
    pss::CheckSettings(static_cast<const pss::FilteredBasisSettings&>(s), current, basis);
  EXPECT_EQ(m.ShadowMapSize[0], 8192);
  EXPECT_DOUBLE_EQ(m.EpipoleDiscRadius, 4.0);
  EXPECT_EQ(b.Coefficients, 16);
  EXPECT_EQ(b.Regions, 3);
  EXPECT_TRUE(static_cast<const pss::RectifiedMapSettings&>(checked) == m);
  EXPECT_TRUE(static_cast<const pss::FilteredBasisSettings&>(checked) == b);
  ASSERT_EQ(map.size(), 2u);
  ASSERT_EQ(basis.size(), 2u);
  ASSERT_EQ(whole.size(), 4u);
  for (size_t i = 0; i < 2; ++i)
  {
    EXPECT_EQ(whole[i].Message, map[i].Message);
    EXPECT_EQ(whole[2 + i].Message, basis[i].Message);
  }
  // The whole's equality sees both parts.
  pss::PrefilterSettings other = checked;
  other.MaximumPieces = 2;
  EXPECT_TRUE(other != checked);
  EXPECT_TRUE(static_cast<const pss::RectifiedMapSettings&>(other) == checked);
  other = checked;
  other.EpipoleDiscSteps = 128;
  EXPECT_TRUE(other != checked);
  EXPECT_TRUE(static_cast<const pss::FilteredBasisSettings&>(other) == checked);
}
