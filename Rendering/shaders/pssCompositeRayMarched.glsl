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

// A positional light (docs/physics.md, pss::SceneLight): the phase, the falloff and the
// medium between the light and each point vary along the ray, so each segment's exact view
// weight is multiplied by them at its midpoint (pssPositionalLight); the shadow test reads the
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
  float dt = s / float(pssSteps);
  pssValue sum = pssValue(0.0);
  for (int j = 0; j < pssSteps; ++j)
  {
    float ta = float(j) * dt;
    vec3 x = rayOrigin + (ta + 0.5 * dt) * omega;
    float light = pssPositionalLight(x, omega);
    if (light > 0.0 && pssLitFromPosition(x, x - pssLightPosition))
    {
      sum += pssSegmentWeight(pssSigmaT, ta, ta + dt) * light
#ifdef PSS_PATTERNED
        * pssPatternAt(x)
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
