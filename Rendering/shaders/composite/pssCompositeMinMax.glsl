// Stage 3 of the min-max march (Chen et al. 2011), over pssRectifiedRay.glsl: each view ray
// through the min-max tree of the two rows around it (MinMaxHierarchy.h MarchRayMinMax, the
// same loop; RowsAround): a node whose minimum lies above the ray's depth is lit and adds the
// exact weight of its columns' stretch of the ray, one whose maximum lies at or below it is in
// shadow, a mixed one is descended, and at level 0 the depth between the rows (BetweenRows)
// decides; after a node the march climbs while the next column starts a larger node; the
// hit's own column, the receiver's, last (HitColumnLit).
#include "pssRectifiedRay.glsl"
uniform sampler2D pssMinMax; // RG32F, MinMaxRowWidth(columns) x rows
uniform int pssLevels;
uniform int pssLevelOffset[16]; // MinMaxLevelOffset
uniform float pssRowSilhouetteStep; // RowSilhouetteStep
uniform float pssReceiverDepthStep; // ReceiverDepthStep

// MinMaxHierarchy.h BetweenRows.
float pssBetweenRows(float first, float second, float weight)
{
  return abs(second - first) > pssRowSilhouetteStep ? (weight < 0.5 ? first : second)
                                                     : first + (second - first) * weight;
}

pssValue pssMarchMinMax(float rowCoordinate, float z, float start, float hit, vec4 form, float s,
  out int steps)
{
  int rows = textureSize(pssMinMax, 0).y;
  float u = rowCoordinate * float(rows) - 0.5; // RowsAround: row j's centre at j + 0.5
  float below = floor(u);
  int pair = clamp(int(below), 0, rows - 1); // the tree of rows pair and pair + 1
  float weight = below < 0.0 ? 0.0 : u - below;
  float tOrigin = pssFormDistance(form, start); // distances count from the ray's start
  int top = pssLevels - 1;
  int i = int(floor(start));
  int whole = int(floor(hit)); // the columns before the hit's own
  int level = 0;
  while (level < top && ((i >> level) & 1) == 0)
  {
    ++level;
  }
  pssValue fraction = pssValue(0.0);
  steps = 0;
  int most = 2 * pssColumns + 2; // a march visits at most every node twice
  while (i < whole && i < pssColumns && steps < most)
  {
    ++steps;
    int node = i >> level;
    int column = pssLevelOffset[level] + node;
    vec2 range = texelFetch(pssMinMax, ivec2(column, pair), 0).xy;
    int end = min((node + 1) << level, pssColumns);
    bool lit = level == 0 ? z < pssBetweenRows(range.x, range.y, weight) : z < range.x;
    if (!lit && level > 0 && z < range.y)
    {
      --level; // mixed: never at level 0, which decides
      continue;
    }
    if (lit)
    {
      int stop = min(end, whole);
      float ta = max(pssFormDistance(form, float(i)) - tOrigin, 0.0);
      float tb = float(stop) >= hit ? s : pssFormDistance(form, float(stop)) - tOrigin;
      fraction += pssValue(pssSegmentWeight(pssSigmaT, ta, tb));
    }
    i = end;
    while (level < top && ((i >> level) & 1) == 0)
    {
      ++level;
    }
  }
  // The hit's own column (HitColumnWeight): the receiver's texel.
  if (whole < pssColumns && float(whole) < hit)
  {
    vec2 depths = texelFetch(pssMinMax, ivec2(whole, pair), 0).xy;
    float depth = pssBetweenRows(depths.x, depths.y, weight);
    if (z < depth + pssReceiverDepthStep) // HitColumnLit
    {
      float ta = max(pssFormDistance(form, float(whole)) - tOrigin, 0.0);
      fraction += pssValue(pssSegmentWeight(pssSigmaT, ta, s));
    }
  }
  return fraction;
}

vec3 pssInScattered(vec3 origin, vec3 omega, float s)
{
  float row, z, start, hit;
  vec4 form;
  pssRayInMap(origin, omega, s, row, z, start, hit, form);
  int steps;
  pssValue fraction = pssMarchMinMax(row, z, start, hit, form, s, steps);
#ifdef PSS_HIERARCHY_STEPS
  return vec3(float(steps));
#else
#ifdef PSS_EPIPOLE_DISC
  fraction = pssEpipoleDisc(origin, omega, s, fraction); // one call site (pssRectifiedRay.glsl)
#endif
  return pssDirectionalInScattered(omega, fraction);
#endif
}
