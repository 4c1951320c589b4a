#ifndef pss_FourierBasis_h
#define pss_FourierBasis_h
/**
 * @file FourierBasis.h
 * @brief Linearised visibility via a truncated Fourier series (Appendix A, Sec. 4.2).
 *
 * The visibility of a point at rectified depth z behind a texel of stored depth z_i is the step
 * V_{z_i}(z) = 1 if z < z_i (lit) else 0. Appendix A writes it as
 *   V_{z_i}(z) ~= 0.5 + sum_k a_k(z) B_k(z_i)
 * with c_k = pi (2k - 1), B_(2k-1) = sin(c_k z_i), B_(2k) = cos(c_k z_i),
 * a_(2k-1) = 2 cos(c_k z) / c_k, a_(2k) = -2 sin(c_k z) / c_k.
 *
 * On the meaning of M: Appendix A's indices give M/2 frequencies, but the paper's memory figures
 * (Sec. 5: 8 x RGBA8 = 32 values for M = 16; Fig. 7: 32 MB at 1024^2 for M = 16) mean M
 * frequencies, each a sine and a cosine. We follow the memory figures: k = 1..M, 2M values
 * (docs/accuracy.md, Numerics). Values are stored interleaved: index 2(k-1) holds the sine term,
 * 2(k-1)+1 the cosine term.
 */

#include <vector>

namespace pss
{

/// True for the coefficient counts the product supports: 8, 16, 32, 64.
bool IsSupportedCoefficientCount(int m);

/// Number of stored values per texel for M frequencies (a sine and a cosine each): 2M.
inline int BasisValueCount(int m)
{
  return 2 * m;
}

/// Frequency c_k = pi (2k - 1), k = 1..M (Appendix A).
double FourierFrequency(int k);

/// Basis values B_1..B_2M of a stored depth z_i (Appendix A); @p out is resized to 2M.
void FourierBasis(double zi, int m, std::vector<double>& out);

/// Ray coefficients a_1..a_2M for a ray at rectified depth z (Appendix A); @p out resized to 2M.
/// With @p lanczos, each frequency's pair times LanczosSigma(k, m).
void FourierRayCoefficients(double z, int m, std::vector<double>& out, bool lanczos = false);

/**
 * Lanczos' sigma factor of frequency k of M, sinc((2k - 1) / (2M + 1)) with sinc(x) =
 * sin(pi x) / (pi x): the truncated series of a step overshoots by 9% whatever M (Gibbs),
 * and these factors, the series averaged over its shortest period, bring the ripple under 1%
 * for a ramp about twice as wide (not in the paper; TestFourierBasis measures both). A lit
 * ray's visibility then stays within 1% of 1 without the bias of ringing suppression.
 */
double LanczosSigma(int k, int m);

/**
 * The ray's depth with Annen et al. 2007's offset (Sec. 4.2): z - offset / M. M frequencies
 * reconstruct the step "lit iff z < z_i" as a ramp about 1/M of the depth range wide, centred
 * on z_i, so the surface a view ray ends on shadows the stretch of the ray in front of it:
 * every ray that reaches a surface loses light near its end (the paper deems this harmless;
 * measured, it is most of the error on lit scenes: TestFourierBasis, docs/accuracy.md). The
 * offset moves the ramp behind the blockers by a fraction of its width.
 */
double OffsetRayDepth(double z, int m, double offset);

/// Reconstructed visibility 0.5 + sum_k a_k B_k (Sec. 4.1, Appendix A), unclamped.
double ReconstructVisibility(const std::vector<double>& rayCoefficients, const double* basis);

/// Ringing suppression of Sec. 4.2, 1.04 (V - 0.5) + 0.52, followed by the [0,1] clamp of Sec. 5.
double SuppressRinging(double v);

/// Final visibility of a normalised filtered value: optional ringing suppression, then clamp.
double ClampVisibility(double v, bool ringingSuppression);

} // namespace pss

#endif
