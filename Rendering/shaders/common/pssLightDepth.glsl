// The directional light's standard shadow map (Sec. 3.2), the one lookup of every stage that
// reads it (the ray march, the epipole disc, the reprojection's resampling): the depth of the
// first blocker at uv in [0, 1)^2 of the light's clip space, nearest texel; outside the map
// there is no blocker (pssNoBlocker).
uniform sampler2D pssLightDepth;
uniform mat4 pssLightEyeToClip; // eye-relative world position to the light map's clip space
const float pssNoBlocker = 1e30;

// @p size: textureSize(pssLightDepth, 0), which a loop takes once (llvmpipe does not hoist it).
float pssLightDepthAt(vec2 uv, ivec2 size)
{
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0))))
  {
    return pssNoBlocker;
  }
  return texelFetch(pssLightDepth, ivec2(uv * vec2(size)), 0).r;
}
