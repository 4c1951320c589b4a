/**
 * @class   vtkScatteringGeometry
 * @brief   Translates VTK's camera and lights into the GPU-free core's terms.
 *
 * The scattering passes take their camera and light from the renderer they draw. This class
 * holds that translation in one place: which light scatters (docs/physics.md: the first
 * light that is switched on and is not a headlight), the direction it travels, and the camera
 * frustum as pss::CameraFrustum in world coordinates.
 *
 * @sa pss::CameraFrustum pss::Rectification
 */
#ifndef vtkScatteringGeometry_h
#define vtkScatteringGeometry_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for DescribeMissingLight
#include <vector> // for FindScatteringLights

#include "EpipolarGeometry.h" // for pss::CameraFrustum
#include "SceneLight.h"       // for pss::SceneLight

class vtkCamera;
class vtkLight;
class vtkRenderer;

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringGeometry : public vtkObject
{
public:
  static vtkScatteringGeometry* New();
  vtkTypeMacro(vtkScatteringGeometry, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The renderer's scattering light: its first light that is switched on and is not a
   * headlight (camera lights count as headlights: they move with the eye and cast no shafts
   * the viewer can see). nullptr if there is none.
   */
  static vtkLight* FindScatteringLight(vtkRenderer* renderer);

#ifndef __VTK_WRAP__
  /// Every light FindScatteringLight could return, in the renderer's order.
  static std::vector<vtkLight*> FindScatteringLights(vtkRenderer* renderer);
#endif

  /// Why FindScatteringLight found none, for a warning: no light, every light off, or only
  /// headlights and camera lights.
  static std::string DescribeMissingLight(vtkRenderer* renderer);

  /**
   * Unit direction a light travels, from its Position towards its FocalPoint, in world
   * coordinates (a light's transform matrix, if set, is applied). Returns false, leaving
   * @p direction untouched, when Position and FocalPoint coincide.
   */
  static bool GetLightTravelDirection(vtkLight* light, double direction[3]);

#ifndef __VTK_WRAP__
  /**
   * @p light as the core's light model (pss::SceneLight): directional unless Positional; a
   * spot for a cone angle of 90 or less, a point light above (as VTK's shaders test it); its
   * exponent, attenuation values and E0 = Intensity x DiffuseColor; transformed positions.
   */
  static pss::SceneLight GetSceneLight(vtkLight* light);
#endif

  /**
   * The camera's view frustum in world coordinates for an image of the given aspect
   * (width / height), as the core needs it: perspective or parallel projection, with the
   * window centre of an off-axis tile.
   */
  static pss::CameraFrustum GetCameraFrustum(vtkCamera* camera, double aspect);

protected:
  vtkScatteringGeometry() = default;
  ~vtkScatteringGeometry() override = default;

private:
  vtkScatteringGeometry(const vtkScatteringGeometry&) = delete;
  void operator=(const vtkScatteringGeometry&) = delete;
};

#endif
