#include "FourierBasis.h"

#include <algorithm>
#include <cmath>

namespace pss
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
// Sec. 4.2: "the empirically found value 1.04 ... was kept constant for all our test scenes".
constexpr double RingingScale = 1.04;
}

bool IsSupportedCoefficientCount(int m)
{
  return m == 8 || m == 16 || m == 32 || m == 64;
}

double FourierFrequency(int k)
{
  return Pi * (2.0 * k - 1.0);
}

void FourierBasis(double zi, int m, std::vector<double>& out)
{
  out.resize(static_cast<size_t>(BasisValueCount(m)));
  for (int k = 1; k <= m; ++k)
  {
    const double c = FourierFrequency(k);
    out[2 * (k - 1)] = std::sin(c * zi);
    out[2 * (k - 1) + 1] = std::cos(c * zi);
  }
}

void FourierRayCoefficients(double z, int m, std::vector<double>& out, bool lanczos)
{
  out.resize(static_cast<size_t>(BasisValueCount(m)));
  for (int k = 1; k <= m; ++k)
  {
    const double c = FourierFrequency(k);
    const double sigma = lanczos ? LanczosSigma(k, m) : 1.0;
    out[2 * (k - 1)] = sigma * 2.0 * std::cos(c * z) / c;
    out[2 * (k - 1) + 1] = -sigma * 2.0 * std::sin(c * z) / c;
  }
}

double LanczosSigma(int k, int m)
{
  const double x = 3.14159265358979323846 * (2 * k - 1) / (2 * m + 1);
  return std::sin(x) / x;
}

double OffsetRayDepth(double z, int m, double offset)
{
  return z - offset / m;
}

double ReconstructVisibility(const std::vector<double>& rayCoefficients, const double* basis)
{
  double v = 0.5;
  for (size_t i = 0; i < rayCoefficients.size(); ++i)
  {
    v += rayCoefficients[i] * basis[i];
  }
  return v;
}

double SuppressRinging(double v)
{
  return std::clamp(RingingScale * (v - 0.5) + 0.52, 0.0, 1.0);
}

double ClampVisibility(double v, bool ringingSuppression)
{
  return ringingSuppression ? SuppressRinging(v) : std::clamp(v, 0.0, 1.0);
}

} // namespace pss
