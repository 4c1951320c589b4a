// pss-render's scene from the user: a mesh file as the scene, and the lights of the flags.
#ifndef pssRenderScene_h
#define pssRenderScene_h

#include "pssRenderFlags.h"
#include "pssScenes.h"

#include <map>
#include <string>

class vtkLight;
class vtkRenderer;

namespace pss
{
namespace render
{

/// A mesh file (.ply, .obj, .stl, .vtp, .vtk) as the scene: its surface, staged as @p staging
/// says (pss::scenes::StageOverFloor); false with @p error naming the file when it cannot be
/// read.
bool BuildMeshScene(const std::string& file, const pss::scenes::Staging& staging,
  vtkRenderer* renderer, pss::scenes::SceneDefaults& d, std::string& error);

/**
 * Sets @p light from a type (directional, spot, point) and the settings of the --light-* flags
 * or of an --add-light, by key: position, focal-point, cone-angle, exponent, attenuation,
 * texture (an image file, the light's vtkScatteringPass::LIGHT_TEXTURE), and for --add-light
 * also direction (directional: the way it travels), intensity, color.
 * @p prefix names them in errors ("--light-" or "--add-light "); a bad one throws BadFlag.
 */
void ConfigureLight(vtkLight* light, const std::string& type,
  const std::map<std::string, std::string>& keys, const std::string& prefix);

/// How a file's data is staged (--up, --floor, else the given --camera-view-up's up); a
/// built-in scene has its own staging and refuses both flags (BadFlag).
pss::scenes::Staging StagingOf(const Flags& flags, bool builtInScene);

/// Removes @p view's staged floor where it would stand between one of the renderer's lights
/// and the data (pss::scenes::FloorBlocksLight), with a note, and then resets the clipping
/// range if @p resetClipping.
void LeaveOutBlockingFloor(pss::scenes::SceneDefaults& view, vtkRenderer* renderer, bool resetClipping);

} // namespace render
} // namespace pss

#endif
