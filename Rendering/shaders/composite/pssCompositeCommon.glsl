// Stage 3, shared by every pass: the composite of docs/physics.md,
// L = L_surface exp(-sigma_t s) + E sigma_s f Integral_0^s exp(-sigma_t t) V dt, over each
// pixel's view ray (pssViewRay.glsl), the transmittances the medium's (pssMedium.glsl).
// The pass provides vec3 pssInScattered(vec3 origin, vec3 omega, float s), the in-scattered
// radiance along the ray from origin (eye-relative: 0 for a perspective camera, the pixel's
// point on the camera plane for a parallel one); for a directional light, through
// pssDirectionalInScattered from the scattered fraction of the oracle (ScatteringOracle
// EvaluateRay).
#include "pssScatteringCommon.glsl"
#include "pssLightPattern.glsl"
#include "pssViewRay.glsl"
#include "pssMedium.glsl"
uniform sampler2D pssSceneColor;

// ScatteringPhysics HenyeyGreensteinPhase (isotropic for g = 0).
float pssPhase(float g, float cosTheta)
{
  float denom = 1.0 + g * g - 2.0 * g * clamp(cosTheta, -1.0, 1.0);
  return (1.0 - g * g) / (4.0 * pssPi * denom * sqrt(denom));
}

// The pass's in-scattered radiance along the ray (the composite's second term).
vec3 pssInScattered(vec3 origin, vec3 omega, float s);

// A directional light's in-scattering from the pass's scattered fraction: E, albedo and the
// scale times the phase, which is the same all along the ray (the fraction per channel with a
// light pattern, pssLightPattern.glsl).
vec3 pssDirectionalInScattered(vec3 omega, pssValue fraction)
{
  // cos of the angle between the light's travel and the direction towards the camera.
  return pssRadianceScale * pssPhase(pssAnisotropy, dot(pssLight, -omega)) * fraction;
}

// The composite's output for the pixel, from its in-scattered radiance.
void pssWriteComposite(ivec2 pixel, vec3 inscatter, vec3 origin, vec3 omega, float s, float depth)
{
  vec4 surface = texelFetch(pssSceneColor, pssViewportOrigin + pixel, 0);
  if (pssAdditive != 0)
  {
    gl_FragData[0] = vec4(inscatter, 0.0); // blended with GL_ONE, GL_ONE
    gl_FragDepth = depth;
    return;
  }
  // The medium over the scene, as premultiplied "over": colour T rgb + L_in, and coverage
  // 1 - T (1 - a), so that what is composited behind it later shows through by T. In one
  // process VTK's background is in the colour already; under IceT (ParaView in parallel) the
  // composited image has a transparent background that ParaView adds after this pass, and
  // with alpha a alone it came through undimmed.
  float transmittance = pssViewTransmittance(origin, omega, s);
  gl_FragData[0] = pssScatteringOnly != 0
    ? vec4(inscatter, 1.0)
    : vec4(surface.rgb * transmittance + inscatter, 1.0 - transmittance * (1.0 - surface.a));
  gl_FragDepth = depth;
}

// The composite of a pixel that evaluates its own ray (ImageSampleDistance 1).
void pssComposite(vec2 tc)
{
  ivec2 pixel = pssQuadPixel(tc, pssViewportSize);
  vec3 origin;
  vec3 omega;
  float s;
  float depth;
  pssPixelRay(pixel, origin, omega, s, depth);
  pssWriteComposite(pixel, pssInScattered(origin, omega, s), origin, omega, s, depth);
}

// ImageSampleDistance f > 1. The low-resolution pass: texel q evaluates the ray of its sample
// pixel (DepthAwareUpsampling.h SamplePixel), and keeps the ray's length.
void pssEvaluateLowResolution(vec2 tc)
{
  ivec2 q = pssQuadPixel(tc, pssLowResolutionSize);
  ivec2 pixel = min(q * pssSampleDistance + pssSampleDistance / 2, pssViewportSize - 1);
  vec3 origin;
  vec3 omega;
  float s;
  float depth;
  pssPixelRay(pixel, origin, omega, s, depth);
  gl_FragData[0] = vec4(pssInScattered(origin, omega, s), s);
}

// ImageSampleDistance f > 1, the full-resolution pass: each pixel the blend of the
// low-resolution texture, but for those pssFindSilhouettes.comp.glsl listed (their flag set),
// which the composite's full program draws as points, each evaluating its own ray. The list
// decides alone, so that a further light's additive composite adds every pixel once.
uniform sampler2D pssSilhouetteFlags;
void pssCompositeUpsampled(vec2 tc)
{
  ivec2 pixel = pssQuadPixel(tc, pssViewportSize);
  if (texelFetch(pssSilhouetteFlags, pixel, 0).r > 0.5)
  {
    discard;
  }
  vec3 origin;
  vec3 omega;
  float s;
  float depth;
  pssPixelRay(pixel, origin, omega, s, depth);
  vec3 inscatter;
  pssUpsampledInScattering(pixel, s, inscatter);
  pssWriteComposite(pixel, inscatter, origin, omega, s, depth);
}
