// Stage 2 of the min-max march (Chen et al. 2011; MinMaxHierarchy.h BuildMinMaxHierarchy):
// one invocation per rectified row writes its levels side by side, level 0 the map itself,
// node n of level l the min and max of nodes 2n and 2n + 1 of level l - 1 (n alone at an odd
// end). An invocation reads back only what it wrote itself, which it sees in program order.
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
  for (int i = 0; i < pssColumns; ++i)
  {
    float d = texelFetch(pssRectifiedShadowMap, ivec2(i, row), 0).r;
    imageStore(pssMinMax, ivec2(i, row), vec4(d, d, 0.0, 0.0));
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
      imageStore(pssMinMax, ivec2(offset + n, row), vec4(min(a.x, b.x), max(a.y, b.y), 0.0, 0.0));
    }
    below = offset;
    offset += nodes;
    nodesBelow = nodes;
  }
}
