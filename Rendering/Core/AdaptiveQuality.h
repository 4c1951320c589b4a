#ifndef pss_AdaptiveQuality_h
#define pss_AdaptiveQuality_h
/**
 * @file AdaptiveQuality.h
 * @brief The adaptive quality mode: M, the storage, the map and the rectification chosen each
 *        time the prefilter runs, from what the frame contains.
 *
 * The mode chooses one of the presets' settings (Fast, Balanced, Accurate; the benchmark
 * measured each on or near its scenes' Pareto fronts) from two signals of the frame:
 *  - the shadow edges its rays see (RowShadowEdges): the rectified shadow map's depth
 *    discontinuities per row, counted on the GPU by pssMeasureEdges.comp.glsl, each weighted
 *    by the medium's transmittance from the eye to it. The Fourier series' error sits at the
 *    edges (about 1/M of the depth range around each), so it grows with their number; the
 *    weight carries the optical depth of the medium (a thick one hides far edges). A rule on
 *    the optical depth alone (M 8 beyond 3) measured wrong: the forest at sigma_t 0.08
 *    (optical depth 6.4 across the view) has relative RMSE 0.101 at Fast, 0.077 at Balanced;
 *  - the light's axis near the view: where the shafts converge on the epipole, the presets'
 *    errors are 2 to 4 times those across the view (docs/accuracy.md).
 * The rule (ChooseQualityLevel) and its thresholds were measured on the built-in scenes
 * (docs/accuracy.md, "Quality that follows the scene").
 */

#include <cmath>

namespace pss
{

/// The settings the adaptive mode chooses between: the presets'.
enum class QualityLevel
{
  Fast = 0,
  Balanced = 1,
  Accurate = 2
};

/// What a quality level sets (a preset, vtkPrefilteredScatteringPass::SetQuality, sets the same).
struct QualitySettings
{
  int Coefficients = 16;    ///< M
  int StoragePrecision = 16; ///< bits per filtered-basis value
  int Columns = 0;          ///< rectified map columns; 0: from the screen
  int Rows = 0;             ///< rectified map rows; 0: from the screen
  bool Reprojection = false; ///< force the reprojection (else Auto's choice)
};

QualitySettings QualityLevelSettings(QualityLevel level);

/// A depth step between neighbouring texels of a rectified row larger than this (in the map's
/// normalised depth) is a shadow edge: half the ramp of M 16's series (1/M wide), so steps the
/// reconstruction blurs anyway do not count. Empty texels (depth 1) count as the far end.
constexpr double ShadowEdgeDepthStep = 1.0 / 32.0;

/**
 * One rectified row's shadow edges, as pssMeasureEdges.comp.glsl counts them: the texels i
 * (1 <= i < columns) whose depth differs from texel i-1's by more than ShadowEdgeDepthStep,
 * each weighted by exp(-sigmaT t_i), t_i the reference ray's distance to the texels' boundary
 * (@p distance(i), the row's texel distance form). @p depth holds @p columns values.
 */
template <typename Distance>
double RowShadowEdges(const float* depth, int columns, double sigmaT, Distance distance);

/// The frame's signals (vtkPrefilteredScatteringPass measures them after stage 1).
struct SceneComplexity
{
  /// RowShadowEdges averaged over the rectified map's rows.
  double ShadowEdges = 0.0;
  /// The smallest angle (radians) between a view ray and the light's axis, either way.
  double AngleToLightAxis = 1.0;
};

/// Thresholds of ChooseQualityLevel (docs/accuracy.md has the measurements behind them).
struct AdaptiveThresholds
{
  /// ShadowEdges above which Balanced is chosen over Fast.
  double BalancedEdges = 1.5;
  /// ShadowEdges above which Accurate is chosen.
  double AccurateEdges = 4.0;
  /// Within this angle (radians, 15 deg: Auto's limit for the linear map) of the light's
  /// axis, at least Balanced.
  double NearAxisAngle = 0.2617993877991494;
  /// A level is left for a cheaper one only when the edges fall this factor below its
  /// threshold, so that a scene near a threshold does not switch every frame.
  double Hysteresis = 0.8;
};

/**
 * The level for a frame with these signals, given the level of the last prefilter run
 * (@p previous; Balanced for the first).
 */
QualityLevel ChooseQualityLevel(const SceneComplexity& scene, QualityLevel previous,
  const AdaptiveThresholds& thresholds = AdaptiveThresholds());

/**
 * The level kept after the map was rendered again at @p wanted (what @p current's map asked
 * for) and measured: @p wanted if its own map asks for it too (@p wantedMapAsks), else the
 * better of the two. The maps of two levels can disagree (a point light's 256x256 Fast map
 * and its Balanced map from the screen each asked for the other), and the level would then
 * alternate from frame to frame.
 */
QualityLevel SettleQualityLevel(QualityLevel current, QualityLevel wanted, QualityLevel wantedMapAsks);

/// A change of level whose new map disagreed (SettleQualityLevel), remembered so that the
/// next frames do not render the map twice to find that again.
struct RefusedLevelChange
{
  int From = -1;
  int To = -1;
  double ShadowEdges = 0.0; ///< what From's map measured when the change was refused
  /// Within this relative change of those edges the scene is taken to be the same.
  static constexpr double SameScene = 0.25;
  /// True if going from @p current to @p wanted, on a map of @p current measuring @p edges, is
  /// the refused change in the same scene.
  bool Refuses(QualityLevel current, QualityLevel wanted, double edges) const
  {
    return int(current) == this->From && int(wanted) == this->To &&
      std::abs(edges - this->ShadowEdges) <= SameScene * this->ShadowEdges;
  }
};

/// "Fast", "Balanced" or "Accurate".
const char* QualityLevelName(QualityLevel level);

/**
 * The most rays the adaptive mode evaluates per frame and light at @p level: 2^18 at Accurate,
 * whose M 32 composite makes a ray dearer than the blend that fewer of them need, and 2^17 at
 * Balanced, whose scenes have fewer shadow edges, so that blocks lose less of them (on the
 * scaffold the error falls from N 2 to 4 at 1920x1080, and the frame's time by 13%;
 * docs/accuracy.md, "Fewer rays"); Fast evaluates every pixel.
 */
long long AdaptiveRayBudget(QualityLevel level);

/**
 * The adaptive mode's ImageSampleDistance for a @p width x @p height view at @p level: the
 * smallest N whose ceil(width / N) x ceil(height / N) rays fit AdaptiveRayBudget (at most 8):
 * at Balanced 2 at 960x540, 3 at 1280x720, 4 at 1920x1080; at Accurate 1 up to 512x512,
 * 2 at 1280x720, 3 at 1920x1080. 1 at Fast, whose M 8 composite costs less than N > 1's
 * silhouettes and blend, and for a @p positional light, whose glow peaks at the light, where
 * blending blocks loses it (docs/accuracy.md, "Fewer rays").
 */
int AdaptiveSampleDistance(QualityLevel level, bool positional, int width, int height);

/**
 * The ray march's steps (equi-angular, PositionalMarch.h) that the adaptive mode may use for
 * a spot or a @p point light instead of @p level's prefiltered settings: from the bench's
 * sweep on its spot and point scenes, steps at or below that level's error there (a spot: 16,
 * 64, 128 at Fast, Balanced, Accurate; a point light, whose cube faces make a step dearer and
 * whose march converges sooner: 16, 32, 48; docs/performance.md, "The method chosen by
 * timing").
 */
int PositionalMarchSteps(QualityLevel level, bool point);

/**
 * What the adaptive mode's timed choice weighs against @p level's prefiltered stage 2 and
 * composite: for a @p positional light the equi-angular ray march (PositionalMarchSteps); for
 * a directional one at Accurate the min-max march (Chen et al. 2011) over the same rectified
 * map, exact up to the map where M 32 truncates its series (on the bench's colonnade 0.26%
 * against 0.63%, its forest 0.66% against 0.92%: docs/performance.md); none otherwise, and
 * none at Accurate where the visibility is @p graded (a light pattern, graded volume shadows,
 * a height fog: the min-max march sums whole lit intervals of a homogeneous medium).
 */
enum class TimedAlternative
{
  None,
  RayMarch,
  MinMaxMarch
};
TimedAlternative TimedAlternativeFor(QualityLevel level, bool positional, bool graded);

/// How much faster the alternative must time to be kept over the method's own: timings of one
/// frame are noisy, and the Pareto front's criterion is 1.1x.
constexpr double PlanMargin = 1.1;

/// True if a plan keeps the ray march: its time is below the prefiltered one by PlanMargin.
/// A time that is not finite or not positive (a failed measurement) keeps the method's own.
bool MarchIsFaster(double prefilteredSeconds, double marchedSeconds);

// ---------------------------------------------------------------------------------------------

template <typename Distance>
double RowShadowEdges(const float* depth, int columns, double sigmaT, Distance distance)
{
  double edges = 0.0;
  for (int i = 1; i < columns; ++i)
  {
    const double a = depth[i - 1] >= 1.0f ? 1.0 : depth[i - 1];
    const double b = depth[i] >= 1.0f ? 1.0 : depth[i];
    if (std::abs(a - b) > ShadowEdgeDepthStep)
    {
      edges += std::exp(-sigmaT * distance(i));
    }
  }
  return edges;
}

} // namespace pss

#endif
