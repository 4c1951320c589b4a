// Stage 2 (Sec. 4.1, 5): one invocation per rectified row and region. Along the row, the
// Fourier basis of each texel's depth (Appendix A) enters a running transmittance-weighted
// average: the normalised prefix sums, written into the filtered-basis textures
// (ScatteringOracle PrefilterRow). Sums are kept in fp32 whatever the storage precision.
// PSS_LAYERS (M/2) and PSS_IMAGE_FORMAT are defined by the pass. With a light pattern
// (PSS_PATTERNED, Sec. 6.2) each texel's basis is weighted by the pattern on its light ray, one
// set of layers per colour channel (layer l + c PSS_LAYERS; one set for a grey pattern), and the
// layer after them holds the running average of the pattern itself (the constant term of the
// series). With graded volume shadows (PSS_VOLUME_TRANSMITTANCE) each texel's basis is that of
// its visibility through the volumes (pssGradedBasis).
#include "pssScatteringCommon.glsl"
#include "pssFourierBasis.glsl"
#include "pssLightPattern.glsl"
layout(local_size_x = 64) in;
// The rectified shadow map: the R32F texture of the reprojection, or the depth texture the
// linear rectification rendered directly (both read texel by texel).
uniform sampler2D pssRectifiedShadowMap;
layout(PSS_IMAGE_FORMAT, binding = 1) uniform writeonly image2DArray pssFilteredBasis;
// Per row, the reference ray's distances at the texel boundaries as a form (pssFormDistance):
// uniform steps Delta_opt for the reprojection rectification (Sec. 4.1), a projective
// (harmonic) sequence for the linear one (Sec. 6.1), the law of sines around a positional
// light (Sec. 6.2). Boundary 0 is the eye.
layout(std430, binding = 2) readonly buffer pssRowRays
{
  vec4 pssRowRay[];
};
#if defined(PSS_PATTERNED) || defined(PSS_VOLUME_TRANSMITTANCE)
// Per row, the reference ray's origin (eye-relative) and direction: the texel's light ray
// runs through the reference ray's point at the texel's centre.
layout(std430, binding = 3) readonly buffer pssRowLines
{
  vec4 pssRowLine[];
};
#endif
#ifdef PSS_PATTERNED
const int pssChannels = pssPatternChannels;
#else
const int pssChannels = 1;
#endif
#ifdef PSS_VOLUME_TRANSMITTANCE
#include "pssRectifiedDepth.glsl" // its block holds pssColumns and pssRows
#include "pssVolumeTransmittance.glsl"
#else
uniform int pssColumns;
uniform int pssRows;
#endif
uniform int pssRegions;
uniform int pssRegionStart[4];
uniform float pssSigmaT;
uniform float pssEmptyDepth; // ScatteringOracle EmptyTexelDepth: 1 - offset / M

#ifdef PSS_VOLUME_TRANSMITTANCE
uniform vec3 pssLightAxis; // the direction the light travels, for the reprojection's depth
vec4 pssGraded[PSS_LAYERS];

// FourierBasis of depth z times weight, added to pssGraded.
void pssAddStepBasis(float z, float weight)
{
  pssFourierAngles angles = pssFourierStart(z);
  for (int l = 0; l < PSS_LAYERS; ++l)
  {
    pssGraded[l] += weight * pssFourierLayer(angles).yxwz;
  }
}

// VolumeVisibility TexelVisibilitySteps and FourierBasisOfSteps: the visibility of the texel
// whose light ray runs through eye-relative point x and whose surface is at depth zi, as steps
// of the light the volumes hold back along its column (PSS_VOLUME_STEPS M per unit depth,
// each at its middle), then the rest at the surface; their bases summed into pssGraded.
void pssGradedBasis(vec3 x, float zi)
{
  for (int l = 0; l < PSS_LAYERS; ++l)
  {
    pssGraded[l] = vec4(0.0);
  }
  float rest = 1.0;
  vec2 uv;
  vec3 near, far;
  if (pssTransmittanceColumn(x, uv, near, far))
  {
    float zNear = pssRectifiedDepthAt(near, pssLightAxis);
    if (zi > zNear)
    {
      float m = float(2 * PSS_LAYERS);
      float steps = ceil(PSS_VOLUME_STEPS * m * abs(pssRectifiedDepthAt(far, pssLightAxis) - zNear));
      int count = steps >= 1.0 ? int(min(steps, PSS_VOLUME_STEPS * m)) : 1; // NaN: 1, as the core
      float h = 0.5 / float(textureSize(pssVolumeTransmittance, 0).z);
      for (int j = 0; j < count; ++j)
      {
        float middle = pssRectifiedDepthAt(mix(near, far, (float(j) + 0.5) / float(count)), pssLightAxis);
        if (middle >= zi)
        {
          break; // the surface holds back what is left
        }
        float t = texture(pssVolumeTransmittance, vec3(uv, mix(h, 1.0 - h, float(j + 1) / float(count)))).r;
        pssAddStepBasis(middle, rest - t);
        rest = t;
      }
    }
  }
  pssAddStepBasis(zi, rest);
}
#endif


void main()
{
  int id = int(gl_GlobalInvocationID.x);
  if (id >= pssRows * pssRegions)
  {
    return;
  }
  int row = id % pssRows;
  int region = id / pssRows;
  int begin = pssRegionStart[region];
  int end = pssRegionStart[region + 1];
  vec4 ray = pssRowRay[row];
  float tStart = pssFormDistance(ray, float(begin));
  float tPrev = tStart;
  vec4 average[PSS_LAYERS * pssChannels];
  for (int l = 0; l < PSS_LAYERS * pssChannels; ++l)
  {
    average[l] = vec4(0.0);
  }
#if defined(PSS_PATTERNED) || defined(PSS_VOLUME_TRANSMITTANCE)
  vec3 lineOrigin = pssRowLine[2 * row].xyz, lineDirection = pssRowLine[2 * row + 1].xyz;
#endif
#ifdef PSS_PATTERNED
  vec4 patternAverage = vec4(0.0);
#endif
  for (int i = begin; i < end; ++i)
  {
    float z = texelFetch(pssRectifiedShadowMap, ivec2(i, row), 0).r;
    z = z >= 1.0 ? pssEmptyDepth : z;
    float tCur = pssFormDistance(ray, float(i + 1));
    float share = pssTexelShare(tStart, tPrev, tCur, pssSigmaT);
#ifdef PSS_PATTERNED
    pssValue pattern = pssPatternAt(lineOrigin + 0.5 * (tPrev + tCur) * lineDirection);
    patternAverage += (vec4(vec3(pattern), 0.0) - patternAverage) * share;
    imageStore(pssFilteredBasis, ivec3(i, row, pssChannels * PSS_LAYERS), patternAverage);
#endif
#ifdef PSS_VOLUME_TRANSMITTANCE
    pssGradedBasis(lineOrigin + 0.5 * (tPrev + tCur) * lineDirection, z);
#else
    pssFourierAngles angles = pssFourierStart(z);
#endif
    for (int l = 0; l < PSS_LAYERS; ++l)
    {
#ifdef PSS_VOLUME_TRANSMITTANCE
      vec4 basis = pssGraded[l];
#else
      vec4 basis = pssFourierLayer(angles).yxwz; // (sin c1 z, cos c1 z, sin c2 z, cos c2 z)
#endif
#ifdef PSS_PATTERNED
      for (int channel = 0; channel < pssChannels; ++channel)
      {
        int layer = l + channel * PSS_LAYERS;
        average[layer] += (pssPatternChannel(pattern, channel) * basis - average[layer]) * share;
        imageStore(pssFilteredBasis, ivec3(i, row, layer), average[layer]);
      }
#else
      average[l] += (basis - average[l]) * share;
      imageStore(pssFilteredBasis, ivec3(i, row, l), average[l]);
#endif
    }
    tPrev = tCur;
  }
}
