// The reference: the directional light's march of pssShadowMarch.glsl at pssSteps steps.
#include "pssSceneLight.glsl"
#include "pssShadowFaces.glsl"
#include "pssShadowMarch.glsl"
uniform int pssSteps;
uniform int pssShadows; // 0: everything lit (the unshadowed closed form)

pssValue pssScatteredFraction(vec3 rayOrigin, vec3 omega, float s)
{
  return pssMarchedFraction(rayOrigin, omega, s, pssSteps, pssShadows != 0);
}

// A positional light (docs/physics.md, pss::SceneLight): the march of PositionalMarch.h, its
// twin. The part of the ray inside the cone in equal steps of u, t = t0 + w tan u
// (pssClosestApproach; w at least the peak's distance outside the interval, for float), so
// that the falloff's peak near the light is not missed; each segment where its angular
// midpoint is lit adds sigma_t exp(-sigma_t t) (in a height fog or a density volume
// sigma_t(x) exp(-tau_view(t)), pssMedium.glsl; the density's tau_view summed piece by piece
// along the march) times the light there (pssPositionalLight)
// times dt/du du = (w + (t - t0)^2 / w) du: the midpoint rule in u. The shadow test reads the
// cube face of the light's shadow maps that holds the point (pss::CubeFaceOf,
// MakePositionalShadowFaces).
uniform int pssPositional;
bool pssLitFromPosition(vec3 x, vec3 q)
{
  int face = pssCubeFace(q);
  int slot = pssFaceSlot[face];
  if (pssShadows == 0 || slot < 0)
  {
    return true;
  }
  vec4 clip = pssFaceEyeToClip[face] * vec4(x, 1.0);
  vec3 p = 0.5 * clip.xyz / clip.w + 0.5;
  if (clip.w <= 0.0 || any(lessThan(p.xy, vec2(0.0))) || any(greaterThanEqual(p.xy, vec2(1.0))))
  {
    return true;
  }
  return p.z <= pssFaceDepthAt(slot, p.xy);
}

vec3 pssPositionalInScattered(vec3 rayOrigin, vec3 omega, float s)
{
  // A spot's cone is convex: the ray is inside it over one interval at most.
  float cuts[4];
  int n;
  pssConeCuts(rayOrigin, omega, s, cuts, n);
  float a = s, b = 0.0;
  for (int i = 0; i + 1 < n; ++i)
  {
    if (pssInCone(rayOrigin, omega, cuts[i], cuts[i + 1]))
    {
      a = min(a, cuts[i]);
      b = max(b, cuts[i + 1]);
    }
  }
  if (b <= a)
  {
    return vec3(0.0);
  }
  float t0, w;
  pssClosestApproach(rayOrigin, omega, b - a, t0, w);
  w = max(w, max(a - t0, t0 - b));
  float ua = pssAngleOf(a, t0, w);
  float du = (pssAngleOf(b, t0, w) - ua) / float(pssSteps);
  pssValue sum = pssValue(0.0);
#ifdef PSS_DENSITY_VOLUME
  float viewDepth = 0.0, reached = 0.0;
#endif
  for (int j = 0; j < pssSteps; ++j)
  {
    float r = pssOffsetOf(ua + (float(j) + 0.5) * du, w); // t - t0
    vec3 x = rayOrigin + (t0 + r) * omega;
#ifdef PSS_DENSITY_VOLUME
    viewDepth += pssOpticalDepth(rayOrigin, omega, reached, t0 + r);
    reached = max(reached, t0 + r);
#endif
    float light = pssPositionalLight(x, omega);
    if (light > 0.0 && pssLitFromPosition(x, x - pssLightPosition))
    {
#if defined(PSS_HEIGHT_FOG)
      sum += pssExtinctionAt(x) * exp(-pssOpticalDepth(rayOrigin, omega, 0.0, t0 + r)) * (w + r * r / w) * du * light
#elif defined(PSS_DENSITY_VOLUME)
      sum += pssExtinctionAt(x) * exp(-viewDepth) * (w + r * r / w) * du * light
#else
      sum += pssSigmaT * exp(-pssSigmaT * (t0 + r)) * (w + r * r / w) * du * light
#endif
#ifdef PSS_PATTERNED
        * pssPatternAt(x)
#endif
#ifdef PSS_VOLUME_TRANSMITTANCE
        * (pssShadows != 0 ? pssVolumeTransmittanceAt(x) : 1.0)
#endif
        ;
    }
  }
  return pssRadianceScale * sum;
}

vec3 pssInScattered(vec3 origin, vec3 omega, float s)
{
  return pssPositional != 0 ? pssPositionalInScattered(origin, omega, s)
                            : pssDirectionalInScattered(omega, pssScatteredFraction(origin, omega, s));
}
