#ifndef pss_TransmittanceWeights_h
#define pss_TransmittanceWeights_h
/**
 * @file TransmittanceWeights.h
 * @brief The weights T(i, Delta) of Eq. 3, the normalised prefix sums of Sec. 5, and the
 * paper's constant-growth model T'(i, Delta) of Sec. 6.1 (kept to measure it, not to use it).
 *
 * Texels are indexed from 0 here: texel i of a row covers [i Delta, (i+1) Delta] along the
 * reference ray, which is Eq. 3's texel i+1.
 */

#include <vector>

namespace pss
{

/**
 * Eq. 3 with 0-based i: T = exp(-i Delta sigma_t) (1 - exp(-Delta sigma_t)), the scattering
 * weight of texel i, i.e. Integral over the texel of sigma_t exp(-sigma_t t) dt.
 */
double TransmittanceWeight(int i, double delta, double sigmaT);

/// Sum of T over texels 0..n-1 in closed form: 1 - exp(-n Delta sigma_t) (Sec. 5).
double TransmittanceWeightSum(int n, double delta, double sigmaT);

/**
 * The share of texel [tPrev, tCur] in the weight of the whole segment [tStart, tCur]:
 * T(texel) / sum of T over [tStart, tCur]. This is the update factor of a running normalised
 * prefix sum (Sec. 5: "we divide the sum of weighted basis functions by the sum of weights"):
 *   avg_i = avg_(i-1) + (B_i - avg_(i-1)) * NormalisedTexelShare(...).
 * Stable for sigma_t -> 0 (tends to (tCur - tPrev) / (tCur - tStart), a plain average) and for
 * large optical depths (tends to 1 for the first texel, 0 after). Returns 1 for an empty
 * segment.
 */
double NormalisedTexelShare(double tStart, double tPrev, double tCur, double sigmaT);

/**
 * Texel boundaries 0, Delta, 2 Delta, ..., n Delta of a uniform row (reprojection
 * rectification, Sec. 3.2): n + 1 values.
 */
std::vector<double> UniformTexelBoundaries(int n, double delta);

/**
 * Sec. 6.1, "Weighting Along the Rays": the growth factor d fitted to three consecutive texel
 * centre distances t0 < t1 < t2 along a ray, d = (t2 - t1) / (t1 - t0).
 */
double GrowthFactorFromTexelCentres(double t0, double t1, double t2);

/**
 * The paper's T'(i, Delta) with 0-based i: the texel i covers
 * [Delta sum_(j<i) d^j, Delta sum_(j<=i) d^j], so
 * T' = exp(-Delta sigma_t sum_(j<i) d^j) (1 - exp(-Delta sigma_t d^i)).
 * (The paper's printed sum runs j = 1..i with 1-based i, which for d = 1 disagrees with Eq. 3
 * by one texel; the 0-based reading agrees with Eq. 3.)
 */
double GrowthModelWeight(int i, double delta, double d, double sigmaT);

/// Texel boundaries of the constant-growth model: 0, Delta, Delta (1 + d), ...: n + 1 values.
std::vector<double> GrowthModelTexelBoundaries(int n, double delta, double d);

} // namespace pss

#endif
