/**
 * @class   vtkScatteringCapturePass
 * @brief   Keeps its delegate's output in float: renders it into an RGBA32F colour and a
 *          32-bit depth target, reads both back, and copies them to the framebuffer.
 *
 * Render windows store 8 bits per channel; the scattering-only image of a scattering pass
 * (docs/physics.md, in the light's units) needs its float values for EXR output, the
 * tests and the benchmark. Chain it outermost: capture -> scattering pass -> scene.
 * Pixel rows run bottom to top, as OpenGL's.
 */
#ifndef vtkScatteringCapturePass_h
#define vtkScatteringCapturePass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkImageProcessingPass.h"
#include "vtkNew.h"          // for members

#include <memory> // for std::unique_ptr

class vtkFloatArray;
class vtkImageData;
#ifndef __VTK_WRAP__
namespace pss
{
namespace gl
{
class DelegateTarget;
}
}
#endif

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringCapturePass : public vtkImageProcessingPass
{
public:
  static vtkScatteringCapturePass* New();
  vtkTypeMacro(vtkScatteringCapturePass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// RGBA floats of the last frame, width x height tuples, bottom row first.
  vtkFloatArray* GetColor() { return this->Color; }
  /// Window depth ([0, 1], 1 = far plane) of the last frame, one value per pixel.
  vtkFloatArray* GetDepth() { return this->Depth; }
  /**
   * The last frame's colour as a 2D image of float scalars with @p components (1 to 4;
   * default 3, RGB), bottom row first. Returns false before the first frame.
   */
  bool GetColorImage(vtkImageData* image, int components = 3);
  /// Size of the last frame.
  vtkGetVector2Macro(Size, int);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkScatteringCapturePass();
  ~vtkScatteringCapturePass() override;

private:
  vtkScatteringCapturePass(const vtkScatteringCapturePass&) = delete;
  void operator=(const vtkScatteringCapturePass&) = delete;

  vtkNew<vtkFloatArray> Color;
  vtkNew<vtkFloatArray> Depth;
  int Size[2] = { 0, 0 };
  std::unique_ptr<pss::gl::DelegateTarget> Target;
};

#endif
