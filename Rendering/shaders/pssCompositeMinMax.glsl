// Stage 3 of the min-max march (Chen et al. 2011), over pssRectifiedRay.glsl: each view ray
// through its row's min-max tree (MinMaxHierarchy.h MarchRayMinMax, the same loop): a node
// whose minimum lies above the ray's depth is lit and adds the exact weight of its columns'
// stretch of the ray, one whose maximum lies at or below it is in shadow, a mixed one is
// descended; after a node the march climbs while the next column starts a larger node.
#include "pssRectifiedRay.glsl"
uniform sampler2D pssMinMax; // RG32F, MinMaxRowWidth(columns) x rows
uniform int pssLevels;
uniform int pssLevelOffset[16]; // MinMaxLevelOffset

pssValue pssMarchMinMax(float rowCoordinate, float z, float start, float hit, vec4 form, float s,
  out int steps)
{
  int rows = textureSize(pssMinMax, 0).y;
  int row = clamp(int(rowCoordinate * float(rows)), 0, rows - 1);
  float tOrigin = pssFormDistance(form, start); // distances count from the ray's start
  int top = pssLevels - 1;
  int i = int(floor(start));
  int level = 0;
  while (level < top && ((i >> level) & 1) == 0)
  {
    ++level;
  }
  pssValue fraction = pssValue(0.0);
  steps = 0;
  int most = 2 * pssColumns + 2; // a march visits at most every node twice
  while (float(i) < hit && i < pssColumns && steps < most)
  {
    ++steps;
    int node = i >> level;
    vec2 range = texelFetch(pssMinMax, ivec2(pssLevelOffset[level] + node, row), 0).xy;
    int end = min((node + 1) << level, pssColumns);
    bool lit = z < range.x;
    if (!lit && z < range.y)
    {
      --level; // mixed: never at level 0, where min = max
      continue;
    }
    if (lit)
    {
      float ta = max(pssFormDistance(form, float(i)) - tOrigin, 0.0);
      float tb = float(end) >= hit ? s : pssFormDistance(form, float(end)) - tOrigin;
      fraction += pssValue(pssSegmentWeight(pssSigmaT, ta, tb));
    }
    i = end;
    while (level < top && ((i >> level) & 1) == 0)
    {
      ++level;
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
