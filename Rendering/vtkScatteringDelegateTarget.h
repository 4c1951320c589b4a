/**
 * @file vtkScatteringDelegateTarget.h
 * @brief What the scattering pass and the capture pass both do with their delegate: render it
 * into a colour texture and a 32-bit depth texture of their own, and copy the pair to the
 * framebuffer they were called with. Internal to the passes.
 */
#ifndef vtkScatteringDelegateTarget_h
#define vtkScatteringDelegateTarget_h

#include "vtkSmartPointer.h"

#include <functional>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderPass;
class vtkRenderState;
class vtkTextureObject;

namespace pss
{
namespace gl
{

class DelegateTarget
{
public:
  /// @p colorFormat: GL internal format of the colour texture (GL_RGBA16F, GL_RGBA32F).
  explicit DelegateTarget(unsigned int colorFormat);
  DelegateTarget(const DelegateTarget&) = delete;
  DelegateTarget& operator=(const DelegateTarget&) = delete;
  ~DelegateTarget();

  /**
   * Renders @p delegate into the textures (created or resized to width x height); runs
   * @p whileBound with them still bound (for read-backs). Returns the props rendered.
   */
  int Render(const vtkRenderState* s, vtkRenderPass* delegate, int width, int height,
    const std::function<void()>& whileBound = {});

  /**
   * Draws the colour (black if @p black) and the depth into the framebuffer that is bound,
   * over the viewport that is set. Returns false, after reporting, if its shader failed.
   */
  bool CopyToFramebuffer(bool black);

  vtkTextureObject* Color();
  vtkTextureObject* Depth();
  /// Bytes of the two textures.
  long long Bytes() const;
  /// Drops the GL objects; they free themselves through their resource callbacks, also when
  /// the window was finalized before (ParaView's view teardown).
  void Release();

private:
  unsigned int ColorFormat;
  vtkOpenGLRenderWindow* Context = nullptr;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> ColorTexture;
  vtkSmartPointer<vtkTextureObject> DepthTexture;
  vtkOpenGLQuadHelper* CopyQuad = nullptr;
};

} // namespace gl
} // namespace pss

#endif
