#ifndef pss_MinMaxHierarchy_h
#define pss_MinMaxHierarchy_h
/**
 * @file MinMaxHierarchy.h
 * @brief The paper's peer: 1D min-max mipmap ray marching (Chen, Baran, Durand, Jarosz 2011)
 *        over the rectified shadow map, the baseline of vtkMinMaxScatteringPass.
 *
 * In the rectified map a view ray keeps one depth z along its row and is lit at column i iff
 * z < z_i (ScatteringOracle MarchRay; here z_i between the two rows around the ray,
 * RowsAround). Chen et al. build, per epipolar row, a binary tree of the minimum and maximum
 * blocker depth over 2^l columns: where z lies below a node's minimum
 * the node's whole interval is lit and adds its exact weight at once (the weights telescope:
 * exp(-sigma_t t_a) - exp(-sigma_t t_b)); where z lies at or above its maximum the interval is
 * in shadow and adds nothing; otherwise the march descends. The result equals the brute-force
 * march over the same map (MarchRayBetweenRows) up to round-off, in a number of steps that
 * grows with the shadow edges the ray crosses, not with the columns.
 *
 * Layout (the GPU's pssBuildMinMax.comp.glsl and pssCompositeMinMax.glsl use the same): one
 * tree per pair of neighbouring rows (row r and r + 1, the last row with itself), so that a
 * ray between two rows reads one node per step; a tree's levels side by side, level 0 (the
 * two rows' depths) at [0, C), level l (the min and max over both rows) at
 * [MinMaxLevelOffset(C, l), + ceil(C / 2^l)), C columns; MinMaxLevelCount levels, the last a
 * single node.
 */

#include "ScatteringOracle.h"

#include <glm/glm.hpp>

#include <cmath>
#include <vector>

namespace pss
{

/// Levels of a row of @p columns (level 0 included): the last has a single node.
int MinMaxLevelCount(int columns);
/// Where level @p level starts in a row of the side-by-side layout.
int MinMaxLevelOffset(int columns, int level);
/// Texels per row of the layout: the sum of every level's nodes (< 2 columns + levels).
int MinMaxRowWidth(int columns);

/// The min-max mipmap of every pair of neighbouring rows of a rectified shadow map.
struct MinMaxHierarchy
{
  int Columns = 0;
  int Rows = 0;
  int Width = 0;                 ///< MinMaxRowWidth(Columns)
  /// Rows x Width: tree r over rows r and r + 1; level 0 their depths, the others (min, max)
  std::vector<glm::vec2> Nodes;
  const glm::vec2& At(int node, int level, int row) const
  {
    return this->Nodes[std::size_t(row) * this->Width + MinMaxLevelOffset(this->Columns, level) + node];
  }
};

/// Builds it (as the GPU's compute pass does): level 0 holds rows r and r + 1; node n of level
/// l is the min and max of both components of nodes 2n and 2n + 1 of level l - 1 (n alone at
/// an odd end).
MinMaxHierarchy BuildMinMaxHierarchy(const RectifiedShadowMap& map);

/**
 * The two rows a ray reads and the weight of the second: the ray's depth is compared with the
 * blockers' depth interpolated linearly between the centres of the rows on either side of it
 * (clamped at the map's first and last row). With the nearest row alone, a receiver whose
 * depth changes across rows (a floor the light grazes) shadows the stretch of the ray before
 * it by up to half a row's change, and that stretch jumps from row to row: bands in the haze
 * at the rows' spacing. Interpolated, a plane's depth is exact across rows.
 */
struct RowPair
{
  int First = 0;       ///< also the tree that holds both (MinMaxHierarchy)
  int Second = 0;      ///< First + 1, or First at the map's last row
  double Weight = 0.0; ///< of Second, in [0, 1); 0 before the first row's centre
};
RowPair RowsAround(double row, int rows);

/// A depth step across two rows larger than this (in the map's normalised depth) is a
/// silhouette between them (each row sees another blocker: a branch beside the floor), read
/// from the nearer row (BetweenRows): interpolated, a thin occluder's shadow would widen for
/// rays near the far blocker (Rendering.MinMax.forest against ray marching: 0.0702
/// interpolated everywhere, 0.0660 with this rule). The same step as the adaptive quality's
/// shadow edge along a row (ShadowEdgeDepthStep).
constexpr float RowSilhouetteStep = 1.0f / 32.0f;

/**
 * In the hit's own column a blocker within this of the ray's depth is the receiver, the
 * surface the ray ends on (HitColumnLit): the texel holds the blocker nearest the light, so
 * nothing shadows the ray's last stretch there. Tested unbiased, the receiver's depth at the
 * texel's centre, up to half a texel beyond or before the hit, shadows that stretch by its
 * slope: rings across a floor at the columns' spacing. Measured (pss_accuracy.py at 640x360,
 * min-max over the linear map): a step of 1/32 lit a blocker's shadow on the bunny's back
 * (3.42% against 3.17% unbiased), 1/128 does not (3.18%) and removes the rings as well
 * (the grazing floor 0.03%).
 */
constexpr float ReceiverDepthStep = 1.0f / 128.0f;

/// A blocker depth between the two rows (RowPair): (1 - w) first + w second, the nearer row's
/// across a silhouette (RowSilhouetteStep).
inline float BetweenRows(float first, float second, float weight)
{
  if (std::abs(second - first) > RowSilhouetteStep)
  {
    return weight < 0.5f ? first : second;
  }
  return first + (second - first) * weight;
}

/// The lit test of the hit's own column (ReceiverDepthStep); the other columns are lit iff
/// z < depth.
inline bool HitColumnLit(float z, float depth)
{
  return z < depth + ReceiverDepthStep;
}

/// The march's reference: the brute force over every column of the two rows' interpolated
/// depth (lit at column i iff z < BetweenRows; HitColumnLit in the hit's column), as
/// ScatteringOracle MarchRay over one row.
double MarchRayBetweenRows(const RectifiedShadowMap& map, const OracleRay& ray, double sigmaT);

/// MarchRayBetweenRows through the tree of the ray's two rows: a node is lit where the ray's
/// depth lies below its minimum, in shadow at or above its maximum, descended otherwise; at
/// level 0 the depth between the rows decides, in the hit's column HitColumnLit. The same
/// integral, and the loop iterations it took (the bench's "hierarchy steps per pixel").
struct MinMaxMarch
{
  double Fraction = 0.0;
  int Steps = 0;
};
MinMaxMarch MarchRayMinMax(const MinMaxHierarchy& tree, const OracleRay& ray, double sigmaT);

} // namespace pss

#endif
