/**
 * @file pssScenes.h
 * @brief The built-in scenes, each chosen to stress something (README, "Scenes").
 *
 * - `scaffold` (default): the isosurface of Data/porous_scaffold.vtk, a porous gyroid volume of
 *   the kind micro-CT gives, over a ground plane: light shafts through its channels.
 * - `spheres`: spheres over a ground plane, simple enough to check against closed forms.
 * - `colonnade`: two rows of columns under a roof of beams: shafts through openings.
 * - `forest` (or `forest:N` for N trees, default 2000): thousands of thin trunks and branches,
 *   the high-depth-complexity case where min-max acceleration structures fail (Sec. 7).
 */
#ifndef pssScenes_h
#define pssScenes_h

#include <string>
#include <vector>

class vtkRenderer;

namespace pss
{
namespace scenes
{

/// A scene's default camera and light; callers override what the user sets.
struct SceneDefaults
{
  double CameraPosition[3] = { 0, 0, 10 };
  double CameraFocalPoint[3] = { 0, 0, 0 };
  double CameraViewUp[3] = { 0, 1, 0 };
  double CameraViewAngle = 30.0;
  double LightDirection[3] = { 0, -1, 0 }; ///< the direction the light travels
  double LightIntensity = 1.0;
  double LightColor[3] = { 1, 1, 1 };
};

/// Names of the built-in scenes; the first is the default.
std::vector<std::string> SceneNames();

/// Directory of the project's data files: $PSS_DATA_DIR if set, else the source tree's Data/.
std::string DataDirectory();

/**
 * Adds scene @p name's actors and its directional light to @p renderer (switching VTK's
 * automatic light creation off) and fills @p defaults.
 * Returns false with a message in @p error for an unknown name or unreadable data.
 */
bool BuildScene(const std::string& name, vtkRenderer* renderer, SceneDefaults& defaults,
  std::string& error);

/// Sets the renderer's active camera from @p defaults and resets its clipping range.
void ApplyCamera(const SceneDefaults& defaults, vtkRenderer* renderer);

/**
 * The renderer's scene in another unit: every vtkProp3D's position and scale, the active
 * camera's position, focal point, parallel scale and clipping range multiplied by @p k (about
 * the origin). Directional lights are directions and stay.
 */
void ScaleScene(vtkRenderer* renderer, double k);

} // namespace scenes
} // namespace pss

#endif
