// Sec. 5 (Baran et al. 2010): the number of epipolar slices from the screen size.
#include "AnalyticScene.h"
#include "LinearRectification.h"
#include "ReprojectionRectification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace pss;
using namespace pss::test;

namespace
{
// Largest distance in pixels from a pixel centre to its nearest slice (row centre), over
// random pixels, with N slices: |row(P) - nearest centre| / |grad row(P)|.
double WorstPixelDistance(const Rectification& rect, int w, int h, int slices, std::mt19937& rng)
{
  std::uniform_real_distribution<double> ux(0.5, w - 0.5), uy(0.5, h - 0.5);
  auto rowAt = [&](double x, double y) {
    return rect.ToRectified(rect.Camera().Eye + rect.Camera().PixelDirection(x, y, w, h)).Row;
  };
  double worst = 0.0;
  for (int i = 0; i < 4000; ++i)
  {
    const double x = std::floor(ux(rng)) + 0.5, y = std::floor(uy(rng)) + 0.5;
    double gx = rowAt(x + 0.5, y) - rowAt(x - 0.5, y);
    double gy = rowAt(x, y + 0.5) - rowAt(x, y - 0.5);
    gx -= std::round(gx);
    gy -= std::round(gy);
    const double v = rowAt(x, y) * slices;
    const double offset = std::abs(v - (std::floor(v) + 0.5)) / slices;
    worst = std::max(worst, offset / std::hypot(gx, gy));
  }
  return worst;
}
}

TEST(SliceCount, EveryPixelWithinHalfAPixelOfASlice)
{
  std::mt19937 rng(31);
  const CameraFrustum cam = SpheresCamera(1.0, 16.0 / 9.0);
  const ReprojectionRectification reprojection(cam, SpheresLight());
  const LinearRectification linear(cam, SpheresLight());
  for (const Rectification* rect : { (const Rectification*)&reprojection, (const Rectification*)&linear })
  {
    const int n = rect->SliceCount(960, 540);
    const double worst = WorstPixelDistance(*rect, 960, 540, n, rng);
    std::printf("960x540: %d slices, worst pixel %.3f px from its slice\n", n, worst);
    EXPECT_LE(worst, 0.5 + 1e-3);
    // And not wastefully many: with 20% fewer slices some pixel is farther than half a pixel.
    EXPECT_GT(WorstPixelDistance(*rect, 960, 540, int(0.8 * n), rng), 0.5);
  }
}

TEST(SliceCount, GrowsLinearlyWithScreenSize)
{
  const ReprojectionRectification rect(SpheresCamera(), SpheresLight());
  const int a = rect.SliceCount(960, 540);
  const int b = rect.SliceCount(1920, 1080);
  const int c = rect.SliceCount(3840, 2160);
  std::printf("slices: 960x540 %d, 1920x1080 %d, 3840x2160 %d\n", a, b, c);
  EXPECT_NEAR(double(b) / a, 2.0, 0.1);
  EXPECT_NEAR(double(c) / b, 2.0, 0.1);
}

TEST(SliceCount, LightInViewNeedsTheFullCircle)
{
  const CameraFrustum cam = CameraFrustum::LookAt(
    glm::dvec3(0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), 40, 16.0 / 9.0, 0.1, 100);
  const ReprojectionRectification side(cam, { 1, -0.3, 0.1 });
  const ReprojectionRectification inView(cam, { 0.05, 0.02, 1 });
  ASSERT_TRUE(inView.Bounds().FullCircle());
  const int ns = side.SliceCount(1280, 720), ni = inView.SliceCount(1280, 720);
  std::printf("1280x720: light from the side %d slices, light in view %d\n", ns, ni);
  EXPECT_GT(ni, ns);
  EXPECT_LE(ni, 8192);
  std::mt19937 rng(32);
  EXPECT_LE(WorstPixelDistance(inView, 1280, 720, ni, rng), 0.5 + 1e-3);
}
