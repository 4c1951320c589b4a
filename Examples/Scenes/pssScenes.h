/**
 * @file pssScenes.h
 * @brief The built-in scenes, each chosen to stress something (docs/usage.md, "The render CLI").
 *
 * - `scaffold` (default): the isosurface of Data/porous_scaffold.vtk, a porous gyroid volume of
 *   the kind micro-CT gives, over a ground plane: light shafts through its channels.
 * - `spheres`: spheres over a ground plane, simple enough to check against closed forms.
 * - `colonnade`: two rows of columns under a roof of beams: shafts through openings.
 * - `forest` (or `forest:N` for N trees, default 2000): thousands of thin trunks and branches,
 *   the high-depth-complexity case where min-max acceleration structures fail (Sec. 7).
 * - `plume`: the isosurface of Data/plume.vdb, a procedural smoke plume (OpenVDB), over a
 *   floor: its ragged top lets shafts through.
 */
#ifndef pssScenes_h
#define pssScenes_h

#include "vtkActor.h"
#include "vtkSmartPointer.h"

#include <limits>
#include <string>
#include <vector>

class vtkImageData;
class vtkLight;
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
  std::string Description; ///< what was drawn, where a scene chose it (the grid and its iso)
  /// The floor StageOverFloor laid under a file's data (null when none): a caller that adds
  /// the user's own lights takes it out where it would stand between one of them and the data.
  vtkSmartPointer<vtkActor> StagedFloor;
  double StagedUp[3] = { 0, 1, 0 }; ///< the up direction the staging used (unit)
  double StagedFloorHeight = 0.0;   ///< the staged floor's height along StagedUp
};

/// How StageOverFloor stages a file's data: which way is up, and whether to lay a floor.
struct Staging
{
  double Up[3] = { 0, 1, 0 }; ///< the data's up direction (any length but 0); default +y
  bool Floor = true;          ///< lay a floor under the data to catch its shadow
};

/// What BuildVdbScene draws from a .vdb file.
struct VdbSceneOptions
{
  std::string File;
  std::string Grid;                                    ///< empty: the file's first scalar grid
  double Iso = std::numeric_limits<double>::quiet_NaN(); ///< NaN: the default (BuildVdbScene)
  bool Volume = false; ///< a GPU ray-cast volume instead of the isosurface
  double Opacity = 1.0; ///< the volume's opacity per voxel size above the iso, (0, 1]
  Staging Stage;        ///< how the grid is staged (StageOverFloor)
};

/**
 * A scalar grid of an OpenVDB file over a floor, lit by a directional light, the camera
 * framing it (in the data's own unit). Drawn as the isosurface at Iso or, with Volume, as a
 * volume whose opacity ramps from 0 to Opacity across the iso, half of it at the iso (over 10%
 * of the range for a fog volume, two voxels for a level set): its threshold shadow caster at
 * the pass's default VolumeShadowThreshold (0.5) is that isosurface.
 * The default iso is a level set's zero crossing, else a quarter of the way from the grid's
 * smallest value to its largest (for a fog volume, a quarter of its densest voxel's).
 * Returns false with a message in @p error for an unreadable file, a grid that is missing or
 * not scalar (the message lists the file's grids), or an iso outside the grid's values.
 */
bool BuildVdbScene(const VdbSceneOptions& options, vtkRenderer* renderer, SceneDefaults& defaults,
  std::string& error);

/**
 * A density field for a density volume medium (vtkScatteringMedium DENSITY_VOLUME) from
 * @p name: a .vti's point array @p array (empty: its active scalars), or a .vdb's scalar grid
 * of that name (empty: its first scalar grid), read as vtkImageData whose active scalars it
 * is; "plume" names Data/plume.vdb, and "smoke" or "smoke:N" the procedural SmokeField over
 * @p bounds (N^3 points, default 64). Null with a message in @p error for a file it cannot
 * read, another name, or a missing array (the message lists the file's).
 */
vtkSmartPointer<vtkImageData> MakeDensityVolume(const std::string& name, const std::string& array,
  const double bounds[6], std::string& error);

/**
 * A smoke-like density over @p bounds on @p n^3 points: rho = w^2, w = 0.5 + 0.5
 * sin(0.9 x + 0.4 z) cos(0.7 y - 0.3 z), in [0, 1], varying over a few units in every
 * direction (the tests' and the benchmark's density volume).
 */
vtkSmartPointer<vtkImageData> SmokeField(const double bounds[6], int n);

/**
 * Stages data of bounds @p b (in its own unit) for shafts, in the frame of @p staging's up
 * direction: a floor just under it along that up (unless staging.Floor is off; its actor in
 * defaults.StagedFloor), a directional light from behind and above that casts its shadow
 * towards the camera, and a camera framing the whole with that up as its view-up (what
 * BuildVdbScene gives a grid, and pss-render a mesh file). With +y up (the default) the
 * staging is the built-in scenes' convention; any other up is the same staging turned.
 */
void StageOverFloor(const double b[6], vtkRenderer* renderer, SceneDefaults& defaults,
  const Staging& staging = Staging());

/**
 * Whether @p light reaches the data from below the floor StageOverFloor laid in @p defaults
 * (a directional light that does not travel downwards along the staged up, a positional one
 * under the floor's height): that floor would stand between it and everything.
 */
bool FloorBlocksLight(const SceneDefaults& defaults, vtkLight* light);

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
