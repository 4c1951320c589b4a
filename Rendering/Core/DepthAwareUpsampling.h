#ifndef pss_DepthAwareUpsampling_h
#define pss_DepthAwareUpsampling_h
/**
 * @file DepthAwareUpsampling.h
 * @brief The in-scattering evaluated at one pixel of each f x f block and upsampled with the
 *        depth buffer's help (vtkScatteringPass::ImageSampleDistance).
 *
 * The in-scattered light varies slowly across the screen except where the rays' lengths jump
 * (silhouettes) and at the shafts' edges. A low-resolution texel q holds the in-scattering of
 * the ray of one full-resolution pixel, SamplePixel(q) (the block's centre, clamped into the
 * viewport), and its length s. A full-resolution pixel blends the texels around it
 * (UpsamplingTapsOf) with their bilinear weights, keeping only the taps whose rays end near
 * its own (DepthAwareWeights): the in-scattering along two rays of lengths s_i and s differs
 * by at most 1 - exp(-sigma_t |s_i - s|) <= sigma_t |s_i - s| of the radiance scale where
 * they see the same shadows (its integrand is sigma_t exp(-sigma_t t) V(t) <= sigma_t), so a
 * tolerance on the optical depth between them bounds what a tap across a silhouette could
 * get wrong. A pixel none of whose taps is near (a feature thinner than the block) evaluates
 * its own ray. What is left is the blur of the shafts' edges over the block, measured in
 * docs/accuracy.md.
 * pssCompositeCommon.glsl implements the same taps and test.
 */

namespace pss
{

/// A tap may end at most this optical depth from the pixel's own ray end (sigma_t |s_i - s|):
/// 0.4% of the radiance scale, under the presets' own error (docs/accuracy.md).
constexpr double UpsamplingOpticalDepthTolerance = 0.004;

/// Low-resolution texels along an axis of @p size pixels at sample distance @p factor.
inline int LowResolutionSize(int size, int factor)
{
  return (size + factor - 1) / factor;
}

/// The pixel (along an axis of @p size pixels) whose ray low-resolution texel @p q evaluates.
inline int SamplePixel(int q, int factor, int size)
{
  const int p = q * factor + factor / 2;
  return p < size - 1 ? p : size - 1;
}

/// The four low-resolution texels around a pixel and their bilinear weights.
struct UpsamplingTaps
{
  int X[2] = { 0, 0 }; ///< texel columns (left, right), clamped into the texture
  int Y[2] = { 0, 0 }; ///< texel rows (bottom, top)
  double Fx = 0.0;     ///< weight of the right column (1 - Fx of the left)
  double Fy = 0.0;     ///< weight of the top row
  /// Weight of tap (i, j), i the column and j the row index (0 or 1).
  double Weight(int i, int j) const { return (i ? Fx : 1.0 - Fx) * (j ? Fy : 1.0 - Fy); }
};

/// The taps of pixel (@p x, @p y) of the viewport, for a low-resolution texture of
/// @p lowWidth x @p lowHeight texels at sample distance @p factor.
UpsamplingTaps UpsamplingTapsOf(int x, int y, int factor, int lowWidth, int lowHeight);

/**
 * The weights a pixel whose ray ends at @p s gives its taps (@p w[i + 2 j] for tap (i, j),
 * @p tapS[i + 2 j] the length of that tap's ray): the bilinear weights of the taps whose rays
 * end within UpsamplingOpticalDepthTolerance of optical depth from it under extinction
 * @p sigmaT, the others 0, normalised to sum to 1. Returns false, the weights all 0, if no tap
 * of non-zero bilinear weight is near: the pixel evaluates its own ray.
 */
bool DepthAwareWeights(
  const UpsamplingTaps& taps, double sigmaT, double s, const double tapS[4], double w[4]);

/// The blend of the taps' values (@p tapValue[i + 2 j] of tap (i, j)) with weights @p w.
template <typename T>
T UpsampledValue(const double w[4], const T tapValue[4])
{
  return tapValue[0] * w[0] + tapValue[1] * w[1] + tapValue[2] * w[2] + tapValue[3] * w[3];
}

} // namespace pss

#endif
