// Stage 2 of the min-max march (Chen et al. 2011; MinMaxHierarchy.h BuildMinMaxHierarchy):
// one invocation per pair of neighbouring rectified rows (row, row + 1; the last row with
// itself) writes its levels side by side, level 0 the two rows' depths, node n of level l the
// min and max of nodes 2n and 2n + 1 of level l - 1 (n alone at an odd end). An invocation
// reads back only what it wrote itself, which it sees in program order.
layout(local_size_x = 64) in;
uniform sampler2D pssRectifiedShadowMap;
layout(rg32f, binding = 0) uniform coherent image2D pssMinMax;
uniform int pssColumns;
uniform int pssRows;
uniform int pssLevels;

void main()
{
  int row = int(gl_GlobalInvocationID.x);
  if (row >= pssRows)
  {
    return;
  }
  int next = min(row + 1, pssRows - 1);
  for (int i = 0; i < pssColumns; ++i)
  {
    float d = texelFetch(pssRectifiedShadowMap, ivec2(i, row), 0).r;
    float e = texelFetch(pssRectifiedShadowMap, ivec2(i, next), 0).r;
    imageStore(pssMinMax, ivec2(i, row), vec4(d, e, 0.0, 0.0));
  }
  int below = 0;
  int nodesBelow = pssColumns;
  int offset = pssColumns;
  for (int l = 1; l < pssLevels; ++l)
  {
    int nodes = (nodesBelow + 1) / 2;
    for (int n = 0; n < nodes; ++n)
    {
      vec2 a = imageLoad(pssMinMax, ivec2(below + 2 * n, row)).xy;
      vec2 b = 2 * n + 1 < nodesBelow ? imageLoad(pssMinMax, ivec2(below + 2 * n + 1, row)).xy : a;
      // min and max of both components: level 0's two depths, a higher level's (min, max)
      float lo = min(min(a.x, a.y), min(b.x, b.y));
      float hi = max(max(a.x, a.y), max(b.x, b.y));
      imageStore(pssMinMax, ivec2(offset + n, row), vec4(lo, hi, 0.0, 0.0));
    }
    below = offset;
    offset += nodes;
    nodesBelow = nodes;
  }
}
