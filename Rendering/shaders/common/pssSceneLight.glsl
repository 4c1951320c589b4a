// The core's light model (SceneLight.h) for the composites: a positional light's falloff, and
// its unshadowed in-scattering along a ray by a fixed quadrature (the core's adaptive
// UnshadowedInScattering is its reference, TestPositionalLights): for each piece of the ray
// inside the cone, panels of 8-point Gauss-Legendre in u, t = t0 + w tan(u), t0 the ray's
// closest approach to the light and w the width of the falloff's peak there
// (pssClosestApproach), which makes the peak flat in u.
#include "pssCompositeCommon.glsl"
uniform vec3 pssLightPosition; // eye-relative
uniform vec3 pssSpotAxis;
uniform float pssSpotCos;      // cos of a spot's half-angle; -2 for a point light
uniform float pssSpotExponent;
uniform vec3 pssAttenuation;   // c0, c1, c2

// SceneLight FalloffAt: the cone with its exponent, and 1 / (c0 + c1 d + c2 d^2), for the
// unit direction from the light and the distance d.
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

// SceneLight: the light at x scattered along -omega towards the eye, per unit of sigma_s and
// of E: the phase f(cos), the falloff, and the medium's transmittance from the light
// exp(-sigma_t d) (in a height fog, its optical depth from the light, pssMedium.glsl; in a
// density volume the outside density's beyond the grid, the grid's in the volumes' map). The one positional integrand: the quadrature weights it by
// sigma_t exp(-sigma_t t) (pssPositionalIntegrand), and so does the ray march, times its
// equi-angular dt/du (pssCompositeRayMarched.glsl).
float pssPositionalLight(vec3 x, vec3 omega)
{
  vec3 q = x - pssLightPosition;
  float d = length(q);
  vec3 direction = d > 0.0 ? q / d : pssSpotAxis;
#if defined(PSS_HEIGHT_FOG)
  float depth = pssOpticalDepth(pssLightPosition, direction, 0.0, d);
#elif defined(PSS_DENSITY_VOLUME)
  // The outside density over the light's path beyond the grid; the grid's own is in the
  // volumes' map.
  float t0, t1;
  float inside = pssDensityClip(pssLightPosition, direction, 0.0, d, t0, t1) ? t1 - t0 : 0.0;
  float depth = pssSigmaT * pssOutsideDensity * (d - inside);
#else
  float depth = pssSigmaT * d;
#endif
  return pssPhase(pssAnisotropy, dot(direction, -omega)) * pssFalloff(direction, d) * exp(-depth);
}

// sigma_t exp(-sigma_t t) times the light (pssPositionalLight) at distance t along the ray (in
// a height fog, sigma_t(x) exp(-tau_view(t))).
float pssPositionalIntegrand(vec3 origin, vec3 omega, float t)
{
  vec3 x = origin + t * omega;
#ifdef PSS_HETEROGENEOUS
  return pssExtinctionAt(x) * exp(-pssOpticalDepth(origin, omega, 0.0, t)) * pssPositionalLight(x, omega);
#else
  return pssSigmaT * exp(-pssSigmaT * t) * pssPositionalLight(origin + t * omega, omega);
#endif
}

const float pssGaussNodes[4] = float[4](0.1834346425, 0.5255324099, 0.7966664774, 0.9602898565);
const float pssGaussWeights[4] = float[4](0.3626837834, 0.3137066459, 0.2223810345, 0.1012285363);

// The ray's closest approach t0 to the light, and w, the width of the falloff's peak there:
// near it 1 / (c0 + c1 d + c2 d^2) ~ 1 / (c2 ((t - t0)^2 + w^2)), d^2 = h^2 + (t - t0)^2 and
// w^2 = h^2 + (c0 + c1 h) / c2, which t = t0 + w tan u makes flat. Without an inverse-square
// term the falloff has no peak: w far longer than the piece makes u uniform in t. (With w = h
// alone, a ray passing a light of VTK's default attenuation (1, 0, 0) had its in-scattering
// 30% low: the nodes crowd where the light is, and the integrand there is flat.)
void pssClosestApproach(vec3 origin, vec3 omega, float length_, out float t0, out float w)
{
  t0 = dot(pssLightPosition - origin, omega);
  float h = length(origin + t0 * omega - pssLightPosition);
  float span = max(length_ + abs(t0), 1e-30);
  float plateau = pssAttenuation.z > 0.0 ? (pssAttenuation.x + pssAttenuation.y * h) / pssAttenuation.z
                                      : 1e6 * span * span;
  w = clamp(sqrt(h * h + plateau), 1e-6 * span, 1e3 * span);
}

// The substitution of the positional integrals, t = t0 + w tan u about the ray's closest
// approach t0 (pssClosestApproach; PositionalMarch.h): the angle u of distance t, and the
// offset t - t0 of angle u. dt/du = w / cos^2 u = w + (t - t0)^2 / w: the quadrature takes the
// first form, where it has the node's u, the march the second, where it has the offset.
float pssAngleOf(float t, float t0, float w)
{
  return atan((t - t0) / w);
}

float pssOffsetOf(float u, float w)
{
  return w * tan(u);
}

// Integral over u in [ua, ub], t = t0 + h tan u (pssClosestApproach: h is its w), in `panels`
// panels.
float pssIntegrateAngles(vec3 origin, vec3 omega, float t0, float h, float ua, float ub, int panels)
{
  float sum = 0.0;
  for (int p = 0; p < panels; ++p)
  {
    float lo = ua + (ub - ua) * float(p) / float(panels), hi = ua + (ub - ua) * float(p + 1) / float(panels);
    float mid = 0.5 * (lo + hi), half_ = 0.5 * (hi - lo);
    for (int k = 0; k < 8; ++k)
    {
      float u = mid + half_ * (k < 4 ? -pssGaussNodes[k] : pssGaussNodes[k - 4]);
      float w = pssGaussWeights[k < 4 ? k : k - 4];
      float c = cos(u);
      sum += w * half_ * pssPositionalIntegrand(origin, omega, t0 + pssOffsetOf(u, h)) * h / (c * c);
    }
  }
  return sum;
}

// Integral over [a, b] in `panels` panels uniform in u.
float pssIntegratePiece(vec3 origin, vec3 omega, float a, float b, int panels)
{
  float t0, h;
  pssClosestApproach(origin, omega, b - a, t0, h);
  return pssIntegrateAngles(origin, omega, t0, h, pssAngleOf(a, t0, h), pssAngleOf(b, t0, h), panels);
}

// SceneLight InsideIntervals: [0, s] cut where the ray crosses the cone (the roots of
// (q.a)^2 - c^2 |q|^2), n cuts; a piece [cuts[i], cuts[i + 1]] is lit where pssInCone says.
// Each integral loops over the pieces itself: a function that hands them on (flags or a list)
// costs 3% of the prefiltered composite and 5-9% of the march's on llvmpipe.
void pssConeCuts(vec3 origin, vec3 omega, float s, out float cuts[4], out int n)
{
  cuts = float[4](0.0, s, s, s);
  n = 2;
  if (pssSpotCos > -1.5)
  {
    float c2 = pssSpotCos * pssSpotCos;
    vec3 q0 = origin - pssLightPosition;
    float qa = dot(q0, pssSpotAxis), wa = dot(omega, pssSpotAxis);
    float A = wa * wa - c2, B = 2.0 * (qa * wa - c2 * dot(q0, omega)), C = qa * qa - c2 * dot(q0, q0);
    float disc = B * B - 4.0 * A * C;
    if (abs(A) > 1e-12)
    {
      if (disc >= 0.0)
      {
        float root = sqrt(disc);
        float r1 = (-B - root) / (2.0 * A), r2 = (-B + root) / (2.0 * A);
        cuts[1] = clamp(min(r1, r2), 0.0, s);
        cuts[2] = clamp(max(r1, r2), 0.0, s);
        n = 4;
      }
    }
    else if (B != 0.0)
    {
      // A ray parallel to the cone's surface crosses it once.
      cuts[1] = clamp(-C / B, 0.0, s);
      n = 3;
    }
  }
}

bool pssInCone(vec3 origin, vec3 omega, float a, float b)
{
  vec3 m = origin + 0.5 * (a + b) * omega - pssLightPosition;
  float d = length(m);
  return b > a && pssFalloff(d > 0.0 ? m / d : pssSpotAxis, d) > 0.0;
}

// The unshadowed in-scattering without E0 (SceneLight UnshadowedInScattering): the pieces
// inside the cone, each integrated in 4 panels.
float pssUnshadowedPositional(vec3 origin, vec3 omega, float s)
{
  float cuts[4];
  int n;
  pssConeCuts(origin, omega, s, cuts, n);
  float sum = 0.0;
  for (int i = 0; i + 1 < n; ++i)
  {
    if (pssInCone(origin, omega, cuts[i], cuts[i + 1]))
    {
      sum += pssIntegratePiece(origin, omega, cuts[i], cuts[i + 1], 4);
    }
  }
  return sum;
}
