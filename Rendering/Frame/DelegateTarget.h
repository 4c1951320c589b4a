/**
 * @file Frame/DelegateTarget.h
 * @brief What the scattering pass and the capture pass both do with their delegate: render it
 * into a colour texture and a 32-bit depth texture of their own, and copy the pair to the
 * framebuffer they were called with. Internal to the passes.
 */
#ifndef pssFrameDelegateTarget_h
#define pssFrameDelegateTarget_h

#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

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
   * Renders @p delegate into the textures, which cover the window (or the state's framebuffer
   * object) so that the delegate draws at the viewport's own pixels: VTK's volume mapper and
   * order-independent translucency blit the depth of exactly that rectangle, and their blits
   * need the depth format of the window's framebuffer, which these textures have (24-bit depth
   * with 8-bit stencil where the window is stencil-capable, else 32-bit fixed point). Runs
   * @p whileBound with them still bound (for read-backs). With @p clear, clears the viewport
   * to transparent black and the far plane first (for a delegate without a camera pass).
   * Returns the props rendered.
   */
  int Render(const vtkRenderState* s, vtkRenderPass* delegate,
    const std::function<void()>& whileBound = {}, bool clear = false);

  /// Multiplies the colour's RGB over the last viewport by @p factor (alpha and depth kept).
  void MultiplyColor(float factor);
  /// Replaces the depth over the last viewport by @p depth's (the same format; OpenGL 4.3).
  void CopyDepthFrom(vtkTextureObject* depth);

  /**
   * The viewport of the last Render (x, y, width, height), as vtkCameraPass sets it for the
   * delegate: the renderer's tiled viewport in window pixels (its origin need not be 0:
   * renderers side by side, tiles of a large screenshot), or (0, 0, size) of the framebuffer
   * object the state names. Set before @p whileBound runs.
   */
  const int* GetLastViewport() const { return this->Viewport; }

  /**
   * Draws the colour (black if @p black) and the depth into the framebuffer that is bound,
   * over the viewport that is set, pixel for pixel (gl_FragCoord addresses the textures),
   * the RGB times @p colorScale. Returns false, after reporting, if its shader failed.
   */
  bool CopyToFramebuffer(bool black, float colorScale = 1.0f);

  vtkTextureObject* Color();
  vtkTextureObject* Depth();
  /// Whether Depth() is 24-bit depth with 8-bit stencil (else 32-bit fixed point).
  bool IsDepthStencil() const { return this->DepthStencil; }
  /// Bytes of the two textures.
  long long Bytes() const;
  /// Drops the GL objects; they free themselves through their resource callbacks, also when
  /// the window was finalized before (ParaView's view teardown).
  void Release();

private:
  static void GetViewport(const vtkRenderState* s, int viewport[4]);

  unsigned int ColorFormat;
  bool DepthStencil = false;
  int Viewport[4] = { 0, 0, 0, 0 };
  vtkWeakPointer<vtkOpenGLRenderWindow> Context; ///< weak: a deleted window reads null
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> ColorTexture;
  vtkSmartPointer<vtkTextureObject> DepthTexture;
  vtkOpenGLQuadHelper* CopyQuad = nullptr;
  vtkOpenGLQuadHelper* MultiplyQuad = nullptr;
};

} // namespace gl
} // namespace pss

#endif
