// The adaptive quality mode's signal (AdaptiveQuality.h, RowShadowEdges): one invocation per
// rectified row counts the depth steps between neighbouring texels larger than
// pssEdgeDepthStep, each weighted by the medium's transmittance from the eye along the row's
// reference ray. Runs after stage 1, before the prefilter, when the quality is adaptive.
#include "pssScatteringCommon.glsl"
layout(local_size_x = 64) in;
uniform sampler2D pssRectifiedShadowMap;
layout(std430, binding = 2) readonly buffer pssRowRays
{
  vec4 pssRowRay[];
};
layout(std430, binding = 4) writeonly buffer pssRowEdges
{
  float pssRowEdge[];
};
uniform int pssColumns;
uniform int pssRows;
uniform float pssSigmaT;
uniform float pssEdgeDepthStep;

void main()
{
  int row = int(gl_GlobalInvocationID.x);
  if (row >= pssRows)
  {
    return;
  }
  vec4 ray = pssRowRay[row];
  float edges = 0.0;
  float previous = min(texelFetch(pssRectifiedShadowMap, ivec2(0, row), 0).r, 1.0);
  for (int i = 1; i < pssColumns; ++i)
  {
    float z = min(texelFetch(pssRectifiedShadowMap, ivec2(i, row), 0).r, 1.0);
    if (abs(z - previous) > pssEdgeDepthStep)
    {
      edges += exp(-pssSigmaT * pssFormDistance(ray, float(i)));
    }
    previous = z;
  }
  pssRowEdge[row] = edges;
}
