// Stage 1b around a positional light (Sec. 6.2, PositionalRectification): resample the light's
// cube-face shadow maps into the rectified shadow map. Texel (column, row) is the light ray
// leaving the light at angle beta to the slice axis L = (E - P) / D in slice phi; it stores the
// rectified depth of the angle theta_b at which the eye sees that light ray's first blocker.
// No blocker, or a face the light does not reach: depth 1, lit for every view ray.
#include "pssRectifiedTexel.glsl"
#include "pssShadowFaces.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(r32f, binding = 0) uniform writeonly image2D pssRectifiedShadowMap;
uniform vec3 pssLightPosition; // eye-relative

void main()
{
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (texel.x >= pssColumns || texel.y >= pssRows)
  {
    return;
  }
  float beta = pssColumnCentre(texel.x) * pssBetaMax;
  vec3 e = pssSliceDirection(texel.y);
  vec3 direction = cos(beta) * pssSliceAxis + sin(beta) * e; // from the light
  float depth = 1.0;
  int face = pssCubeFace(direction);
  int slot = pssFaceSlot[face];
  if (slot >= 0)
  {
    mat4 m = pssFaceEyeToClip[face];
    vec4 a = m * vec4(pssLightPosition, 1.0);
    vec4 b = m * vec4(direction, 0.0);
    vec4 clip = a + b; // a point one unit along the light ray: its texel in the face
    vec2 uv = 0.5 * clip.xy / clip.w + 0.5;
    if (clip.w > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0))))
    {
      float d = pssFaceDepthAt(slot, uv);
      if (d < 1.0)
      {
        // The blocker's distance u along the light ray: (a.z + u b.z) / (a.w + u b.w) = z_ndc.
        float zn = 2.0 * d - 1.0;
        float u = (a.z - zn * a.w) / (zn * b.w - b.z);
        vec3 blocker = pssLightPosition + max(u, 0.0) * direction;
        float thetaBlocker = atan(length(cross(blocker, pssSliceAxis)), dot(blocker, pssSliceAxis));
        depth = pssBlockerDepth(thetaBlocker);
      }
    }
  }
  imageStore(pssRectifiedShadowMap, texel, vec4(depth));
}
