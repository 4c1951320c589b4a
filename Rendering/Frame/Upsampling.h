/**
 * @file Frame/Upsampling.h
 * @brief The GL objects of vtkScatteringPass::ImageSampleDistance (DepthAwareUpsampling.h):
 *        the low-resolution in-scattering, the list of the pixels that evaluate their own ray
 *        and its flags, and the points that draw them. Internal to the passes; every object
 *        lives in one context.
 *
 * A frame at sample distance f > 1 runs, inside the composite:
 *  1. RenderLowResolution: one RGBA32F texel per f x f block, the in-scattering of the block's
 *     sample pixel in rgb and its ray's length in a;
 *  2. FindSilhouettes (pssFindSilhouettes.comp.glsl): per viewport pixel, whether any tap is
 *     near its ray; the others' flags are set and they are listed, the list being a
 *     glDrawArraysIndirect command;
 *  3. the full-resolution blend, which leaves the flagged pixels alone, and DrawSilhouettes,
 *     the composite's own program drawing the listed pixels as points.
 */
#ifndef pssFrameUpsampling_h
#define pssFrameUpsampling_h

#include "GL/GLObjects.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <functional>
#include <string>

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkTextureObject;

namespace pss
{
namespace gl
{

class Upsampling
{
public:
  Upsampling();
  ~Upsampling();
  Upsampling(const Upsampling&) = delete;
  Upsampling& operator=(const Upsampling&) = delete;

  /**
   * Runs @p draw with the low-resolution texture, @p width x @p height texels, bound as the
   * draw framebuffer, the viewport and scissor covering it, blending and the depth test off;
   * restores the framebuffer, viewport, scissor and those switches after.
   */
  void RenderLowResolution(
    vtkOpenGLRenderWindow* context, int width, int height, const std::function<void()>& draw);
  /// The low-resolution texture (nearest filtering: the blend weighs its taps itself).
  vtkTextureObject* LowResolution() { return this->Low; }

  /**
   * Lists the pixels of a @p width x @p height viewport that evaluate their own ray: builds
   * the compute program from @p source (pssViewRay.glsl, pssFindSilhouettes.comp.glsl), makes
   * it current, lets @p setUniforms set its uniforms and samplers, and dispatches it. Returns
   * false with the driver's log in @p error.
   */
  bool FindSilhouettes(vtkOpenGLRenderWindow* context, const std::string& source, int width,
    int height, const std::function<void(ComputeProgram&)>& setUniforms, std::string& error);
  /// The listed pixels' flags (R8, 1 where the pixel evaluates its own ray), for the blend.
  vtkTextureObject* SilhouetteFlags() { return this->Flags; }
  /// The vertex shader that places the listed pixels as points (with VTK's full-screen quad
  /// fragment template: it hands on texCoord as the quad's would).
  static const char* PointsVertexShader();
  /// Draws the listed pixels as points with @p program, current, built on PointsVertexShader.
  void DrawSilhouettes(vtkOpenGLRenderWindow* context, vtkShaderProgram* program);
  /// Pixels the last FindSilhouettes listed (reads the count back: for tests and reports).
  int ReadSilhouetteCount() const;

  long long Bytes() const;
  /// Drops the GL objects; raw ones are deleted only when @p contextCurrent.
  void Release(bool contextCurrent);

private:
  vtkWeakPointer<vtkOpenGLRenderWindow> Context; ///< weak: a deleted window reads null
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Low;
  vtkSmartPointer<vtkTextureObject> Flags;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> Points;
  ComputeProgram FindProgram;
  unsigned int ListBuffer = 0;     ///< the draw command, then the pixels
  unsigned int ListTexture = 0;    ///< a buffer texture over ListBuffer for the vertex shader
  long long ListCapacity = 0;      ///< pixels ListBuffer holds
};

} // namespace gl
} // namespace pss

#endif
