#ifndef pss_ScatteringOracle_h
#define pss_ScatteringOracle_h
/**
 * @file ScatteringOracle.h
 * @brief CPU oracle of the whole method on a rectified shadow map (Sec. 4.1, 5), and a CPU
 * brute-force march over the same map. The GPU stages implement these formulas; tests compare
 * their outputs with these texel by texel.
 *
 * Stage 2, prefilter: for each row and region, the normalised prefix sums
 *   P_k(s) = sum_(i<=s) B_k(z_i) T(i, Delta_opt) / sum_(i<=s) T(i, Delta_opt)
 * accumulated in double (the GPU accumulates in fp32 whatever the storage precision).
 * Stage 3, evaluate: for a view ray, per region in front of its hit,
 *   weight(region) * clamp(0.5 + a(z) . P(bilinear fetch at the hit or the region's end)),
 * with weight = Integral over the region's part of the ray of sigma_t exp(-sigma_t t) dt from
 * the ray's own distances (for one region: 1 - exp(-sigma_t s), Sec. 5). The result is the
 * scattered fraction: multiply by E * albedo * phase for the radiance of docs/physics.md.
 * A ray that starts inside a region (a parallel camera's, ParallelRectification.h) takes the
 * transmittance-weighted difference of the prefix at its hit and at its start there:
 *   V(a, b) = (V_b I_b - V_a I_a) / (I_b - I_a),  I_x = Integral_(t_begin)^(t_x) e^(-sigma_t
 *   (t - t_begin)) dt, the weights the region's normalised sums were made with.
 */

#include "HeightFog.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <functional>
#include <vector>

namespace pss
{

/// Rectified shadow map: depth per texel in [0, 1] (0 towards the light), row-major.
struct RectifiedShadowMap
{
  int Columns = 0;
  int Rows = 0;
  std::vector<float> Depth;

  RectifiedShadowMap() = default;
  RectifiedShadowMap(int columns, int rows, float initial = 1.0f);
  float& At(int column, int row) { return this->Depth[std::size_t(row) * this->Columns + column]; }
  float At(int column, int row) const { return this->Depth[std::size_t(row) * this->Columns + column]; }
};

/// First column of each of @p regions uniform regions of a row, then the row's end (Sec. 5).
std::vector<int> RegionStarts(int columns, int regions);

/// The filtered-basis textures (Sec. 4.1): per texel a filtered-basis vector of 2M values.
struct FilteredBasis
{
  int Columns = 0;
  int Rows = 0;
  int Coefficients = 16; ///< M: frequencies; 2M values per texel
  std::vector<int> Regions; ///< RegionStarts(Columns, number of regions)
  std::vector<float> Values; ///< [(row * Columns + column) * 2M + value]

  const float* At(int column, int row) const
  {
    return &this->Values[(std::size_t(row) * this->Columns + column) * 2 * this->Coefficients];
  }
  /// Bilinear fetch in texel coordinates (centre of texel i at i + 0.5) with clamp-to-edge in
  /// rows and clamping of the column coordinate to [columnLow, columnHigh], as the GPU's
  /// hardware filter does once the shader has clamped the coordinate into a region.
  void Fetch(double column, double row, double columnLow, double columnHigh,
    std::vector<double>& out) const;
};

/**
 * A texel's basis where it is not its depth's FourierBasis (graded volume shadows,
 * VolumeVisibility.h): (column, row, the depth the prefilter takes, out: 2M values).
 */
using TexelBasis = std::function<void(int, int, double, std::vector<double>&)>;

/**
 * Stage 2 (Sec. 5): prefilter a rectified shadow map. @p rowBoundaries(row) gives the
 * reference ray's distances at the Columns + 1 texel boundaries of that row (uniform steps of
 * Delta_opt for the reprojection rectification, exact harmonic steps for the linear one).
 */
template <typename RowBoundaries>
FilteredBasis Prefilter(const RectifiedShadowMap& map, const RowBoundaries& rowBoundaries,
  int coefficients, int regions, double sigmaT, double depthOffset = 0.0,
  const TexelBasis& texelBasis = nullptr);

/**
 * Prefilter of one row: @p boundaries has map.Columns + 1 entries. A texel with nothing on
 * its light ray (depth 1, the cleared value) takes its basis at EmptyTexelDepth(M,
 * depthOffset), so that the rays' depth offset (Reconstruction::DepthOffset) does not move
 * them towards the series' wrap-around at depth 0.
 */
void PrefilterRow(const RectifiedShadowMap& map, int row, const std::vector<double>& boundaries,
  double sigmaT, FilteredBasis& out, double depthOffset = 0.0,
  const TexelBasis& texelBasis = nullptr);

/// 1 - offset / M: where an empty texel's basis is taken, as far from the rays' offset
/// depths (z - offset / M in [margin - offset / M, 1 - margin - offset / M]) as depth 1 is
/// from the plain ones; the error of an unshadowed ray then does not grow with the offset
/// (TestScatteringOracle).
double EmptyTexelDepth(int m, double depthOffset);

/// A view ray as the composite stage sees it.
struct OracleRay
{
  double Row = 0.5;        ///< row coordinate in texels (centre of row j at j + 0.5)
  double HitColumn = 0.0;  ///< column coordinate of the first hit in texels, in [0, Columns]
  double Depth = 0.5;      ///< the ray's rectified depth z
  double HitDistance = 0.0; ///< distance from the ray's start to the hit
  /// Column coordinate in texels where the ray starts: 0 for rays from the eye; a parallel
  /// camera's ray starts on the camera plane, at its own column.
  double StartColumn = 0.0;
  /// The ray's own distances at the Columns + 1 boundaries, measured from its start (negative
  /// before it).
  std::vector<double> Boundaries;
  /// For the pieces (Reconstruction::MaximumPieces), the ray's texel distances as a
  /// Rectification::TexelDistanceForm and its row's reference ray's, whose weights the row's
  /// prefix sums were made with; the GPU inverts the forms the same way.
  bool HasForms = false;
  glm::dvec4 Form{ 0.0 };
  glm::dvec4 ReferenceForm{ 0.0 };
};

/**
 * How stage 3 reconstructs the visibility (Sec. 4.2 and this project's additions,
 * docs/accuracy.md): the paper's plain series is all false and 0 (and MaximumPieces 1).
 */
struct Reconstruction
{
  bool RingingSuppression = false; ///< Sec. 4.2's 1.04 (V - 0.5) + 0.52 before the clamp
  bool Lanczos = false;            ///< LanczosSigma on the ray coefficients
  double DepthOffset = 0.0;        ///< OffsetRayDepth, in 1/M
  /**
   * A ray whose own transmittance weights differ from its row's reference ray's (its angle
   * to the light differs, and more so in a thick medium) by an optical depth d at its hit is
   * evaluated in ceil(d / PieceDepth) pieces, at most MaximumPieces, of equal own weight:
   * each piece's average visibility from the normalised prefix sums at its ends, undone from
   * the reference weights, times the piece's exact weight (EvaluateRay). 1: the paper's single
   * lookup, exact only where the weights agree.
   */
  int MaximumPieces = 1;
  double PieceDepth = 0.5;
};

/// Stage 3: the scattered fraction of a ray from the filtered-basis textures, reconstructed
/// as @p how says.
double EvaluateRay(const FilteredBasis& basis, const OracleRay& ray, double sigmaT,
  const Reconstruction& how);

/// The paper's reconstruction, with or without its ringing suppression.
double EvaluateRay(
  const FilteredBasis& basis, const OracleRay& ray, double sigmaT, bool ringingSuppression);

/// How many pieces EvaluateRay takes for a ray of optical depth @p rayDepth (sigma_t times
/// its length) whose reference ray's optical depth at the same column is @p referenceDepth.
int PieceCount(double rayDepth, double referenceDepth, const Reconstruction& how);

/// A view ray through a height fog (HeightFog.h) for EvaluateRay: its origin and unit
/// direction (the ray starts at the eye, column 0), and the unit direction towards the
/// directional light.
struct FogRay
{
  const HeightFog* Fog = nullptr;
  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Omega{ 0.0, 0.0, -1.0 };
  glm::dvec3 TowardsLight{ 0.0, 1.0, 0.0 };
};

/// The segments of a ray's own weights in a heterogeneous medium's EvaluateRay: in a height
/// fog its weight's quadrature (HeightFogMarch), 0.07% from the exact integral (relative RMS)
/// over a view of a fog 1.5 scale heights deep.
constexpr int MediumRaySegments = 16;

/// How far, as a share of the ray's weight, the ray's own weights in a heterogeneous medium may
/// run from its row's reference weights before EvaluateRay takes one more piece.
constexpr double MediumPieceShare = 0.05;

/**
 * Stage 3 through a height fog (the prefix sums are the homogeneous medium's, with the fog's
 * Sigma0 as the reference weights). The ray's own weight, the fog's single scattering, is
 * summed over MediumRaySegments equal segments (HeightFogMarch); where its cumulative share runs
 * from the reference ray's at the same columns by at most d, the ray takes ceil(d /
 * MediumPieceShare) pieces of whole segments (rounded up to a power of two, at most
 * MaximumPieces), each its average visibility from the prefix sums at its ends, undone from
 * the reference weights, times its own weight. For a ray from the eye in a map of one region
 * with forms (HasForms); otherwise 0. @p pieces, if given, receives the count.
 */
double EvaluateRay(const FilteredBasis& basis, const OracleRay& ray, double sigmaT,
  const Reconstruction& how, const FogRay& fog, int* pieces = nullptr);

/**
 * Stage 3 for a ray whose own weights are given, in any heterogeneous medium: @p cumulative
 * its weight summed at the ends of MediumRaySegments equal segments (MediumRaySegments + 1
 * values from 0; a density volume's DensityVolume::ViewWeights); the pieces as above. 0 for
 * another count.
 */
double EvaluateRay(const FilteredBasis& basis, const OracleRay& ray, double sigmaT,
  const Reconstruction& how, const std::vector<double>& cumulative, int* pieces = nullptr);

/**
 * Brute force over the same map: the exact integral of sigma_t exp(-sigma_t t) V(t) along the
 * ray, V from the nearest row and each column's stored depth (lit iff z < z_i), with the
 * ray's own distances.
 */
double MarchRay(const RectifiedShadowMap& map, const OracleRay& ray, double sigmaT);

template <typename RowBoundaries>
FilteredBasis Prefilter(const RectifiedShadowMap& map, const RowBoundaries& rowBoundaries,
  int coefficients, int regions, double sigmaT, double depthOffset, const TexelBasis& texelBasis)
{
  FilteredBasis out;
  out.Columns = map.Columns;
  out.Rows = map.Rows;
  out.Coefficients = coefficients;
  out.Regions = RegionStarts(map.Columns, regions);
  out.Values.assign(std::size_t(map.Columns) * map.Rows * 2 * coefficients, 0.0f);
  for (int row = 0; row < map.Rows; ++row)
  {
    PrefilterRow(map, row, rowBoundaries(row), sigmaT, out, depthOffset, texelBasis);
  }
  return out;
}

} // namespace pss

#endif
