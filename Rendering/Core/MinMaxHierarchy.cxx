#include "MinMaxHierarchy.h"

#include "ScatteringPhysics.h"

#include <algorithm>
#include <cmath>

namespace pss
{

namespace
{
int NodesAt(int columns, int level)
{
  return (columns + (1 << level) - 1) >> level;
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
    for (int i = 0; i < map.Columns; ++i)
    {
      out[i] = glm::vec2(map.At(i, row));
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
        level[n] = glm::vec2(std::min(a.x, b.x), std::max(a.y, b.y));
      }
    }
  }
  return tree;
}

MinMaxMarch MarchRayMinMax(const MinMaxHierarchy& tree, const OracleRay& ray, double sigmaT)
{
  MinMaxMarch result;
  const int row = std::clamp(int(std::floor(ray.Row)), 0, tree.Rows - 1);
  const double start = std::clamp(ray.StartColumn, 0.0, double(tree.Columns));
  const double hit = std::clamp(ray.HitColumn, start, double(tree.Columns));
  const int top = MinMaxLevelCount(tree.Columns) - 1;
  // The ray's distance at column boundary u (an integer), its start and its hit: MarchRay's.
  const auto distance = [&](int u) {
    return u >= hit ? ray.HitDistance : std::max(ray.Boundaries[u], 0.0);
  };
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
  while (i < hit && i < tree.Columns)
  {
    ++result.Steps;
    const int node = i >> level;
    const glm::vec2 range = tree.At(node, level, row);
    const int end = std::min((node + 1) << level, tree.Columns);
    const bool lit = ray.Depth < range.x;
    const bool shadowed = ray.Depth >= range.y;
    if (!lit && !shadowed)
    {
      --level; // mixed: never at level 0, where min = max
      continue;
    }
    if (lit)
    {
      result.Fraction += SegmentScatteringWeight(sigmaT, distance(i), distance(end));
    }
    i = end;
    climb();
  }
  return result;
}

} // namespace pss
