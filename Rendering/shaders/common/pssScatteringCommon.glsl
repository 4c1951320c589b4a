// The core's formulas in GLSL, shared by every stage (compute and fragment). Each function
// names its counterpart in Rendering/Core; the tests compare the two.
const float pssPi = 3.14159265358979;

// ScatteringPhysics OneMinusExp: 1 - exp(-x), accurate for small x (docs/accuracy.md, Numerics).
float pssOneMinusExp(float x)
{
  return x < 1e-3 ? x * (1.0 - x * (0.5 - x / 6.0)) : 1.0 - exp(-x);
}

// ReprojectionRectification DepthOfTheta: the rectified depth of a view ray at angle theta to
// the light's axis (the reprojection's and the positional light's), unclamped.
float pssDepthOfTheta(float theta, float thetaMax, float thetaSpan, float margin)
{
  return margin + (1.0 - 2.0 * margin) * (thetaMax - theta) / thetaSpan;
}

// ScatteringPhysics SegmentScatteringWeight: Integral_a^b sigma_t exp(-sigma_t t) dt.
float pssSegmentWeight(float sigmaT, float a, float b)
{
  return exp(-sigmaT * a) * pssOneMinusExp(sigmaT * (b - a));
}

// ScatteringPhysics TransmittanceIntegral: Integral_0^x exp(-sigma_t t) dt, with the limit x
// as sigma_t x -> 0.
float pssTransmittanceIntegral(float sigmaT, float x)
{
  float y = sigmaT * x;
  return y < 1e-3 ? x * (1.0 - y * (0.5 - y / 6.0)) : (1.0 - exp(-y)) / sigmaT;
}

// TransmittanceWeights NormalisedTexelShare: the update factor of the running normalised
// prefix sum (Sec. 5), with the plain-average limit for a vanishing optical depth.
float pssTexelShare(float tStart, float tPrev, float tCur, float sigmaT)
{
  float whole = tCur - tStart;
  if (!(whole > 0.0))
  {
    return 1.0;
  }
  float wholeWeight = pssOneMinusExp(sigmaT * whole);
  // fp32: below 1e-7 the length ratio equals the weight ratio to float precision.
  if (wholeWeight < 1e-7)
  {
    return (tCur - tPrev) / whole;
  }
  return pssSegmentWeight(sigmaT, tPrev - tStart, tCur - tStart) / wholeWeight;
}

// Rectification TexelDistanceForm, the distance from the ray's start at texel boundary u:
// projective, t(u) = (x + y u) / (z + w u) (the reprojection's uniform steps, the linear
// rectification's harmonic ones), or, with pssAngularForms, PositionalRectification's angular
// t(u) = x sin(u y) / sin(z - u y) (1e30 where the ray never reaches boundary u). Compiled in
// where the program is built for one rectification kind.
#ifdef PSS_RECTIFICATION_KIND
const int pssAngularForms = PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_POSITIONAL ? 1 : 0;
#else
uniform int pssAngularForms;
#endif

float pssFormDistance(vec4 form, float u)
{
  if (u <= 0.0)
  {
    return 0.0;
  }
  if (pssAngularForms == 0)
  {
    return (form.x + form.y * u) / (form.z + form.w * u);
  }
  float beta = u * form.y;
  float gap = sin(form.z - beta);
  return beta < form.z && gap > 0.0 ? min(form.x * sin(beta) / gap, 1e30) : 1e30;
}
