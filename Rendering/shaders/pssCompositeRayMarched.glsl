// The reference: march the view ray in pssSteps uniform segments from its origin to s; a segment
// counts when its midpoint is lit in the light's standard shadow map, with its exact weight
// exp(-sigma_t a) - exp(-sigma_t b) (closed form over the segment), so that with enough steps
// and a fine enough map the sum converges to the exact integral of DESIGN.md section 2.
uniform sampler2D pssLightDepth;
uniform mat4 pssLightEyeToClip; // eye-relative world position to the light map's clip space
uniform int pssSteps;
uniform int pssShadows; // 0: everything lit (the unshadowed closed form)

float pssScatteredFraction(vec3 rayOrigin, vec3 omega, float s)
{
  ivec2 size = textureSize(pssLightDepth, 0);
  vec4 origin = pssLightEyeToClip * vec4(rayOrigin, 1.0);
  vec4 direction = pssLightEyeToClip * vec4(omega, 0.0);
  float dt = s / float(pssSteps);
  float fraction = 0.0;
  for (int j = 0; j < pssSteps; ++j)
  {
    float ta = float(j) * dt;
    vec4 clip = origin + (ta + 0.5 * dt) * direction;
    vec3 p = 0.5 * clip.xyz + 0.5;
    bool lit = true;
    if (pssShadows != 0 && all(greaterThanEqual(p.xy, vec2(0.0))) && all(lessThan(p.xy, vec2(1.0))))
    {
      lit = p.z <= texelFetch(pssLightDepth, ivec2(p.xy * vec2(size)), 0).r;
    }
    if (lit)
    {
      fraction += pssSegmentWeight(pssSigmaT, ta, ta + dt);
    }
  }
  return fraction;
}

// A positional light (DESIGN.md section 2, pss::SceneLight): the phase, the falloff and the
// medium between the light and each point vary along the ray, so each segment's exact view
// weight is multiplied by them at its midpoint; the shadow test reads the cube face of the
// light's shadow maps that holds the point (pss::CubeFaceOf, MakePositionalShadowFaces).
uniform int pssPositional;
uniform vec3 pssLightPosition; // eye-relative
uniform vec3 pssSpotAxis;
uniform float pssSpotCos;      // cos of a spot's half-angle; -2 for a point light
uniform float pssSpotExponent;
uniform vec3 pssAttenuation;   // c0, c1, c2
uniform mat4 pssFaceEyeToClip[6];
uniform int pssFaceSlot[6];    // a face's depth map, -1 where the cone does not reach it
uniform sampler2D pssFaceDepth0;
uniform sampler2D pssFaceDepth1;
uniform sampler2D pssFaceDepth2;
uniform sampler2D pssFaceDepth3;
uniform sampler2D pssFaceDepth4;
uniform sampler2D pssFaceDepth5;

// SceneLight FalloffAt: the cone with its exponent, and 1 / (c0 + c1 d + c2 d^2).
float pssFalloff(vec3 direction, float d)
{
  float a = 1.0;
  if (pssSpotCos > -1.5)
  {
    float c = dot(direction, pssSpotAxis);
    if (c < pssSpotCos)
    {
      return 0.0;
    }
    a = pow(max(c, 0.0), pssSpotExponent);
  }
  float denominator = pssAttenuation.x + pssAttenuation.y * d + pssAttenuation.z * d * d;
  return denominator > 0.0 ? a / denominator : 0.0;
}

// LightShadowProjection CubeFaceOf.
int pssCubeFace(vec3 q)
{
  vec3 a = abs(q);
  if (a.x >= a.y && a.x >= a.z)
  {
    return q.x >= 0.0 ? 0 : 1;
  }
  if (a.y >= a.z)
  {
    return q.y >= 0.0 ? 2 : 3;
  }
  return q.z >= 0.0 ? 4 : 5;
}

float pssFaceDepthAt(int slot, vec2 p)
{
  // Samplers cannot be indexed by a value that varies per pixel in GLSL 1.50: one branch each.
  if (slot == 0) return texelFetch(pssFaceDepth0, ivec2(p * vec2(textureSize(pssFaceDepth0, 0))), 0).r;
  if (slot == 1) return texelFetch(pssFaceDepth1, ivec2(p * vec2(textureSize(pssFaceDepth1, 0))), 0).r;
  if (slot == 2) return texelFetch(pssFaceDepth2, ivec2(p * vec2(textureSize(pssFaceDepth2, 0))), 0).r;
  if (slot == 3) return texelFetch(pssFaceDepth3, ivec2(p * vec2(textureSize(pssFaceDepth3, 0))), 0).r;
  if (slot == 4) return texelFetch(pssFaceDepth4, ivec2(p * vec2(textureSize(pssFaceDepth4, 0))), 0).r;
  return texelFetch(pssFaceDepth5, ivec2(p * vec2(textureSize(pssFaceDepth5, 0))), 0).r;
}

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
  float sum = 0.0;
  for (int j = 0; j < pssSteps; ++j)
  {
    float ta = float(j) * dt;
    vec3 x = rayOrigin + (ta + 0.5 * dt) * omega;
    vec3 q = x - pssLightPosition;
    float d = length(q);
    vec3 direction = d > 0.0 ? q / d : pssSpotAxis;
    float falloff = pssFalloff(direction, d);
    if (falloff > 0.0 && pssLitFromPosition(x, q))
    {
      sum += pssSegmentWeight(pssSigmaT, ta, ta + dt) * falloff * exp(-pssSigmaT * d) *
        pssPhase(pssAnisotropy, dot(direction, -omega));
    }
  }
  return pssRadianceScale * sum;
}

vec3 pssInScattered(vec3 origin, vec3 omega, float s)
{
  return pssPositional != 0 ? pssPositionalInScattered(origin, omega, s)
                            : pssDirectionalInScattered(omega, pssScatteredFraction(origin, omega, s));
}
