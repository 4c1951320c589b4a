#include "TransmittanceWeights.h"

#include "ScatteringPhysics.h"

#include <cmath>

namespace pss
{

double TransmittanceWeight(int i, double delta, double sigmaT)
{
  return SegmentScatteringWeight(sigmaT, i * delta, (i + 1) * delta);
}

double TransmittanceWeightSum(int n, double delta, double sigmaT)
{
  return OneMinusExp(n * delta * sigmaT);
}

double NormalisedTexelShare(double tStart, double tPrev, double tCur, double sigmaT)
{
  const double whole = tCur - tStart;
  if (!(whole > 0.0))
  {
    return 1.0;
  }
  // Both weights relative to tStart; the common factor exp(-sigma_t tStart) cancels.
  const double wholeWeight = OneMinusExp(sigmaT * whole);
  const double texelWeight = SegmentScatteringWeight(sigmaT, tPrev - tStart, tCur - tStart);
  // Below an optical depth of 1e-12 the length ratio equals the weight ratio to 1e-12 relative;
  // using it avoids 0/0 at sigma_t = 0 (the plain-average limit, docs/accuracy.md, Numerics).
  if (wholeWeight < 1e-12)
  {
    return (tCur - tPrev) / whole;
  }
  return texelWeight / wholeWeight;
}

std::vector<double> UniformTexelBoundaries(int n, double delta)
{
  std::vector<double> t(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i)
  {
    t[i] = i * delta;
  }
  return t;
}

double GrowthFactorFromTexelCentres(double t0, double t1, double t2)
{
  return (t2 - t1) / (t1 - t0);
}

double GrowthModelWeight(int i, double delta, double d, double sigmaT)
{
  double start = 0.0;
  double step = delta;
  for (int j = 0; j < i; ++j)
  {
    start += step;
    step *= d;
  }
  return SegmentScatteringWeight(sigmaT, start, start + step);
}

std::vector<double> GrowthModelTexelBoundaries(int n, double delta, double d)
{
  std::vector<double> t(static_cast<size_t>(n) + 1);
  double step = delta;
  t[0] = 0.0;
  for (int i = 1; i <= n; ++i)
  {
    t[i] = t[i - 1] + step;
    step *= d;
  }
  return t;
}

} // namespace pss
