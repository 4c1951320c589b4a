#ifndef pss_RectificationSelection_h
#define pss_RectificationSelection_h
/**
 * @file RectificationSelection.h
 * @brief Which rectification a frame uses (Sec. 6.1): the linear matrix where it is sound,
 * the reprojection of a standard shadow map where it degenerates.
 *
 * The linear construction needs every view ray on the positive side of the light frustum
 * (w = p.b > 0): it fails outright when the light axis pierces the view cone (the light in
 * view or behind the camera), and its rows and depths stretch without bound as a view ray
 * approaches the axis. Auto uses it only while every view ray keeps away from the axis:
 *   - at least LinearMinAngleAlongLight (15 deg) from the light's travel direction (the light
 *     behind the camera), and
 *   - at least LinearMinAngleAgainstLight (10 deg) from the direction towards the light,
 * and the reprojection otherwise, which works everywhere. The angles are measured: in the
 * core (Core.RectificationChoice.SwitchingAngle, whole method against the exact integral,
 * M 16, 256^2), with the light behind, the linear error is 0.85% at 12.5 deg and 10.7% at
 * 10 deg (reprojection 0.8%); looking into the light it stays at 0.66% down to 4 deg (1.4% at
 * 1 deg). On the GPU (Rendering.TestRectificationModes, spheres with a low light, 512^2) the
 * linear error looking into the light is 1.6% at 8 deg and 4.8% at 6 deg against 1.3% for
 * the reprojection, hence 10 deg on that side too.
 */

#include "Rectification.h"

#include <memory>

namespace pss
{

enum class RectificationMode
{
  Auto,
  Linear,
  Reprojection
};

struct RectificationChoice
{
  std::unique_ptr<Rectification> Chosen;
  bool Linear = false;
  /// True when Linear was asked for but is impossible here (then it is the reprojection).
  bool FellBack = false;
};

/// Auto's thresholds (radians), see the file comment.
constexpr double LinearMinAngleAlongLight = 15.0 * 3.14159265358979323846 / 180.0;
constexpr double LinearMinAngleAgainstLight = 10.0 * 3.14159265358979323846 / 180.0;

/**
 * The light frustum's near plane as a fraction of its far plane for the linear rectification;
 * 0 keeps the paper's construction (fitted to the camera's near plane). Raising it moves
 * columns from next to the eye out to the far field, but the stretch from the eye to the near
 * plane becomes the first column, n / (omega . b) long on each ray: measured, 1/32 lowers the
 * error on the spheres scene, where nothing is near the eye (Core.RectificationChoice.
 * LightFrustumNearPlane: 1.63% against 2.19%), and ruins the colonnade, where the camera
 * stands among the columns (the map alone: 40% against 1.9%, Rendering.RectifiedMap.colonnade).
 * Which is right depends on where the scene's detail is, so the default stays 0.
 */
constexpr double LinearNearRatio = 0.0;

/**
 * The rectified map's columns when the pass derives them from the screen (Sec. 5): the larger
 * screen side, at most 1024, times 2 from M 32 on. Measured (docs/accuracy.md, 320x180,
 * M 32, shadow error over the shadow signal): 2x the columns takes the forest from 0.18 to
 * 0.11 and the colonnade from 0.053 to 0.030, 4x to 0.074 and 0.023; at M 16 the same 2x
 * buys less (forest 0.18 to 0.13), and the series' own limit takes over.
 */
int DefaultRectifiedColumns(int width, int height, int coefficients);

/// True if Auto uses the linear rectification for this camera and light.
bool LinearRectificationSuitable(const CameraFrustum& camera, const glm::dvec3& lightDirection);

/**
 * The rectification of @p mode (Auto by the criterion above); a parallel camera always gets
 * the ParallelRectification (check IsValid: not within 1 degree of the light axis); @p sceneBounds (or nullptr)
 * fits the linear light frustum's near plane to the scene (LinearRectification);
 * @p margin: the depth margin.
 */
RectificationChoice SelectRectification(const CameraFrustum& camera,
  const glm::dvec3& lightDirection, RectificationMode mode, const double* sceneBounds = nullptr,
  double margin = 0.1);

} // namespace pss

#endif
