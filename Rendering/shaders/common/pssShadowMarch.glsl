// The directional light's ray march, shared by the reference (vtkRayMarchedScatteringPass)
// and the prefiltered composite's epipole disc (EpipoleDisc.h): the view ray in `steps`
// uniform segments from its origin to s; a segment counts when its midpoint is lit in the
// light's standard shadow map, with its exact weight exp(-sigma_t a) - exp(-sigma_t b) (closed
// form over the segment), so that with enough steps and a fine enough map the sum converges
// to the exact integral of docs/physics.md. A light pattern weights each lit segment by
// its value at the midpoint (pssLightPattern.glsl), and graded volume shadows by the volumes'
// transmittance there (pssVolumeTransmittance.glsl). In a height fog (pssMedium.glsl) the
// segment's weight is its exact T_view(a) - T_view(b), times the light's transmittance
// through the fog at its midpoint (HeightFogScatteredFraction, its twin). In a density volume
// it is T_view(a) (1 - exp(-sigma_t(m) dt)) at its midpoint m (HeterogeneousSegment), the
// light's transmittance through the grid in the volumes' map.
#include "pssScatteringCommon.glsl"
#include "pssLightPattern.glsl"
#include "pssViewRay.glsl"
#include "pssLightDepth.glsl"
#include "pssMedium.glsl"
#ifdef PSS_VOLUME_TRANSMITTANCE
#include "pssVolumeTransmittance.glsl"
#endif
pssValue pssMarchedFraction(vec3 rayOrigin, vec3 omega, float s, int steps, bool shadows)
{
  ivec2 size = textureSize(pssLightDepth, 0);
  vec4 origin = pssLightEyeToClip * vec4(rayOrigin, 1.0);
  vec4 direction = pssLightEyeToClip * vec4(omega, 0.0);
  float dt = s / float(steps);
  pssValue fraction = pssValue(0.0);
#if defined(PSS_HEIGHT_FOG)
  pssFogMarch fog = pssFogMarchStart(rayOrigin, omega, s, steps);
#elif defined(PSS_DENSITY_VOLUME)
  float viewed = 1.0;
#endif
  for (int j = 0; j < steps; ++j)
  {
    float ta = float(j) * dt;
#ifdef PSS_HETEROGENEOUS
    vec3 x = rayOrigin + (ta + 0.5 * dt) * omega;
#ifdef PSS_HEIGHT_FOG
    float weight = pssFogMarchNext(fog);
#else
    float weight = pssHeterogeneousSegment(pssExtinctionAt(x) * dt, viewed);
#endif
#endif
    vec4 clip = origin + (ta + 0.5 * dt) * direction;
    vec3 p = 0.5 * clip.xyz + 0.5;
    if (!shadows || p.z <= pssLightDepthAt(p.xy, size))
    {
#ifdef PSS_HETEROGENEOUS
      fraction += weight
#else
      vec3 x = rayOrigin + (ta + 0.5 * dt) * omega;
      fraction += pssSegmentWeight(pssSigmaT, ta, ta + dt)
#endif
#ifdef PSS_PATTERNED
        * pssPatternAt(x)
#endif
#ifdef PSS_VOLUME_TRANSMITTANCE
        * (shadows ? pssVolumeTransmittanceAt(x) : 1.0)
#endif
        ;
    }
  }
#ifdef PSS_DENSITY_VOLUME
  pssMarchedTransmittance = viewed;
#endif
  return fraction;
}

