// The medium along a ray: its extinction at a point and its optical depths, homogeneous
// (sigma_t = pssSigmaT everywhere); under PSS_HEIGHT_FOG a height fog (HeightFog.h, its
// twin): sigma_t(x) = pssSigmaT exp(-(dot(x, pssFogUp) - pssFogBase) / H), x eye-relative, in
// closed form; under PSS_DENSITY_VOLUME a density volume (DensityVolume.h, its twin):
// sigma_t(x) = pssSigmaT rho(x), rho the grid's trilinear density inside its points' bounds
// and pssOutsideDensity beyond them. The frame block (pssFrameBlock.glsl) holds sigma_t and
// the fog's terms. Either is PSS_HETEROGENEOUS: its segments' weights are their own.
#include "pssScatteringCommon.glsl"
#include "pssFrameBlock.glsl"

#if defined(PSS_HEIGHT_FOG) || defined(PSS_DENSITY_VOLUME)
#define PSS_HETEROGENEOUS
#endif
const int pssMediumRaySegments = 16; // MediumRaySegments: the segments of a ray's own weights

#ifdef PSS_DENSITY_VOLUME
uniform sampler3D pssDensity;
uniform mat4 pssEyeToDensity; // eye-relative to the grid's points, 0 to n - 1 inside
uniform float pssOutsideDensity;
const int pssMaxDensitySteps = 256; // MaxDensitySteps

// DensityVolume DensityAt: trilinear inside (the texture's centres on the points), outside
// beyond.
float pssDensityAt(vec3 x)
{
  vec3 p = (pssEyeToDensity * vec4(x, 1.0)).xyz;
  vec3 n = vec3(textureSize(pssDensity, 0));
  if (any(lessThan(p, vec3(0.0))) || any(greaterThan(p, n - 1.0)))
  {
    return pssOutsideDensity;
  }
  return texture(pssDensity, (p + 0.5) / n).r;
}

// DensityVolume Clip: the part [t0, t1] of [a, b] inside the points' bounds.
bool pssDensityClip(vec3 origin, vec3 omega, float a, float b, out float t0, out float t1)
{
  vec3 p0 = (pssEyeToDensity * vec4(origin, 1.0)).xyz;
  vec3 p1 = (pssEyeToDensity * vec4(omega, 0.0)).xyz;
  vec3 top = vec3(textureSize(pssDensity, 0)) - 1.0;
  t0 = a;
  t1 = b;
  for (int i = 0; i < 3; ++i)
  {
    if (p1[i] == 0.0)
    {
      if (p0[i] < 0.0 || p0[i] > top[i])
      {
        return false;
      }
      continue;
    }
    float u = -p0[i] / p1[i];
    float w = (top[i] - p0[i]) / p1[i];
    t0 = max(t0, min(u, w));
    t1 = min(t1, max(u, w));
  }
  return t1 > t0;
}

const int pssDensitySamplesPerSegment = 2; // DensitySamplesPerSegment

// One ray's DepthAlong over many pieces: the ray in the grid's points (p0 + t p1), the part
// [t0, t1] inside the points' bounds, and the texture's size, made once, so that a piece costs
// its samples only.
struct pssDensityRay
{
  vec3 p0, p1, size;
  float t0, t1;
};

pssDensityRay pssDensityRayStart(vec3 origin, vec3 omega, float s)
{
  pssDensityRay r;
  r.p0 = (pssEyeToDensity * vec4(origin, 1.0)).xyz;
  r.p1 = (pssEyeToDensity * vec4(omega, 0.0)).xyz;
  r.size = vec3(textureSize(pssDensity, 0));
  if (!pssDensityClip(origin, omega, 0.0, s, r.t0, r.t1))
  {
    r.t0 = r.t1 = 0.0;
  }
  return r;
}

// DensityVolume DepthAlong over [a, b] of the ray, at most maxSteps inside.
float pssDensityRayDepth(pssDensityRay r, float a, float b, int maxSteps)
{
  float t0 = max(a, r.t0), t1 = min(b, r.t1);
  float inside = max(t1 - t0, 0.0);
  float sum = 0.0;
  if (inside > 0.0)
  {
    int steps = int(clamp(ceil(2.0 * length(r.p1) * inside), 1.0, float(maxSteps)));
    float dt = inside / float(steps);
    vec3 p = r.p0 + (t0 + 0.5 * dt) * r.p1;
    for (int j = 0; j < steps; ++j)
    {
      sum += texture(pssDensity, (p + 0.5) / r.size).r;
      p += dt * r.p1;
    }
    sum *= dt;
  }
  return pssOutsideDensity * ((b - a) - inside) + sum;
}

// DensityVolume DepthAlong: Integral_a^b rho (0 <= a), outside times the length beyond the
// bounds and the midpoint rule inside in DensitySteps steps (two per cell crossed, at most
// maxSteps): one piece of a ray clipped for it alone.
float pssDensityDepth(vec3 origin, vec3 omega, float a, float b, int maxSteps)
{
  return b > a ? pssDensityRayDepth(pssDensityRayStart(origin, omega, b), a, b, maxSteps) : 0.0;
}

// The view's transmittance to the end of the ray the composite's own weights marched
// (pssMarchedFraction, pssFractionInMedium), so that the surface's is not marched again;
// negative where none did.
float pssMarchedTransmittance = -1.0;
#endif

#ifdef PSS_HETEROGENEOUS
// HeterogeneousSegment with the light's transmittance 1 (the caller multiplies it):
// T_view(a) (1 - exp(-depth)); viewed is T_view(a) on entry and T_view(b) on return.
float pssHeterogeneousSegment(float depth, inout float viewed)
{
  float share = viewed * pssOneMinusExp(depth);
  viewed *= exp(-depth);
  return share;
}
#endif

#ifdef PSS_HEIGHT_FOG
const float pssFogMaximumExponent = 80.0; // HeightFog::MaximumExponent
// HeightFog ExponentAt: -(h - h0) / H at the eye-relative x.
float pssFogExponentAt(vec3 x)
{
  return -(dot(x, pssFogUp) - pssFogBase) * pssFogInverseScale;
}
#endif

// HeightFog ExtinctionAt: sigma_t at the eye-relative x.
float pssExtinctionAt(vec3 x)
{
#if defined(PSS_HEIGHT_FOG)
  return pssSigmaT * exp(min(pssFogExponentAt(x), pssFogMaximumExponent));
#elif defined(PSS_DENSITY_VOLUME)
  return pssSigmaT * pssDensityAt(x);
#else
  return pssSigmaT;
#endif
}

// HeightFog OpticalDepth: Integral_a^b sigma_t(origin + t omega) dt for the unit omega, 0 where
// b <= a; the fog's factored at the denser end (its sigma_t there times
// pssTransmittanceIntegral of the exponent's fall per unit length).
float pssOpticalDepth(vec3 origin, vec3 omega, float a, float b)
{
  if (!(b > a))
  {
    return 0.0;
  }
#ifdef PSS_HEIGHT_FOG
  float k = abs(dot(omega, pssFogUp)) * pssFogInverseScale;
  float denser = max(pssFogExponentAt(origin + a * omega), pssFogExponentAt(origin + b * omega));
  float len = b - a;
  if (denser <= pssFogMaximumExponent)
  {
    return pssSigmaT * exp(denser) * pssTransmittanceIntegral(k, len);
  }
  float capped = k > 0.0 ? min(len, (denser - pssFogMaximumExponent) / k) : len;
  return pssSigmaT * exp(pssFogMaximumExponent) * (capped + pssTransmittanceIntegral(k, len - capped));
#elif defined(PSS_DENSITY_VOLUME)
  return pssSigmaT * pssDensityDepth(origin, omega, a, b, pssMaxDensitySteps);
#else
  return pssSigmaT * (b - a);
#endif
}

#ifdef PSS_HEIGHT_FOG
// HeightFog OpticalDepthTowardsLight: from x up the directional light's ray towardsLight to
// infinity, sigma_t(x) H / cos (and the bounded extinction's stretch below its height); 1e30,
// opaque, where the light comes from the fog's horizon or below.
float pssOpticalDepthTowardsLight(vec3 x, vec3 towardsLight)
{
  float cosine = dot(towardsLight, pssFogUp);
  if (!(cosine > 0.0))
  {
    return 1e30;
  }
  float exponent = pssFogExponentAt(x);
  float reach = 1.0 / (pssFogInverseScale * cosine);
  if (exponent <= pssFogMaximumExponent)
  {
    return pssSigmaT * exp(exponent) * reach;
  }
  return pssSigmaT * exp(pssFogMaximumExponent) * ((exponent - pssFogMaximumExponent) * reach + reach);
}
#endif

#ifdef PSS_HEIGHT_FOG
// HeightFogSegment: the segment [a, b]'s share of a directional light's single scattering,
// T_view(a) (1 - exp(-tau_ab)) times the light's transmittance through the fog at its middle;
// viewed is T_view(a) on entry and T_view(b) on return.
float pssFogSegment(vec3 origin, vec3 omega, float a, float b, inout float viewed)
{
  float depth = pssOpticalDepth(origin, omega, a, b);
  float share = viewed * pssOneMinusExp(depth) *
    exp(-pssOpticalDepthTowardsLight(origin + 0.5 * (a + b) * omega, -pssLight));
  viewed *= exp(-depth);
  return share;
}

// HeightFogMarch: pssFogSegment over a ray's equal segments of length d from its origin, in a
// recurrence where the ray stays below the bounded extinction (each segment's optical depth,
// and the light's at its middle, the last one's times one factor), else pssFogSegment's own.
struct pssFogMarch
{
  vec3 origin, omega;
  float d, extinction, ratio, depthFactor, lightFactor, viewed;
  int index;
  bool recurrent;
};

pssFogMarch pssFogMarchStart(vec3 origin, vec3 omega, float s, int segments)
{
  pssFogMarch m;
  m.origin = origin;
  m.omega = omega;
  m.d = s / float(segments);
  m.viewed = 1.0;
  m.index = 0;
  float cosine = dot(-pssLight, pssFogUp);
  float e0 = pssFogExponentAt(origin);
  float e1 = pssFogExponentAt(origin + s * omega);
  float beta = -dot(omega, pssFogUp) * pssFogInverseScale;
  float bound = pssFogMaximumExponent;
  m.recurrent = cosine > 0.0 && max(e0, e1) <= bound && min(e0, e1) >= -bound &&
    abs(beta * m.d) <= bound;
  m.ratio = exp(beta * m.d);
  float x = beta * m.d; // (exp(x) - 1) / beta, in its series where float would cancel
  m.depthFactor = abs(x) < 1e-2 ? m.d * (1.0 + x * (0.5 + x / 6.0)) : (m.ratio - 1.0) / beta;
  m.lightFactor = exp(0.5 * beta * m.d) / (pssFogInverseScale * max(cosine, 1e-30));
  m.extinction = pssSigmaT * exp(min(e0, pssFogMaximumExponent));
  return m;
}

// The next segment's share by the recurrence (m.recurrent), and by pssFogSegment (any ray).
float pssFogMarchRecurrent(inout pssFogMarch m)
{
  float depth = m.extinction * m.depthFactor;
  float share = m.viewed * pssOneMinusExp(depth) * exp(-m.extinction * m.lightFactor);
  m.viewed *= exp(-depth);
  m.extinction *= m.ratio;
  return share;
}

float pssFogMarchExact(inout pssFogMarch m)
{
  float a = float(m.index) * m.d;
  m.index += 1;
  return pssFogSegment(m.origin, m.omega, a, a + m.d, m.viewed);
}

// HeightFogMarch Next: the next segment's share.
float pssFogMarchNext(inout pssFogMarch m)
{
  return m.recurrent ? pssFogMarchRecurrent(m) : pssFogMarchExact(m);
}
#endif

// The view's transmittance from the ray's origin to distance s.
float pssViewTransmittance(vec3 origin, vec3 omega, float s)
{
#ifdef PSS_DENSITY_VOLUME
  if (pssMarchedTransmittance >= 0.0)
  {
    return pssMarchedTransmittance;
  }
  // A pixel that marched no ray of its own (the upsampled pass's): as many samples as a ray's
  // weights take.
  return exp(-pssSigmaT *
    pssDensityDepth(origin, omega, 0.0, s, pssMediumRaySegments * pssDensitySamplesPerSegment));
#elif defined(PSS_HEIGHT_FOG)
  return exp(-pssOpticalDepth(origin, omega, 0.0, s));
#else
  return exp(-pssSigmaT * s);
#endif
}
