#include "MinMaxHierarchy.h"

#include "ScatteringPhysics.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace pss
{

namespace
{
int NodesAt(int columns, int level)
{
  return (columns + (1 << level) - 1) >> level;
}

// The ray's distance from its start at column boundary u (an integer), its hit past it.
double DistanceAt(const OracleRay& ray, double hit, int u)
{
  return u >= hit ? ray.HitDistance : std::max(ray.Boundaries[u], 0.0);
}

// The last stretch of the ray, from the hit's own column's boundary to the hit, where the ray
// reaches into that column: its weight where HitColumnLit (depth: the column's, between rows).
double HitColumnWeight(const OracleRay& ray, double hit, int columns, double sigmaT,
  const std::function<float(int)>& depth)
{
  const int column = int(std::floor(hit));
  if (column >= columns || double(column) >= hit)
  {
    return 0.0;
  }
  return HitColumnLit(float(ray.Depth), depth(column))
    ? SegmentScatteringWeight(sigmaT, DistanceAt(ray, hit, column), ray.HitDistance)
    : 0.0;
}
}

int MinMaxLevelCount(int columns)
{
  int levels = 1;
  while (NodesAt(columns, levels - 1) > 1)
  {
    ++levels;
  }
  return levels;
}

int MinMaxLevelOffset(int columns, int level)
{
  int offset = 0;
  for (int l = 0; l < level; ++l)
  {
    offset += NodesAt(columns, l);
  }
  return offset;
}

int MinMaxRowWidth(int columns)
{
  return MinMaxLevelOffset(columns, MinMaxLevelCount(columns));
}

MinMaxHierarchy BuildMinMaxHierarchy(const RectifiedShadowMap& map)
{
  MinMaxHierarchy tree;
  tree.Columns = map.Columns;
  tree.Rows = map.Rows;
  tree.Width = MinMaxRowWidth(map.Columns);
  tree.Nodes.assign(std::size_t(tree.Width) * map.Rows, glm::vec2(0.0f));
  const int levels = MinMaxLevelCount(map.Columns);
  for (int row = 0; row < map.Rows; ++row)
  {
    glm::vec2* out = &tree.Nodes[std::size_t(row) * tree.Width];
    const int next = std::min(row + 1, map.Rows - 1);
    for (int i = 0; i < map.Columns; ++i)
    {
      out[i] = glm::vec2(map.At(i, row), map.At(i, next));
    }
    for (int l = 1; l < levels; ++l)
    {
      const glm::vec2* below = out + MinMaxLevelOffset(map.Columns, l - 1);
      glm::vec2* level = out + MinMaxLevelOffset(map.Columns, l);
      const int belowNodes = NodesAt(map.Columns, l - 1);
      for (int n = 0; n < NodesAt(map.Columns, l); ++n)
      {
        const glm::vec2 a = below[2 * n];
        const glm::vec2 b = 2 * n + 1 < belowNodes ? below[2 * n + 1] : a;
        // both components: level 0's two depths, a higher level's (min, max)
        level[n] = glm::vec2(std::min({ a.x, a.y, b.x, b.y }), std::max({ a.x, a.y, b.x, b.y }));
      }
    }
  }
  return tree;
}

RowPair RowsAround(double row, int rows)
{
  const double u = row - 0.5; // row j's centre is at j + 0.5
  const double below = std::floor(u);
  RowPair pair;
  pair.First = std::clamp(int(below), 0, rows - 1);
  pair.Second = std::min(pair.First + 1, rows - 1);
  pair.Weight = below < 0.0 ? 0.0 : u - below;
  return pair;
}

double MarchRayBetweenRows(const RectifiedShadowMap& map, const OracleRay& ray, double sigmaT)
{
  const RowPair rows = RowsAround(ray.Row, map.Rows);
  const double start = std::clamp(ray.StartColumn, 0.0, double(map.Columns));
  const double hit = std::clamp(ray.HitColumn, start, double(map.Columns));
  double fraction = 0.0;
  for (int i = int(std::floor(start)); i + 1 <= hit && i < map.Columns; ++i)
  {
    const float depth = BetweenRows(map.At(i, rows.First), map.At(i, rows.Second), float(rows.Weight));
    if (ray.Depth < depth)
    {
      fraction += SegmentScatteringWeight(sigmaT, DistanceAt(ray, hit, i), DistanceAt(ray, hit, i + 1));
    }
  }
  return fraction + HitColumnWeight(ray, hit, map.Columns, sigmaT, [&](int column) {
    return BetweenRows(map.At(column, rows.First), map.At(column, rows.Second), float(rows.Weight));
  });
}

MinMaxMarch MarchRayMinMax(const MinMaxHierarchy& tree, const OracleRay& ray, double sigmaT)
{
  MinMaxMarch result;
  const RowPair rows = RowsAround(ray.Row, tree.Rows);
  const double start = std::clamp(ray.StartColumn, 0.0, double(tree.Columns));
  const double hit = std::clamp(ray.HitColumn, start, double(tree.Columns));
  const int whole = int(std::floor(hit)); // the columns before the hit's own
  const int top = MinMaxLevelCount(tree.Columns) - 1;
  int i = int(std::floor(start));
  int level = 0;
  // Up while column i starts a larger node (to the root for i = 0).
  const auto climb = [&] {
    while (level < top && ((i >> level) & 1) == 0)
    {
      ++level;
    }
  };
  climb();
  while (i < whole && i < tree.Columns)
  {
    ++result.Steps;
    const int node = i >> level;
    const glm::vec2 range = tree.At(node, level, rows.First);
    const int end = std::min((node + 1) << level, tree.Columns);
    bool lit, shadowed;
    if (level == 0)
    {
      lit = ray.Depth < BetweenRows(range.x, range.y, float(rows.Weight));
      shadowed = !lit;
    }
    else
    {
      lit = ray.Depth < range.x;
      shadowed = ray.Depth >= range.y;
    }
    if (!lit && !shadowed)
    {
      --level; // mixed: never at level 0, which decides
      continue;
    }
    if (lit)
    {
      result.Fraction += SegmentScatteringWeight(
        sigmaT, DistanceAt(ray, hit, i), DistanceAt(ray, hit, std::min(end, whole)));
    }
    i = end;
    climb();
  }
  result.Fraction += HitColumnWeight(ray, hit, tree.Columns, sigmaT, [&](int column) {
    const glm::vec2 depths = tree.At(column, 0, rows.First);
    return BetweenRows(depths.x, depths.y, float(rows.Weight));
  });
  return result;
}

} // namespace pss
