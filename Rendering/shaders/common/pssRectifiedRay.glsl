// The rectified shadow map as the composite of each method over it sees a view ray (stage 3;
// the prefiltered method's pssCompositePrefiltered.glsl, the min-max march's
// pssCompositeMinMax.glsl): the rectification's uniforms, a ray's row, depth, hit column and
// texel distances (Rectification ToRectified), each row's reference ray, and the epipole disc.
#include "pssScatteringCommon.glsl"
#include "pssCompositeCommon.glsl"
#include "pssSceneLight.glsl"
#ifdef PSS_EPIPOLE_DISC
#include "pssShadowMarch.glsl"
#endif
// The rectification's values (Rectified/RectifiedRayBlock.h, pss::RectifiedRayForm): the epipolar
// slices' frame and bounds (the reprojection's, and around a positional light its slices
// along pssSliceAxis = (E - P) / D, its columns the angle of a light ray at the light in steps
// of pssBetaStep); the matrix from eye-relative world to the rectified map's clip space and
// the linear one's near and far planes; the parallel one's texel length along every ray. The
// kind is compiled in (PSS_RECTIFICATION_KIND, one of the PSS_RECTIFICATION_* names that
// pss::gl::RectificationKindDefines emits from the core's RectificationKind), so that a frame
// runs only its own.
#include "pssRectifiedRayBlock.glsl"
const int pssRectificationKind = PSS_RECTIFICATION_KIND;

// EpipolarGeometry WrapAngle, to [-pi, pi).
float pssWrapAngle(float a)
{
  return a - 2.0 * pssPi * floor((a + pssPi) / (2.0 * pssPi));
}


// The column of the point at distance t along a ray from the eye, around a positional light
// (PositionalRectification ToRectified).
float pssPositionalColumn(vec3 origin, vec3 omega, float t)
{
  vec3 q = origin + t * omega - pssLightPosition;
  float beta = acos(clamp(dot(q, pssSliceAxis) / max(length(q), 1e-30), -1.0, 1.0));
  return min(beta / pssBetaStep, float(pssColumns));
}

// A view ray in the rectified map (Rectification ToRectified): its row (normalised), depth z,
// the columns of its start and of its hit at distance s (in texels), and its texel distances
// (from column 0; from the eye, where the ray starts at column 0).
void pssRayInMap(vec3 origin, vec3 omega, float s, out float row, out float z, out float start,
  out float hit, out vec4 form)
{
  float columns = float(pssColumns);
  start = 0.0;
  if (pssRectificationKind == PSS_RECTIFICATION_PARALLEL)
  {
    // Affine (ParallelRectification): row and depth at the origin, uniform columns.
    vec4 c = pssRectification * vec4(origin, 1.0);
    row = 0.5 * (c.y + 1.0);
    z = 0.5 * (c.z + 1.0);
    start = clamp(0.5 * (c.x + 1.0), 0.0, 1.0) * columns;
    hit = min(start + s / pssTexelLength, columns);
    form = vec4(0.0, pssTexelLength, 1.0, 0.0);
    return;
  }
  if (pssRectificationKind == PSS_RECTIFICATION_LINEAR)
  {
    // Row and depth are constant along the ray: read them at distance 1 (LinearRectification).
    vec4 c = pssRectification * vec4(omega, 1.0);
    row = 0.5 * (c.y / c.w + 1.0);
    z = 0.5 * (c.z / c.w + 1.0);
    float wb = max(c.w, 1e-30); // omega . b, > 0 on the whole frustum
    // Inverse of LinearRectification DepthAtColumn at w = s wb; the eye's stretch is column 0.
    hit = clamp((pssFar - pssFar * pssNear / (s * wb)) / (pssFar - pssNear), 0.0, 1.0) * columns;
    form = vec4(pssFar * pssNear / wb, 0.0, pssFar, -(pssFar - pssNear) / columns);
    return;
  }
  vec3 axis = pssRectificationKind == PSS_RECTIFICATION_POSITIONAL ? pssSliceAxis : pssLight;
  float cosTheta = clamp(dot(omega, axis), -1.0, 1.0);
  float theta = acos(cosTheta);
  float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
  float phi = atan(dot(omega, pssFrameE2), dot(omega, pssFrameE1));
  row = (pssWrapAngle(phi - pssPhiMid) + 0.5 * pssPhiRange) / pssPhiRange;
  z = pssDepthOfTheta(theta, pssThetaMax, pssThetaSpan, pssMargin);
  if (pssRectificationKind == PSS_RECTIFICATION_POSITIONAL)
  {
    // PositionalRectification: the hit's light ray, by its angle beta to the axis at the light.
    hit = pssPositionalColumn(origin, omega, s);
    form = vec4(pssLightDistance, pssBetaStep, theta, 0.0);
    return;
  }
  // ReprojectionRectification: r = t sin(theta), uniform in r.
  float texelLength = sinTheta > 0.0 ? min(pssRMax / (columns * sinTheta), 1e30) : 1e30;
  hit = min(s / texelLength, columns);
  form = vec4(0.0, texelLength, 1.0, 0.0);
}

// Each row's reference-ray texel distances, the form the prefilter weighted the row with
// (RGBA32F, rows x 1; pssPrefilter.comp.glsl's pssRowRay). The nearest row's.
uniform sampler2D pssRowForms;
vec4 pssRowForm(float row)
{
  int rows = textureSize(pssRowForms, 0).x;
  return texelFetch(pssRowForms, ivec2(clamp(int(row * float(rows)), 0, rows - 1), 0), 0);
}

#ifdef PSS_EPIPOLE_DISC
// EpipoleDisc.h: near either end of the light's axis the rectification collapses; there the
// ray is marched over the light's standard shadow map (pssShadowMarch.glsl), blended with the
// estimate from the rectified map over the disc's outer quarter (EpipoleMarchWeight). Call it
// once, on the estimate: a SIMD rasteriser (llvmpipe) runs a branch's straight-line code for
// every lane, and a second, inlined copy of the prefiltered estimate inside the branch cost
// 35% of the composite everywhere (960x540, the spheres with the light behind: 175 against
// 130 ms); the march's loop is skipped where no lane of a group needs it.
// pssEpipoleRadius (radians), pssEpipoleInner (where the blend starts) and pssEpipoleSteps
// are the block's.

pssValue pssEpipoleDisc(vec3 origin, vec3 omega, float s, pssValue fraction)
{
  float angle = atan(length(cross(omega, pssLight)), abs(dot(omega, pssLight)));
  float w = clamp((pssEpipoleRadius - angle) / (pssEpipoleRadius - pssEpipoleInner), 0.0, 1.0);
  if (w > 0.0)
  {
#ifdef PSS_DENSITY_VOLUME
    float weights = pssMarchedTransmittance; // the surface's, blended as the light is
#endif
    fraction = mix(fraction, pssMarchedFraction(origin, omega, s, pssEpipoleSteps, true), w);
#ifdef PSS_DENSITY_VOLUME
    pssMarchedTransmittance = weights >= 0.0 ? mix(weights, pssMarchedTransmittance, w) : pssMarchedTransmittance;
#endif
  }
  return fraction;
}
#endif
