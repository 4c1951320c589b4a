// Stage 3 of the prefiltered method (Sec. 4.1, 5): per view ray its rectified row and depth,
// the ray coefficients a_k (Appendix A), one filtered-basis fetch per region at the first hit
// (or the region's end), the dot product, ringing suppression and clamp (Sec. 4.2), times the
// analytic weight of the region (ScatteringOracle EvaluateRay). PSS_LAYERS = M/2.
uniform sampler2DArray pssFilteredBasis;
uniform vec3 pssFrameE1;
uniform vec3 pssFrameE2;
uniform float pssPhiMid;
uniform float pssPhiRange;
uniform float pssRMax;
uniform float pssThetaMax;
uniform float pssThetaSpan;
uniform float pssMargin;
uniform int pssColumns;
uniform int pssRegions;
uniform int pssRegionStart[4];
uniform int pssRingingSuppression;

// EpipolarGeometry WrapAngle, to [-pi, pi).
float pssWrapAngle(float a)
{
  return a - 2.0 * pssPi * floor((a + pssPi) / (2.0 * pssPi));
}

float pssScatteredFraction(vec3 omega, float s)
{
  float cosTheta = clamp(dot(omega, pssLight), -1.0, 1.0);
  float theta = acos(cosTheta);
  float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
  float phi = atan(dot(omega, pssFrameE2), dot(omega, pssFrameE1));
  float row = (pssWrapAngle(phi - pssPhiMid) + 0.5 * pssPhiRange) / pssPhiRange;
  float z = pssMargin + (1.0 - 2.0 * pssMargin) * (pssThetaMax - theta) / pssThetaSpan;
  // ReprojectionRectification RayTexelBoundaries: r = t sin(theta), uniform in r.
  float texelLength = sinTheta > 0.0 ? pssRMax / (float(pssColumns) * sinTheta) : 1e30;
  float hit = min(s / texelLength, float(pssColumns));

  vec4 a[PSS_LAYERS]; // FourierRayCoefficients, layer by layer like the basis
  for (int l = 0; l < PSS_LAYERS; ++l)
  {
    vec2 c = pssLayerFrequencies(l);
    vec2 cz = c * z;
    a[l] = vec4(2.0 * cos(cz.x) / c.x, -2.0 * sin(cz.x) / c.x, 2.0 * cos(cz.y) / c.y,
      -2.0 * sin(cz.y) / c.y);
  }

  float fraction = 0.0;
  for (int j = 0; j < pssRegions; ++j)
  {
    float begin = float(pssRegionStart[j]);
    float end = float(pssRegionStart[j + 1]);
    if (begin >= hit && j > 0)
    {
      break;
    }
    bool whole = hit >= end;
    // Texel i holds the prefix up to its far boundary: the prefix up to u sits at u - 0.5.
    float at = clamp(whole ? end - 0.5 : hit - 0.5, begin + 0.5, end - 0.5);
    vec2 uv = vec2(at / float(pssColumns), row);
    float v = 0.5;
    for (int l = 0; l < PSS_LAYERS; ++l)
    {
      v += dot(a[l], texture(pssFilteredBasis, vec3(uv, float(l))));
    }
    if (pssRingingSuppression != 0)
    {
      v = 1.04 * (v - 0.5) + 0.52; // FourierBasis SuppressRinging (Sec. 4.2)
    }
    v = clamp(v, 0.0, 1.0);
    float tEnd = whole ? end * texelLength : s;
    fraction += pssSegmentWeight(pssSigmaT, begin * texelLength, tEnd) * v;
  }
  return fraction;
}
