#include "ScatteringOracle.h"

#include "FourierBasis.h"
#include "Rectification.h"
#include "ScatteringPhysics.h"
#include "TransmittanceWeights.h"

#include <algorithm>
#include <cmath>

namespace pss
{

RectifiedShadowMap::RectifiedShadowMap(int columns, int rows, float initial)
  : Columns(columns)
  , Rows(rows)
  , Depth(size_t(columns) * rows, initial)
{
}

std::vector<int> RegionStarts(int columns, int regions)
{
  regions = std::clamp(regions, 1, std::max(1, columns));
  std::vector<int> starts(size_t(regions) + 1);
  for (int j = 0; j <= regions; ++j)
  {
    starts[j] = int((long long)columns * j / regions);
  }
  return starts;
}

void FilteredBasis::Fetch(double column, double row, double columnLow, double columnHigh,
  std::vector<double>& out) const
{
  const int n = 2 * this->Coefficients;
  out.assign(size_t(n), 0.0);
  const double x = std::clamp(column, columnLow, columnHigh) - 0.5;
  const double y = std::clamp(row, 0.5, this->Rows - 0.5) - 0.5;
  const int x0 = std::clamp(int(std::floor(x)), 0, this->Columns - 1);
  const int y0 = std::clamp(int(std::floor(y)), 0, this->Rows - 1);
  const int x1 = std::min(x0 + 1, this->Columns - 1);
  const int y1 = std::min(y0 + 1, this->Rows - 1);
  const double fx = std::clamp(x - x0, 0.0, 1.0);
  const double fy = std::clamp(y - y0, 0.0, 1.0);
  const double w[4] = { (1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy };
  const float* t[4] = { this->At(x0, y0), this->At(x1, y0), this->At(x0, y1), this->At(x1, y1) };
  for (int c = 0; c < 4; ++c)
  {
    if (w[c] == 0.0)
    {
      continue;
    }
    for (int k = 0; k < n; ++k)
    {
      out[k] += w[c] * t[c][k];
    }
  }
}

double EmptyTexelDepth(int m, double depthOffset)
{
  return 1.0 - depthOffset / m;
}

void PrefilterRow(const RectifiedShadowMap& map, int row, const std::vector<double>& boundaries,
  double sigmaT, FilteredBasis& out, double depthOffset, const TexelBasis& texelBasis)
{
  const double empty = EmptyTexelDepth(out.Coefficients, depthOffset);
  const int n = 2 * out.Coefficients;
  std::vector<double> basis;
  std::vector<double> average(static_cast<std::size_t>(n));
  for (size_t j = 0; j + 1 < out.Regions.size(); ++j)
  {
    const int begin = out.Regions[j];
    const int end = out.Regions[j + 1];
    std::fill(average.begin(), average.end(), 0.0);
    for (int i = begin; i < end; ++i)
    {
      const float depth = map.At(i, row);
      const double z = depth >= 1.0f ? empty : double(depth);
      texelBasis ? texelBasis(i, row, z, basis) : FourierBasis(z, out.Coefficients, basis);
      // Sec. 5: running weighted average; the share of texel i in the weight of [begin, i].
      const double share =
        NormalisedTexelShare(boundaries[begin], boundaries[i], boundaries[i + 1], sigmaT);
      float* dst = &out.Values[(size_t(row) * out.Columns + i) * n];
      for (int k = 0; k < n; ++k)
      {
        average[k] += (basis[k] - average[k]) * share;
        dst[k] = float(average[k]);
      }
    }
  }
}

int PieceCount(double rayDepth, double referenceDepth, const Reconstruction& how)
{
  const double mismatch = std::abs(rayDepth - referenceDepth);
  if (how.MaximumPieces <= 1 || !(mismatch > 0.0) || !(how.PieceDepth > 0.0))
  {
    return 1;
  }
  return int(std::clamp(std::ceil(mismatch / how.PieceDepth), 1.0, double(how.MaximumPieces)));
}

namespace
{
/// The column of distance t along a ray of texel-distance form f (t = (x + y u) / (z + w u)):
/// the inverse of Rectification::TexelDistance, as the composite's pssFormColumn.
double FormColumn(const glm::dvec4& f, double t)
{
  return (t * f.z - f.x) / std::max(f.y - t * f.w, 1e-300);
}

/**
 * EvaluateRay's pieces (a ray from the eye, one region, forms): piece j ends at distance
 * end(j) (the ray's end for the last) and weighs weight(j, t_(j-1), t_j); its average visibility
 * comes from the normalised prefix sums at its ends, W(u), the reference's weight up to column
 * u, undoing the normalisation (the prefix sum is V(u) W(u)).
 */
template <typename End, typename Weight>
double SumPieces(const FilteredBasis& basis, const OracleRay& ray, double sigmaT,
  const std::vector<double>& a, const Reconstruction& how, int pieces, End end, Weight weight)
{
  const double s = ray.HitDistance;
  const double hit = std::clamp(ray.HitColumn, 0.0, double(basis.Columns));
  std::vector<double> p;
  double fraction = 0.0, vPrev = 0.0, wPrev = 0.0, tPrev = 0.0;
  for (int j = 1; j <= pieces; ++j)
  {
    const double t = j == pieces ? s : end(j);
    const double u = j == pieces ? hit : std::clamp(FormColumn(ray.Form, t), 0.0, hit);
    const double w = -std::expm1(-sigmaT * Rectification::TexelDistance(ray.ReferenceForm, u));
    basis.Fetch(u - 0.5, ray.Row, 0.5, basis.Columns - 0.5, p);
    const double v = ReconstructVisibility(a, p.data());
    const double dw = w - wPrev;
    const double average = dw > 1e-6 * w ? (v * w - vPrev * wPrev) / dw : v;
    fraction += weight(j, tPrev, t) * ClampVisibility(average, how.RingingSuppression);
    vPrev = v;
    wPrev = w;
    tPrev = t;
  }
  return fraction;
}
}

double EvaluateRay(const FilteredBasis& basis, const OracleRay& ray, double sigmaT,
  const Reconstruction& how, const FogRay& fog, int* pieceCount)
{
  if (!fog.Fog)
  {
    return 0.0;
  }
  std::vector<double> cumulative(MediumRaySegments + 1, 0.0);
  HeightFogMarch march(*fog.Fog, fog.Origin, fog.Omega, ray.HitDistance, MediumRaySegments, fog.TowardsLight);
  for (int k = 0; k < MediumRaySegments; ++k)
  {
    cumulative[size_t(k) + 1] = cumulative[size_t(k)] + march.Next();
  }
  return EvaluateRay(basis, ray, sigmaT, how, cumulative, pieceCount);
}

double EvaluateRay(const FilteredBasis& basis, const OracleRay& ray, double sigmaT,
  const Reconstruction& how, const std::vector<double>& cumulative, int* pieceCount)
{
  if (basis.Regions.size() != 2 || ray.StartColumn != 0.0 || !ray.HasForms ||
    cumulative.size() != size_t(MediumRaySegments) + 1)
  {
    return 0.0;
  }
  std::vector<double> a;
  FourierRayCoefficients(
    OffsetRayDepth(ray.Depth, basis.Coefficients, how.DepthOffset), basis.Coefficients, a, how.Lanczos);
  const double s = ray.HitDistance;
  const double hit = std::clamp(ray.HitColumn, 0.0, double(basis.Columns));
  // How far the ray's own share runs from the reference's, 1 - exp(-sigma_t t_ref(u))
  // normalised at the hit, at the same columns.
  const auto reference = [&](double t) {
    const double u = std::clamp(FormColumn(ray.Form, t), 0.0, hit);
    return -std::expm1(-sigmaT * Rectification::TexelDistance(ray.ReferenceForm, u));
  };
  const double total = cumulative[MediumRaySegments];
  const double referenceTotal = reference(s);
  double mismatch = 0.0;
  for (int k = 1; k < MediumRaySegments && total > 0.0 && referenceTotal > 0.0; ++k)
  {
    mismatch = std::max(mismatch,
      std::abs(cumulative[size_t(k)] / total - reference(s * k / MediumRaySegments) / referenceTotal));
  }
  // Pieces of whole segments: a power of two up to the mismatch's count, within MaximumPieces.
  const double wanted = std::clamp(std::ceil(mismatch / MediumPieceShare), 1.0, double(MediumRaySegments));
  int pieces = 1;
  while (pieces < wanted && 2 * pieces <= how.MaximumPieces)
  {
    pieces *= 2;
  }
  if (pieceCount)
  {
    *pieceCount = pieces;
  }
  if (!(total > 0.0))
  {
    return 0.0;
  }
  const int per = MediumRaySegments / pieces;
  return SumPieces(basis, ray, sigmaT, a, how, pieces,
    [&](int j) { return s * j * per / MediumRaySegments; },
    [&](int j, double, double) { return cumulative[size_t(j * per)] - cumulative[size_t((j - 1) * per)]; });
}

double EvaluateRay(
  const FilteredBasis& basis, const OracleRay& ray, double sigmaT, bool ringingSuppression)
{
  Reconstruction how;
  how.RingingSuppression = ringingSuppression;
  return EvaluateRay(basis, ray, sigmaT, how);
}

double EvaluateRay(const FilteredBasis& basis, const OracleRay& ray, double sigmaT,
  const Reconstruction& how)
{
  const bool ringingSuppression = how.RingingSuppression;
  std::vector<double> a;
  FourierRayCoefficients(
    OffsetRayDepth(ray.Depth, basis.Coefficients, how.DepthOffset), basis.Coefficients, a, how.Lanczos);
  std::vector<double> p;
  const double start = std::clamp(ray.StartColumn, 0.0, double(basis.Columns));
  const double hit = std::clamp(ray.HitColumn, start, double(basis.Columns));
  // Prefix value up to column position u sits at texel centre u - 0.5 (texel i holds the sum
  // up to its far boundary i + 1).
  // The reconstructed (normalised) visibility, before suppression and clamp (Sec. 4.2, 5).
  const auto visibility = [&](double u, int begin, int end) {
    basis.Fetch(u - 0.5, ray.Row, begin + 0.5, end - 0.5, p);
    return ReconstructVisibility(a, p.data());
  };
  if (basis.Regions.size() == 2 && start == 0.0 && ray.HasForms)
  {
    const double s = ray.HitDistance;
    const int pieces =
      PieceCount(sigmaT * s, sigmaT * Rectification::TexelDistance(ray.ReferenceForm, hit), how);
    if (pieces > 1)
    {
      // Pieces of equal own weight.
      const double total = -std::expm1(-sigmaT * s);
      return SumPieces(basis, ray, sigmaT, a, how, pieces,
        [&](int j) { return -std::log1p(-double(j) / pieces * total) / sigmaT; },
        [&](int, double tPrev, double t) { return SegmentScatteringWeight(sigmaT, tPrev, t); });
    }
  }
  double fraction = 0.0;
  for (size_t j = 0; j + 1 < basis.Regions.size(); ++j)
  {
    const int begin = basis.Regions[j];
    const int end = basis.Regions[j + 1];
    if (end <= start && j + 2 < basis.Regions.size())
    {
      continue; // the region lies behind the ray's start
    }
    if (begin >= hit && begin > start)
    {
      break;
    }
    const bool whole = hit >= end;
    const double tBegin = ray.Boundaries[begin];
    const double tEnd = whole ? ray.Boundaries[end] : ray.HitDistance;
    double v = visibility(whole ? end : hit, begin, end);
    double tStart = tBegin;
    if (start > begin)
    {
      // The ray starts inside the region: the average over [start, b] from the region's
      // prefixes at both ends, with the weights the region's sums were made with. Linear in
      // the basis, so suppression and clamp follow it, as they follow the dot product.
      const double iStart = TransmittanceIntegral(sigmaT, -tBegin);
      const double iEnd = TransmittanceIntegral(sigmaT, tEnd - tBegin);
      const double span = Transmittance(sigmaT, -tBegin) * TransmittanceIntegral(sigmaT, tEnd);
      const double vStart = visibility(start, begin, end);
      v = span > 0.0 ? (v * iEnd - vStart * iStart) / span : vStart;
      tStart = 0.0;
    }
    fraction += SegmentScatteringWeight(sigmaT, tStart, tEnd) * ClampVisibility(v, ringingSuppression);
  }
  return fraction;
}

double MarchRay(const RectifiedShadowMap& map, const OracleRay& ray, double sigmaT)
{
  const int row = std::clamp(int(std::floor(ray.Row)), 0, map.Rows - 1);
  const double start = std::clamp(ray.StartColumn, 0.0, double(map.Columns));
  const double hit = std::clamp(ray.HitColumn, start, double(map.Columns));
  double fraction = 0.0;
  for (int i = int(std::floor(start)); i < map.Columns && i < hit; ++i)
  {
    const bool lit = ray.Depth < map.At(i, row);
    if (!lit)
    {
      continue;
    }
    const double tStart = std::max(ray.Boundaries[i], 0.0);
    const double tEnd = (i + 1 <= hit) ? ray.Boundaries[i + 1] : ray.HitDistance;
    fraction += SegmentScatteringWeight(sigmaT, tStart, tEnd);
  }
  return fraction;
}

} // namespace pss
