/**
 * @class   vtkLightDepthMap
 * @brief   Renders the depth of a renderer's opaque props as seen through an explicit
 *          world-to-clip matrix: the light's shadow map (Sec. 3.2), or (later) the shadow map
 *          born rectified under the linear rectification matrix (Sec. 6.1).
 *
 * Every visible prop is drawn, also those culled from the camera's view: they can shadow it.
 * Depth is clamped (GL_DEPTH_CLAMP, Sec. 6.1), so that blockers beyond the matrix's depth range
 * still land in the map at its near or far end. A volume is drawn as its shadow caster, the
 * surface where its opacity crosses a threshold (vtkScatteringVolumeShadow); translucent
 * geometry casts no shadow. Under MPI the map is every rank's: each draws its pieces, and the maps are reduced
 * by their minimum (Frame/Parallel.h). Internal to the scattering passes.
 */
#ifndef vtkLightDepthMap_h
#define vtkLightDepthMap_h

#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

class vtkCamera;
class vtkMultiProcessController;
class vtkOpaquePass;
class vtkOpenGLFramebufferObject;
class vtkRenderer;
class vtkScatteringVolumeShadow;
class vtkTextureObject;
class vtkWindow;

class vtkLightDepthMap : public vtkObject
{
public:
  static vtkLightDepthMap* New();
  vtkTypeMacro(vtkLightDepthMap, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Renders @p renderer's opaque props through @p worldToClip into a depth texture of
   * width x height (created or resized as needed). Window depth 1 means no blocker.
   * @p drawProps false only clears the map (nothing can shadow the frustum).
   * Returns the number of props rendered.
   */
  int Render(vtkRenderer* renderer, const glm::dmat4& worldToClip, int width, int height,
    bool drawProps = true);

  /// The processes whose maps are reduced into one (nullptr: none; set by the pass).
  void SetController(vtkMultiProcessController* controller) { this->Controller = controller; }
  /// The casters drawn for volumes (nullptr: volumes cast no shadow; set by the pass).
  void SetVolumeShadow(vtkScatteringVolumeShadow* casters) { this->VolumeShadow = casters; }

  /// Bytes each rank sent to reduce the last map over the ranks (0 in one process).
  long long GetReducedBytes() const { return this->ReducedBytes; }
  /// The depth texture (nullptr before the first Render), 32-bit float depth, nearest filter.
  vtkTextureObject* GetDepthTexture() { return this->DepthTexture; }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkLightDepthMap();
  ~vtkLightDepthMap() override;

private:
  vtkLightDepthMap(const vtkLightDepthMap&) = delete;
  void operator=(const vtkLightDepthMap&) = delete;

  vtkSmartPointer<vtkTextureObject> DepthTexture;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkCamera> LightCamera;
  vtkNew<vtkOpaquePass> Opaque;
  long long ReducedBytes = 0;
  vtkMultiProcessController* Controller = nullptr; ///< the pass's, which holds it
  vtkScatteringVolumeShadow* VolumeShadow = nullptr; ///< the pass's, which holds it
};

#endif
