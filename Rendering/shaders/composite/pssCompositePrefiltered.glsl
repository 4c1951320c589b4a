// Stage 3 of the prefiltered method (Sec. 4.1, 5), over pssRectifiedRay.glsl: per view ray
// its rectified row and depth, the ray coefficients a_k (Appendix A), one filtered-basis fetch
// per region at the first hit (or the region's end), the dot product, ringing suppression and
// clamp (Sec. 4.2), times the analytic weight of the region (ScatteringOracle EvaluateRay). A
// parallel camera's ray starts inside its row: a second fetch at its start
// (ParallelRectification.h). Compiled in for the frame: PSS_LAYERS = M/2, PSS_REGIONS,
// PSS_MAX_PIECES, PSS_RINGING_SUPPRESSION.
#ifdef PSS_VOLUME_TRANSMITTANCE
#include "pssVolumeTransmittance.glsl" // first: a file comes in where it is first included
#endif
#include "pssRectifiedRay.glsl"
#include "pssFourierBasis.glsl"
uniform sampler2DArray pssFilteredBasis;
const int pssRegions = PSS_REGIONS;
uniform int pssRegionStart[4];
const int pssRingingSuppression = PSS_RINGING_SUPPRESSION;
uniform float pssDepthOffset; // FourierBasis OffsetRayDepth: offset / M

// Reconstructed (normalised) visibility from the filtered basis at column position u (the
// prefix up to u sits at texel coordinate u - 0.5, kept inside the region), before
// suppression and clamp, and its bound: 1, or with a light pattern the pattern's own average
// over the same texels (what full visibility would give), per channel.
pssValue pssVisibility(vec4 a[PSS_LAYERS], float u, float row, float begin, float end, out pssValue bound)
{
  float at = clamp(u - 0.5, begin + 0.5, end - 0.5);
  vec2 uv = vec2(at / float(pssColumns), row);
#if defined(PSS_PATTERNED) && !defined(PSS_PATTERN_GREY)
  bound = texture(pssFilteredBasis, vec3(uv, float(3 * PSS_LAYERS))).rgb;
  vec3 v = 0.5 * bound;
  for (int l = 0; l < PSS_LAYERS; ++l)
  {
    for (int channel = 0; channel < 3; ++channel)
    {
      v[channel] += dot(a[l], texture(pssFilteredBasis, vec3(uv, float(l + channel * PSS_LAYERS))));
    }
  }
#else
#ifdef PSS_PATTERNED
  bound = texture(pssFilteredBasis, vec3(uv, float(PSS_LAYERS))).r; // a grey pattern's average
#else
  bound = 1.0;
#endif
  float v = 0.5 * bound;
  for (int l = 0; l < PSS_LAYERS; ++l)
  {
    v += dot(a[l], texture(pssFilteredBasis, vec3(uv, float(l))));
  }
#endif
  return v;
}

// FourierBasis SuppressRinging (Sec. 4.2), where enabled, about half of the bound (1; with a
// pattern, its average).
pssValue pssSuppressRinging(pssValue v, pssValue bound)
{
  return pssRingingSuppression != 0 ? 1.04 * (v - 0.5 * bound) + 0.52 * bound : v;
}

// FourierBasis ClampVisibility: ringing suppression and the clamp to [0, bound].
pssValue pssClampVisibility(pssValue v, pssValue bound)
{
  return clamp(pssSuppressRinging(v, bound), pssValue(0.0), bound);
}

// FourierRayCoefficients of depth z, layer by layer like the basis (pssFourierBasis.glsl):
// constant along a ray. a_k = f_k (cos c_k z, -sin c_k z), f_k = 2 / c_k, times Lanczos' sigma
// factor where it is on: the pass sets f_k (pssCoefficientScale, FourierFrequency and
// LanczosSigma).
uniform float pssCoefficientScale[2 * PSS_LAYERS];
void pssRayCoefficients(float z, out vec4 a[PSS_LAYERS])
{
  pssFourierAngles angles = pssFourierStart(z);
  for (int l = 0; l < PSS_LAYERS; ++l)
  {
    vec4 layer = pssFourierLayer(angles);
    a[l] = vec4(layer.x, -layer.y, layer.z, -layer.w) *
      vec4(pssCoefficientScale[2 * l], pssCoefficientScale[2 * l], pssCoefficientScale[2 * l + 1],
        pssCoefficientScale[2 * l + 1]);
  }
}

// The prefilter's transmittance weights are the row's reference ray's. A ray of the row whose
// own weights differ (another angle to the light, and more so in a thick medium) is evaluated
// in pieces of equal own weight: each piece's average visibility from the prefix sums at its
// ends, undone from the reference weights, times the piece's exact weight (ScatteringOracle
// EvaluateRay, Reconstruction::MaximumPieces). pssPieceDepth: the optical-depth mismatch one
// piece absorbs; pssMaxPieces bounds the cost (1: the paper's single lookup).
uniform float pssPieceDepth;
const int pssMaxPieces = PSS_MAX_PIECES;

// The column of distance t along a ray of form f: the inverse of pssFormDistance.
float pssFormColumn(vec4 f, float t)
{
  return (t * f.z - f.x) / max(f.y - t * f.w, 1e-30);
}

int pssPieceCount(vec4 reference, float hit, float s)
{
  float mismatch = abs(pssSigmaT * (s - pssFormDistance(reference, hit)));
  return clamp(int(ceil(mismatch / pssPieceDepth)), 1, pssMaxPieces);
}

// A piece ending at column u (ScatteringOracle SumPieces): its average visibility from the
// normalised prefix sums at its ends, undone from the reference weights W(u) (the prefix sum
// is V(u) W(u)), suppressed and clamped to its bound's average; the previous end's values
// carried in vPrev, bPrev and wPrev.
pssValue pssPieceVisibility(vec4 a[PSS_LAYERS], float row, float u, vec4 reference,
  inout pssValue vPrev, inout pssValue bPrev, inout float wPrev)
{
  float w = pssOneMinusExp(pssSigmaT * pssFormDistance(reference, u));
  pssValue bound;
  pssValue v = pssVisibility(a, u, row, 0.0, float(pssColumns), bound);
  float dw = w - wPrev;
  pssValue average = dw > 1e-6 * w ? (v * w - vPrev * wPrev) / dw : v;
  pssValue averageBound = dw > 1e-6 * w ? (bound * w - bPrev * wPrev) / dw : bound;
  vPrev = v;
  bPrev = bound;
  wPrev = w;
  return clamp(pssSuppressRinging(average, averageBound), pssValue(0.0), max(averageBound, pssValue(0.0)));
}

pssValue pssFractionInPieces(vec4 a[PSS_LAYERS], float row, float hit, vec4 form, float s,
  vec4 reference, int pieces)
{
  float total = pssOneMinusExp(pssSigmaT * s);
  pssValue fraction = pssValue(0.0);
  pssValue vPrev = pssValue(0.0), bPrev = pssValue(0.0);
  float wPrev = 0.0, tPrev = 0.0;
  for (int j = 1; j <= pieces; ++j)
  {
    // Equal shares of the ray's own weight (uniform in t for a thin medium).
    float share = float(j) / float(pieces);
    float t = j == pieces ? s
      : (pssSigmaT * s < 1e-3 ? share * s : -log(1.0 - share * total) / pssSigmaT);
    float u = j == pieces ? hit : clamp(pssFormColumn(form, t), 0.0, hit);
    fraction += pssSegmentWeight(pssSigmaT, tPrev, t) *
      pssPieceVisibility(a, row, u, reference, vPrev, bPrev, wPrev);
    tPrev = t;
  }
  return fraction;
}

#if defined(PSS_HETEROGENEOUS) && PSS_REGIONS == 1 && \
  (PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_REPROJECTION || PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_LINEAR)
// ScatteringOracle EvaluateRay through a heterogeneous medium: the ray's own weight over
// pssMediumRaySegments equal segments (in a height fog its single scattering, pssFogMarch; in
// a density volume T_view(a) (1 - exp(-tau_ab)) times the light's transmittance map at the
// segment's middle, which the prefilter leaves out of the texels' basis); where its cumulative share runs from the reference ray's at the
// same columns by d, ceil(d / pssMediumPieceShare) pieces of whole segments (a power of two,
// at most pssMaxPieces), each its average visibility times its own weight.
const float pssMediumPieceShare = 0.05; // MediumPieceShare
pssValue pssFractionInMedium(vec4 a[PSS_LAYERS], float row, float hit, vec4 form, float s,
  vec3 origin, vec3 omega)
{
  vec4 reference = pssRowForm(row);
  float cumulative[pssMediumRaySegments + 1];
  cumulative[0] = 0.0;
#ifdef PSS_DENSITY_VOLUME
  // DensityVolume ViewWeights, each segment times the light's transmittance through the grid
  // and the volumes at its middle (HeterogeneousSegment's): the map is smooth along the ray.
  float viewed = 1.0;
  float d = s / float(pssMediumRaySegments);
  pssDensityRay ray = pssDensityRayStart(origin, omega, s);
#ifdef PSS_VOLUME_TRANSMITTANCE
  // A directional light's map is affine in the distance along the ray.
  vec3 c0 = (pssEyeToTransmittance * vec4(origin, 1.0)).xyz;
  vec3 c1 = (pssEyeToTransmittance * vec4(omega, 0.0)).xyz;
#endif
  for (int k = 0; k < pssMediumRaySegments; ++k)
  {
    cumulative[k + 1] = cumulative[k] +
      pssHeterogeneousSegment(pssSigmaT * pssDensityRayDepth(ray, float(k) * d, float(k + 1) * d,
        pssDensitySamplesPerSegment), viewed)
#if defined(PSS_VOLUME_TRANSMITTANCE_POSITIONAL)
      * pssVolumeTransmittanceAt(origin + (float(k) + 0.5) * d * omega)
#elif defined(PSS_VOLUME_TRANSMITTANCE)
      * texture(pssVolumeTransmittance, c0 + (float(k) + 0.5) * d * c1).r // pssVolumeTransmittanceAt
#endif
      ;
  }
  pssMarchedTransmittance = viewed;
#else
  pssFogMarch fog = pssFogMarchStart(origin, omega, s, pssMediumRaySegments);
  if (fog.recurrent) // once per ray: a SIMD rasteriser runs a branch's body for every lane
  {
    for (int k = 0; k < pssMediumRaySegments; ++k)
    {
      cumulative[k + 1] = cumulative[k] + pssFogMarchRecurrent(fog);
    }
  }
  else
  {
    for (int k = 0; k < pssMediumRaySegments; ++k)
    {
      cumulative[k + 1] = cumulative[k] + pssFogMarchExact(fog);
    }
  }
#endif
  float total = cumulative[pssMediumRaySegments];
  float referenceTotal = pssOneMinusExp(pssSigmaT * pssFormDistance(reference, hit));
  float mismatch = 0.0;
  if (total > 0.0 && referenceTotal > 0.0)
  {
    for (int k = 1; k < pssMediumRaySegments; ++k)
    {
      float u = clamp(pssFormColumn(form, s * float(k) / float(pssMediumRaySegments)), 0.0, hit);
      float share = pssOneMinusExp(pssSigmaT * pssFormDistance(reference, u)) / referenceTotal;
      mismatch = max(mismatch, abs(cumulative[k] / total - share));
    }
  }
  if (!(total > 0.0))
  {
    return pssValue(0.0);
  }
  // Pieces of whole segments: a power of two up to the mismatch's count, within pssMaxPieces.
  int wanted = int(clamp(ceil(mismatch / pssMediumPieceShare), 1.0, float(pssMediumRaySegments)));
  int pieces = 1;
  while (pieces < wanted && 2 * pieces <= pssMaxPieces)
  {
    pieces *= 2;
  }
  int per = pssMediumRaySegments / pieces;
  pssValue fraction = pssValue(0.0);
  pssValue vPrev = pssValue(0.0), bPrev = pssValue(0.0);
  float wPrev = 0.0;
  for (int j = 1; j <= pieces; ++j)
  {
    float u = j == pieces ? hit
      : clamp(pssFormColumn(form, s * float(j * per) / float(pssMediumRaySegments)), 0.0, hit);
    fraction += (cumulative[j * per] - cumulative[(j - 1) * per]) *
      pssPieceVisibility(a, row, u, reference, vPrev, bPrev, wPrev);
  }
  return fraction;
}
#endif

// ScatteringOracle EvaluateRay: the scattered fraction of a ray of length s in its row, from
// its coefficients, its start and hit columns and its texel distances. Only the parallel
// camera's rays start inside their row (start > 0); the code for that is compiled in for it
// alone, since a SIMD rasteriser (llvmpipe) runs a branch's body for every lane.
pssValue pssFractionInRow(vec4 a[PSS_LAYERS], float row, float start, float hit, vec4 form, float s)
{
#if PSS_MAX_PIECES > 1 && PSS_REGIONS == 1 && \
  (PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_REPROJECTION || PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_LINEAR)
  vec4 reference = pssRowForm(row);
  int pieces = pssPieceCount(reference, hit, s);
  if (pieces > 1)
  {
    return pssFractionInPieces(a, row, hit, form, s, reference, pieces);
  }
#endif
#if PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_PARALLEL
  float tOrigin = pssFormDistance(form, start); // the ray's distances count from its start
#else
  const float tOrigin = 0.0;
#endif
  pssValue fraction = pssValue(0.0);
  for (int j = 0; j < pssRegions; ++j)
  {
    float begin = float(pssRegionStart[j]);
    float end = float(pssRegionStart[j + 1]);
#if PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_PARALLEL
    if (end <= start && j + 1 < pssRegions)
    {
      continue; // the region lies behind the ray's start
    }
#endif
    if (begin >= hit && begin > start)
    {
      break;
    }
    bool whole = hit >= end;
    float tBegin = pssFormDistance(form, begin) - tOrigin;
    float tEnd = whole ? pssFormDistance(form, end) - tOrigin : s;
    pssValue bound;
    pssValue v = pssVisibility(a, whole ? end : hit, row, begin, end, bound);
    float tStart = tBegin;
#if PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_PARALLEL
    if (start > begin)
    {
      // The ray starts inside the region: the average over [start, b] from the prefixes at
      // both ends, with the weights the region's sums were made with; suppression and clamp
      // follow it (EvaluateRay).
      float iStart = pssTransmittanceIntegral(pssSigmaT, -tBegin);
      float iEnd = pssTransmittanceIntegral(pssSigmaT, tEnd - tBegin);
      float span = exp(pssSigmaT * tBegin) * pssTransmittanceIntegral(pssSigmaT, tEnd);
      pssValue boundStart;
      pssValue vStart = pssVisibility(a, start, row, begin, end, boundStart);
      v = span > 0.0 ? (v * iEnd - vStart * iStart) / span : vStart;
      bound = span > 0.0 ? (bound * iEnd - boundStart * iStart) / span : boundStart;
      tStart = 0.0;
    }
#endif
    fraction += pssSegmentWeight(pssSigmaT, tStart, tEnd) * pssClampVisibility(v, bound);
  }
  return fraction;
}

// Around a positional light (Sec. 6.2) the pieces take the reference ray's own prefix sums,
// not normalised: its weight from the eye to column u, W(u) = 1 - exp(-sigma_t t_ref(u)),
// times the normalised average, summed over the regions, of the visibility (times the pattern,
// with one) and of its bound (1, or the pattern). A piece's average is then (v_b - v_a) /
// (W_b - W_a). With the view ray's own weights instead (F(t) times the average, as
// pssFractionInRow), which differ from the reference ray's along the row by the law of sines,
// a pattern that changes along the row made the pieces wrong by more than the signal
// (relative RMSE 1.15 against the core, TestLightPatterns' spot: 0.0031 now), and the 30- and
// 80-degree spots without one measured 0.053 and 0.025 against ray marching (0.050 and 0.022
// now, TestPositionalLights).

void pssPrefixSums(vec4 a[PSS_LAYERS], float u, float row, vec4 reference, out pssValue v,
  out pssValue p, out float w)
{
  v = pssValue(0.0);
  p = pssValue(0.0);
  w = 0.0;
  for (int j = 0; j < pssRegions; ++j)
  {
    float begin = float(pssRegionStart[j]);
    float end = float(pssRegionStart[j + 1]);
    if (begin >= u)
    {
      break;
    }
    float at = min(u, end);
    float wBegin = pssOneMinusExp(pssSigmaT * pssFormDistance(reference, begin));
    w = pssOneMinusExp(pssSigmaT * pssFormDistance(reference, at));
    pssValue bound;
    pssValue visibility = pssVisibility(a, at, row, begin, end, bound);
    // Suppressed and clamped to the bound first, so that where everything is lit the pieces
    // are exactly lit; not to 0, whose bias at the shafts' edges the differences would keep.
    v += (w - wBegin) * min(pssSuppressRinging(visibility, bound), bound);
    p += (w - wBegin) * bound;
  }
}

pssValue pssScatteredFraction(vec3 origin, vec3 omega, float s)
{
  float row, z, start, hit;
  vec4 form;
  pssRayInMap(origin, omega, s, row, z, start, hit, form);
  vec4 a[PSS_LAYERS];
  pssRayCoefficients(z - pssDepthOffset, a);
#if defined(PSS_HETEROGENEOUS) && PSS_REGIONS == 1 && \
  (PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_REPROJECTION || PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_LINEAR)
  return pssFractionInMedium(a, row, hit, form, s, origin, omega);
#else
  return pssFractionInRow(a, row, start, hit, form, s);
#endif
}

vec3 pssInScattered(vec3 origin, vec3 omega, float s)
{
  if (pssRectificationKind == PSS_RECTIFICATION_POSITIONAL)
  {
    // Sec. 6.2: visibility factored out of the unoccluded in-scattering (Pegoraro and Parker
    // 2009, as in Wyman 2011), piece by piece: the ray's part inside the cone in 8 pieces
    // (uniform in u, t = t0 + h tan u, so they are short where the light is near), each the
    // exact unshadowed integral with the falloff and the varying phase times the
    // transmittance-weighted average visibility over that piece, from the prefix sums at its
    // ends. Relative RMSE against ray marching (Rendering.PositionalLight.*) over the whole ray
    // at once: 0.14, 0.071, 0.0097 (30- and 80-degree spots, a point light); in 4 pieces 0.054,
    // 0.035, 0.0092; in 8, 0.053, 0.025, 0.0088.
    // Row, depth, coefficients and distances are the ray's own, whatever its length: made once.
    float row, z, start, hit;
    vec4 form;
    pssRayInMap(origin, omega, s, row, z, start, hit, form);
    vec4 a[PSS_LAYERS];
    pssRayCoefficients(z - pssDepthOffset, a);
    float cuts[4];
    int n;
    pssConeCuts(origin, omega, s, cuts, n);
    // The row's reference ray (its theta; distance and step are the row's): pssPrefixSums.
    float thetaRef = pssRowForm(row).z;
    vec4 reference = vec4(form.xy, thetaRef, 0.0);
    pssValue sum = pssValue(0.0);
    for (int i = 0; i + 1 < n; ++i)
    {
      if (!pssInCone(origin, omega, cuts[i], cuts[i + 1]))
      {
        continue;
      }
      float t0, h;
      pssClosestApproach(origin, omega, cuts[i + 1] - cuts[i], t0, h);
      float ua = pssAngleOf(cuts[i], t0, h), ub = pssAngleOf(cuts[i + 1], t0, h);
      float ta = cuts[i];
      pssValue va, pa;
      float wa;
      pssPrefixSums(a, pssPositionalColumn(origin, omega, ta), row, reference, va, pa, wa);
      float uPrev = ua;
      for (int p = 1; p <= 8; ++p)
      {
        float u = ua + (ub - ua) * float(p) / 8.0;
        float tb = p == 8 ? cuts[i + 1] : t0 + pssOffsetOf(u, h);
        pssValue vb, pb;
        float wb;
        pssPrefixSums(a, pssPositionalColumn(origin, omega, tb), row, reference, vb, pb, wb);
        // Clamped to the bound's own average over the piece; a piece within no column (beyond
        // the map) takes the average from the eye.
        float dw = wb - wa;
        pssValue visibility = dw > 1e-7 * wb
          ? clamp(vb - va, pssValue(0.0), max(pb - pa, pssValue(0.0))) / dw
          : clamp(vb, pssValue(0.0), pb) / max(wb, 1e-30);
        va = vb;
        pa = pb;
        wa = wb;
        sum += visibility * pssIntegrateAngles(origin, omega, t0, h, uPrev, u, 1);
        ta = tb;
        uPrev = u;
      }
    }
    return pssRadianceScale * sum;
  }
  pssValue fraction = pssScatteredFraction(origin, omega, s);
#ifdef PSS_EPIPOLE_DISC
  fraction = pssEpipoleDisc(origin, omega, s, fraction); // one call site (pssRectifiedRay.glsl)
#endif
  return pssDirectionalInScattered(omega, fraction);
}
