// Each pixel's view ray, and ImageSampleDistance's blend of the in-scattering evaluated at one
// pixel per block (DepthAwareUpsampling.h): shared by the composite's fragment programs
// (pssCompositeCommon.glsl) and the compute pass that lists the pixels evaluating their own
// ray (pssFindSilhouettes.comp.glsl). The frame's values are the frame block's
// (Frame/FrameBlock.h): the camera, the medium, the viewport, the sample distance.
#include "pssFrameBlock.glsl"
uniform sampler2D pssSceneDepth;
// ImageSampleDistance f > 1 (DepthAwareUpsampling.h): the in-scattering evaluated at one pixel
// of each f x f block into pssLowResolution (rgb, its ray's length s in a).
uniform sampler2D pssLowResolution;

// The view ray of the viewport's pixel (CameraFrustum PixelOrigin, PixelDirection): its origin
// relative to the eye, its unit direction and the distance s from the origin to its first
// surface, or to the far plane, or MaxDistance where that is shorter. The scene's textures
// cover the window: the pixel's window position addresses them (the viewport need not start
// at 0).
void pssPixelRay(ivec2 pixel, out vec3 origin, out vec3 omega, out float s, out float depth)
{
  depth = texelFetch(pssSceneDepth, pssViewportOrigin + pixel, 0).r;
  vec2 tc = (vec2(pixel) + 0.5) / vec2(pssViewportSize);
  vec4 p = pssClipToEye * vec4(2.0 * tc - 1.0, 2.0 * depth - 1.0, 1.0);
  vec3 ray = p.xyz / p.w;
  if (pssParallel != 0)
  {
    omega = pssViewDirection;
    s = dot(ray, omega);
    origin = ray - s * omega; // on the camera plane through the eye
  }
  else
  {
    origin = vec3(0.0);
    s = length(ray);
    omega = ray / s;
  }
  if (pssMaxDistance > 0.0)
  {
    s = min(s, pssMaxDistance);
  }
}

// The fragment's pixel of a quad over @p size pixels, from its texture coordinate @p tc (VTK's
// quad binds it and fails where a program leaves it unused): gl_FragCoord.xy less the
// viewport's origin.
ivec2 pssQuadPixel(vec2 tc, ivec2 size)
{
  return min(ivec2(tc * vec2(size)), size - 1);
}

// One axis of DepthAwareUpsampling.h UpsamplingTapsOf: the texels at and after the pixel's
// texel coordinate, and the weight of the second.
void pssAxisTaps(int p, int lowSize, out ivec2 taps, out float f)
{
  float u = float(p - pssSampleDistance / 2) / float(pssSampleDistance);
  int q = int(floor(u));
  f = u - float(q);
  taps = clamp(ivec2(q, q + 1), ivec2(0), ivec2(lowSize - 1));
}

// The blend of the low-resolution in-scattering around the pixel, each tap with its bilinear
// weight where its ray ends near the pixel's along the optical depth, else 0, normalised
// (DepthAwareWeights, UpsampledValue); false where no tap is near: the pixel then evaluates
// its own ray, and @p inscatter is the nearest tap's (by the ray's length), for a pixel that
// cannot.
bool pssUpsampledInScattering(ivec2 pixel, float s, out vec3 inscatter)
{
  ivec2 tx;
  ivec2 ty;
  float fx;
  float fy;
  pssAxisTaps(pixel.x, pssLowResolutionSize.x, tx, fx);
  pssAxisTaps(pixel.y, pssLowResolutionSize.y, ty, fy);
  inscatter = vec3(0.0);
  float sum = 0.0;
  vec3 nearest = vec3(0.0);
  float nearestGap = 3.0e38;
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 2; ++i)
    {
      vec4 tap = texelFetch(pssLowResolution, ivec2(tx[i], ty[j]), 0);
      float gap = abs(tap.a - s);
      float w = pssSigmaT * gap <= pssUpsamplingTolerance
        ? (i == 0 ? 1.0 - fx : fx) * (j == 0 ? 1.0 - fy : fy) : 0.0;
      inscatter += w * tap.rgb;
      sum += w;
      if (gap < nearestGap)
      {
        nearestGap = gap;
        nearest = tap.rgb;
      }
    }
  }
  inscatter = sum > 0.0 ? inscatter / sum : nearest;
  return sum > 0.0;
}
