// Stage 1b (Sec. 3.2, Baran et al. 2010): resample the light's standard shadow map into the
// rectified shadow map. Texel (column, row) is the light ray (phi, r) of slice phi at distance
// r from the light axis through the eye; it stores the rectified depth of the angle theta_b at
// which the eye sees that light ray's first blocker (ReprojectionRectification::ToRectified).
// No blocker: depth 1, lit for every view ray.
#include "pssRectifiedTexel.glsl"
#include "pssLightDepth.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(r32f, binding = 0) uniform writeonly image2D pssRectifiedShadowMap;
uniform float pssVNear; // the light's depth range (LightShadowProjection DepthToV)
uniform float pssVFar;
uniform int pssHasBlockers;

void main()
{
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (texel.x >= pssColumns || texel.y >= pssRows)
  {
    return;
  }
  float depth = 1.0;
  if (pssHasBlockers != 0)
  {
    float r = pssColumnCentre(texel.x) * pssRMax;
    vec3 p = r * pssSliceDirection(texel.y); // on the eye's plane, v = 0
    vec4 clip = pssLightEyeToClip * vec4(p, 1.0);
    float d = pssLightDepthAt(0.5 * clip.xy + 0.5, textureSize(pssLightDepth, 0));
    if (d < 1.0)
    {
      float vBlocker = pssVNear + d * (pssVFar - pssVNear); // LightShadowProjection DepthToV
      float thetaBlocker = atan(r, vBlocker);
      depth = pssBlockerDepth(thetaBlocker);
    }
  }
  imageStore(pssRectifiedShadowMap, texel, vec4(depth));
}
