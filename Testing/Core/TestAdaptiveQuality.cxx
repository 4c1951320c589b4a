// The adaptive quality mode's rule and its signal (AdaptiveQuality.h).
#include "AdaptiveQuality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
pss::SceneComplexity Scene(double edges, double angleDegrees = 40.0)
{
  pss::SceneComplexity s;
  s.ShadowEdges = edges;
  s.AngleToLightAxis = angleDegrees * 3.14159265358979323846 / 180.0;
  return s;
}

pss::QualityLevel Choose(const pss::SceneComplexity& s, pss::QualityLevel previous = pss::QualityLevel::Fast)
{
  return pss::ChooseQualityLevel(s, previous);
}
}

TEST(AdaptiveQuality, MoreShadowEdgesGetMoreQuality)
{
  // From the measured signals (docs/accuracy.md, 960x540): the spheres 0.76 edges per row,
  // the scaffold 1.82, the colonnade 8.2, the forest 52.
  EXPECT_EQ(Choose(Scene(0.76)), pss::QualityLevel::Fast);
  EXPECT_EQ(Choose(Scene(1.82)), pss::QualityLevel::Balanced);
  EXPECT_EQ(Choose(Scene(8.2)), pss::QualityLevel::Accurate);
  EXPECT_EQ(Choose(Scene(52.0)), pss::QualityLevel::Accurate);
  EXPECT_EQ(Choose(Scene(0.0)), pss::QualityLevel::Fast);
}

TEST(AdaptiveQuality, TheLightNearTheViewAxisTakesAtLeastBalanced)
{
  EXPECT_EQ(Choose(Scene(0.5, 3.0)), pss::QualityLevel::Balanced);
  EXPECT_EQ(Choose(Scene(0.5, 16.0)), pss::QualityLevel::Fast);
  EXPECT_EQ(Choose(Scene(8.0, 3.0)), pss::QualityLevel::Accurate);
}

TEST(AdaptiveQuality, HysteresisKeepsALevelNearItsThreshold)
{
  const pss::AdaptiveThresholds t;
  const double justBelow = 0.95 * t.AccurateEdges;
  EXPECT_EQ(Choose(Scene(justBelow), pss::QualityLevel::Accurate), pss::QualityLevel::Accurate);
  EXPECT_EQ(Choose(Scene(justBelow), pss::QualityLevel::Balanced), pss::QualityLevel::Balanced);
  EXPECT_EQ(Choose(Scene(0.7 * t.AccurateEdges), pss::QualityLevel::Accurate), pss::QualityLevel::Balanced);
  EXPECT_EQ(Choose(Scene(0.95 * t.BalancedEdges), pss::QualityLevel::Balanced), pss::QualityLevel::Balanced);
  EXPECT_EQ(Choose(Scene(0.95 * t.BalancedEdges), pss::QualityLevel::Fast), pss::QualityLevel::Fast);
  // Going up takes no margin.
  EXPECT_EQ(Choose(Scene(1.01 * t.AccurateEdges), pss::QualityLevel::Fast), pss::QualityLevel::Accurate);
}

TEST(AdaptiveQuality, LevelsAreThePresets)
{
  const pss::QualitySettings fast = pss::QualityLevelSettings(pss::QualityLevel::Fast);
  const pss::QualitySettings balanced = pss::QualityLevelSettings(pss::QualityLevel::Balanced);
  const pss::QualitySettings accurate = pss::QualityLevelSettings(pss::QualityLevel::Accurate);
  EXPECT_EQ(fast.Coefficients, 8);
  EXPECT_EQ(fast.StoragePrecision, 8);
  EXPECT_EQ(fast.Columns, 256);
  EXPECT_EQ(balanced.Coefficients, 16);
  EXPECT_EQ(balanced.Columns, 0);
  EXPECT_FALSE(balanced.Reprojection);
  EXPECT_EQ(accurate.Coefficients, 32);
  EXPECT_TRUE(accurate.Reprojection);
  EXPECT_STREQ(pss::QualityLevelName(pss::QualityLevel::Accurate), "Accurate");
}

TEST(AdaptiveQuality, RowShadowEdgesCountsStepsWeightedByTransmittance)
{
  // A row: ground (0.8), a blocker (0.3) over texels 3-5, empty texels (1, and above 1 as the
  // depth buffer may hold) from 8; a step of 0.02 (under the threshold) at 6.
  const std::vector<float> row = { 0.8f, 0.8f, 0.8f, 0.3f, 0.3f, 0.3f, 0.82f, 0.82f, 1.0f, 1.5f };
  const auto distance = [](int i) { return 2.0 * i; };
  // Edges at 3, 6 and 8; none at 9 (1.5 reads as 1).
  EXPECT_DOUBLE_EQ(pss::RowShadowEdges(row.data(), int(row.size()), 0.0, distance), 3.0);
  const double sigma = 0.1;
  EXPECT_NEAR(pss::RowShadowEdges(row.data(), int(row.size()), sigma, distance),
    std::exp(-sigma * 6.0) + std::exp(-sigma * 12.0) + std::exp(-sigma * 16.0), 1e-12);
  EXPECT_DOUBLE_EQ(pss::RowShadowEdges(row.data(), 1, 0.0, distance), 0.0);
}

TEST(AdaptiveQuality, SampleDistanceKeepsTheRaysWithinTheBudget)
{
  const auto n = [](int width, int height) {
    return pss::AdaptiveSampleDistance(pss::QualityLevel::Balanced, false, width, height);
  };
  EXPECT_EQ(n(320, 240), 1);
  EXPECT_EQ(n(960, 540), 2);
  EXPECT_EQ(n(1280, 720), 3);
  EXPECT_EQ(n(1920, 1080), 4);
  EXPECT_EQ(n(100000, 100000), 8); // ImageSampleDistance's range
  EXPECT_EQ(n(0, -5), 1);
  for (int width : { 1500, 2560, 3000 })
  {
    const int d = n(width, width / 2);
    ASSERT_GT(d, 1) << width;
    const long long rays = ((width + d - 1) / d) * (((width / 2) + d - 1) / d);
    const long long budget = pss::AdaptiveRayBudget(pss::QualityLevel::Balanced);
    EXPECT_LE(rays, budget) << width;
    const long long fewer = ((width + d - 2) / (d - 1)) * (((width / 2) + d - 2) / (d - 1));
    EXPECT_GT(fewer, budget) << width << ": the smallest N that fits";
  }
}

TEST(AdaptiveQuality, AccurateEvaluatesAQuarterMillionRays)
{
  // Its M 32 composite makes a ray dear; Balanced's smoother scenes take half as many.
  EXPECT_EQ(pss::AdaptiveRayBudget(pss::QualityLevel::Accurate), 1LL << 18);
  EXPECT_EQ(pss::AdaptiveRayBudget(pss::QualityLevel::Balanced) * 2,
    pss::AdaptiveRayBudget(pss::QualityLevel::Accurate));
  const auto n = [](int width, int height) {
    return pss::AdaptiveSampleDistance(pss::QualityLevel::Accurate, false, width, height);
  };
  EXPECT_EQ(n(512, 512), 1);
  EXPECT_EQ(n(960, 540), 2);
  EXPECT_EQ(n(1280, 720), 2);
  EXPECT_EQ(n(1920, 1080), 3);
  EXPECT_EQ(n(3840, 2160), 6);
}

TEST(AdaptiveQuality, FastAndPositionalLightsEvaluateEveryPixel)
{
  EXPECT_EQ(pss::AdaptiveSampleDistance(pss::QualityLevel::Fast, false, 1920, 1080), 1);
  EXPECT_EQ(pss::AdaptiveSampleDistance(pss::QualityLevel::Fast, false, 7680, 4320), 1);
  EXPECT_EQ(pss::AdaptiveSampleDistance(pss::QualityLevel::Balanced, true, 1920, 1080), 1);
  EXPECT_EQ(pss::AdaptiveSampleDistance(pss::QualityLevel::Accurate, true, 7680, 4320), 1);
}

TEST(AdaptiveQuality, TimedAlternativeIsTheMarchForPositionalLightsAndMinMaxAtAccurate)
{
  using pss::QualityLevel;
  using pss::TimedAlternative;
  for (QualityLevel level : { QualityLevel::Fast, QualityLevel::Balanced, QualityLevel::Accurate })
  {
    for (bool patterned : { false, true })
    {
      EXPECT_EQ(pss::TimedAlternativeFor(level, true, patterned), TimedAlternative::RayMarch);
    }
  }
  EXPECT_EQ(pss::TimedAlternativeFor(QualityLevel::Accurate, false, false),
    TimedAlternative::MinMaxMarch);
  EXPECT_EQ(pss::TimedAlternativeFor(QualityLevel::Accurate, false, true), TimedAlternative::None)
    << "the min-max march cannot carry a light pattern";
  EXPECT_EQ(pss::TimedAlternativeFor(QualityLevel::Balanced, false, false), TimedAlternative::None);
  EXPECT_EQ(pss::TimedAlternativeFor(QualityLevel::Fast, false, false), TimedAlternative::None);
}

TEST(AdaptiveQuality, PositionalMarchStepsGrowWithTheLevel)
{
  for (const bool point : { false, true })
  {
    const int fast = pss::PositionalMarchSteps(pss::QualityLevel::Fast, point);
    const int balanced = pss::PositionalMarchSteps(pss::QualityLevel::Balanced, point);
    const int accurate = pss::PositionalMarchSteps(pss::QualityLevel::Accurate, point);
    EXPECT_EQ(fast, 16) << point;
    EXPECT_LT(fast, balanced) << point;
    EXPECT_LT(balanced, accurate) << point;
  }
  EXPECT_LT(pss::PositionalMarchSteps(pss::QualityLevel::Accurate, true),
    pss::PositionalMarchSteps(pss::QualityLevel::Accurate, false));
}

TEST(AdaptiveQuality, ThePlanKeepsTheMarchOnlyWhenClearlyFaster)
{
  EXPECT_TRUE(pss::MarchIsFaster(0.374, 0.166));
  EXPECT_FALSE(pss::MarchIsFaster(1.0, 1.0));
  EXPECT_FALSE(pss::MarchIsFaster(1.0, 1.0 / pss::PlanMargin)) << "within the margin: its own";
  EXPECT_TRUE(pss::MarchIsFaster(1.0, 0.99 / pss::PlanMargin));
  EXPECT_FALSE(pss::MarchIsFaster(1.168, 1.793));
  for (const double bad : { 0.0, -1.0, std::nan(""), HUGE_VAL })
  {
    EXPECT_FALSE(pss::MarchIsFaster(bad, 0.1)) << bad;
    EXPECT_FALSE(pss::MarchIsFaster(1.0, bad)) << bad;
  }
}

TEST(AdaptiveQuality, AChangeItsOwnMapRefusesSettlesOnTheBetterLevel)
{
  using L = pss::QualityLevel;
  EXPECT_EQ(pss::SettleQualityLevel(L::Balanced, L::Fast, L::Fast), L::Fast) << "agreed";
  EXPECT_EQ(pss::SettleQualityLevel(L::Balanced, L::Fast, L::Balanced), L::Balanced)
    << "the Fast map asks back: the better of the two";
  EXPECT_EQ(pss::SettleQualityLevel(L::Fast, L::Balanced, L::Fast), L::Balanced);
  EXPECT_EQ(pss::SettleQualityLevel(L::Fast, L::Accurate, L::Balanced), L::Accurate);
}

TEST(AdaptiveQuality, ARefusedChangeIsRefusedInTheSameSceneOnly)
{
  using L = pss::QualityLevel;
  const pss::RefusedLevelChange refused{ int(L::Balanced), int(L::Fast), 0.65 };
  EXPECT_TRUE(refused.Refuses(L::Balanced, L::Fast, 0.65));
  EXPECT_TRUE(refused.Refuses(L::Balanced, L::Fast, 0.65 * 1.2));
  EXPECT_FALSE(refused.Refuses(L::Balanced, L::Fast, 0.65 * 1.3)) << "another scene";
  EXPECT_FALSE(refused.Refuses(L::Balanced, L::Fast, 0.65 * 0.7)) << "another scene";
  EXPECT_FALSE(refused.Refuses(L::Accurate, L::Fast, 0.65)) << "another change";
  EXPECT_FALSE(refused.Refuses(L::Balanced, L::Accurate, 0.65)) << "another change";
  EXPECT_FALSE(pss::RefusedLevelChange().Refuses(L::Balanced, L::Fast, 0.0)) << "none refused";
}
