#include "DepthAwareUpsampling.h"

#include <algorithm>
#include <cmath>

namespace pss
{

namespace
{
// One axis: the texel at or before the pixel and the next, and the weight of the next.
void AxisTaps(int p, int factor, int lowSize, int taps[2], double& f)
{
  // Texel q's sample sits at pixel q f + f/2: the pixel is at texel coordinate (p - f/2) / f.
  const double u = double(p - factor / 2) / factor;
  const int q = int(std::floor(u));
  f = u - q;
  taps[0] = std::clamp(q, 0, lowSize - 1);
  taps[1] = std::clamp(q + 1, 0, lowSize - 1);
}
}

UpsamplingTaps UpsamplingTapsOf(int x, int y, int factor, int lowWidth, int lowHeight)
{
  UpsamplingTaps t;
  AxisTaps(x, factor, lowWidth, t.X, t.Fx);
  AxisTaps(y, factor, lowHeight, t.Y, t.Fy);
  return t;
}

bool DepthAwareWeights(
  const UpsamplingTaps& taps, double sigmaT, double s, const double tapS[4], double w[4])
{
  double sum = 0.0;
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 2; ++i)
    {
      const bool near = sigmaT * std::abs(tapS[i + 2 * j] - s) <= UpsamplingOpticalDepthTolerance;
      w[i + 2 * j] = near ? taps.Weight(i, j) : 0.0;
      sum += w[i + 2 * j];
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    w[k] = sum > 0.0 ? w[k] / sum : 0.0;
  }
  return sum > 0.0;
}

} // namespace pss
