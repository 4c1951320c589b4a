/**
 * @class   vtkScatteringColorRangePass
 * @brief   Carries colours above 1 through ParaView's 8-bit IceT compositing: each rank's
 *          float image is divided by the largest value of all ranks before IceT reads it, and
 *          the scattering pass multiplies the composited image back.
 *
 * IceT reads each rank's colour as 8-bit RGBA, so a surface lit past 1 is clamped before the
 * scattering pass attenuates it, where serial rendering attenuates its full value. This pass
 * is IceT's geometry pass (vtkPVSynchronizedRenderer::SetRenderPass): it renders its delegate
 * into a float target, finds the largest colour channel over the ranks (a compute shader and
 * one MPI reduction), writes colour / scale and depth, and records the scale on the renderer
 * (COLOR_SCALE()). Division by one number is linear, so IceT's depth selection and its
 * premultiplied blending of ordered compositing both commute with it; what remains is 8-bit
 * quantisation of the scaled colour (docs/parallel.md). In one process, while selecting, or
 * without compute shaders (OpenGL below 4.3) it renders its delegate directly and records no
 * scale. Every rank must run it each frame (the reduction is collective): the view makes IceT
 * render empty images. Where IceT composites no depth (ordered compositing), ReduceDepth
 * hands the scattering pass the nearest depth of all ranks (SCENE_DEPTH()).
 */
#ifndef vtkScatteringColorRangePass_h
#define vtkScatteringColorRangePass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkRenderPass.h"

#include <memory> // for std::unique_ptr

class vtkInformationDoubleKey;
class vtkInformationObjectBaseKey;
class vtkMultiProcessController;

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringColorRangePass : public vtkRenderPass
{
public:
  static vtkScatteringColorRangePass* New();
  vtkTypeMacro(vtkScatteringColorRangePass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The pass that renders the rank's geometry (ParaView: a vtkPVDefaultPass).
  virtual void SetDelegatePass(vtkRenderPass* delegate);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);

  /// The ranks; default vtkMultiProcessController::GetGlobalController() at construction.
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);

  /**
   * Whether the ranks' depth is reduced too (its minimum: the nearest surface of all ranks),
   * for frames whose compositing carries no depth (IceT's ordered compositing, with volumes or
   * translucency), so that the scattering pass still sees the surfaces. Default off.
   */
  vtkSetMacro(ReduceDepth, bool);
  vtkGetMacro(ReduceDepth, bool);

  /// The renderer's key for the frame's factor, read (and removed) by vtkScatteringPass.
  static vtkInformationDoubleKey* COLOR_SCALE();
  /// The renderer's key for the reduced depth texture (with ReduceDepth), read (and removed)
  /// by vtkScatteringPass.
  static vtkInformationObjectBaseKey* SCENE_DEPTH();

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkScatteringColorRangePass();
  ~vtkScatteringColorRangePass() override;

private:
  vtkScatteringColorRangePass(const vtkScatteringColorRangePass&) = delete;
  void operator=(const vtkScatteringColorRangePass&) = delete;

  /// The largest colour channel of the target's viewport; -1 if the shader failed.
  double LargestColor();

  vtkRenderPass* DelegatePass = nullptr;
  vtkMultiProcessController* Controller = nullptr;
  double LastScale = 1.0; // the last frame's divisor (>= 1), for PrintSelf
  bool ReduceDepth = false;
  bool Warned = false;
  struct Resources;
  std::unique_ptr<Resources> GL;
};

#endif
