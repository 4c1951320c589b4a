#ifndef pss_MinMaxHierarchy_h
#define pss_MinMaxHierarchy_h
/**
 * @file MinMaxHierarchy.h
 * @brief The paper's peer: 1D min-max mipmap ray marching (Chen, Baran, Durand, Jarosz 2011)
 *        over the rectified shadow map, the baseline of vtkMinMaxScatteringPass.
 *
 * In the rectified map a view ray keeps one depth z along its row and is lit at column i iff
 * z < z_i (ScatteringOracle MarchRay). Chen et al. build, per epipolar row, a binary tree of
 * the minimum and maximum blocker depth over 2^l columns: where z lies below a node's minimum
 * the node's whole interval is lit and adds its exact weight at once (the weights telescope:
 * exp(-sigma_t t_a) - exp(-sigma_t t_b)); where z lies at or above its maximum the interval is
 * in shadow and adds nothing; otherwise the march descends. The result equals the brute-force
 * march over the same map (MarchRay) up to round-off, in a number of steps that grows with
 * the shadow edges the ray crosses, not with the columns.
 *
 * Layout (the GPU's pssBuildMinMax.comp.glsl and pssCompositeMinMax.glsl use the same): a
 * row's levels side by side, level 0 (the map itself) at [0, C), level l at
 * [MinMaxLevelOffset(C, l), + ceil(C / 2^l)), C columns; MinMaxLevelCount levels, the last a
 * single node.
 */

#include "ScatteringOracle.h"

#include <glm/glm.hpp>

#include <vector>

namespace pss
{

/// Levels of a row of @p columns (level 0 included): the last has a single node.
int MinMaxLevelCount(int columns);
/// Where level @p level starts in a row of the side-by-side layout.
int MinMaxLevelOffset(int columns, int level);
/// Texels per row of the layout: the sum of every level's nodes (< 2 columns + levels).
int MinMaxRowWidth(int columns);

/// The min-max mipmap of every row of a rectified shadow map.
struct MinMaxHierarchy
{
  int Columns = 0;
  int Rows = 0;
  int Width = 0;                 ///< MinMaxRowWidth(Columns)
  std::vector<glm::vec2> Nodes;  ///< (min, max), Rows x Width
  const glm::vec2& At(int node, int level, int row) const
  {
    return this->Nodes[std::size_t(row) * this->Width + MinMaxLevelOffset(this->Columns, level) + node];
  }
};

/// Builds it (as the GPU's compute pass does): level 0 is the map; node n of level l is the
/// min and max of nodes 2n and 2n + 1 of level l - 1 (n alone at an odd end).
MinMaxHierarchy BuildMinMaxHierarchy(const RectifiedShadowMap& map);

/// MarchRay through the hierarchy: the same integral, and the loop iterations it took
/// (the bench's "hierarchy steps per pixel").
struct MinMaxMarch
{
  double Fraction = 0.0;
  int Steps = 0;
};
MinMaxMarch MarchRayMinMax(const MinMaxHierarchy& tree, const OracleRay& ray, double sigmaT);

} // namespace pss

#endif
