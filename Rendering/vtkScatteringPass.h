/**
 * @class   vtkScatteringPass
 * @brief   Base of the single-scattering passes: renders the scene, then adds the light
 *          in-scattered by a homogeneous medium from the renderer's directional light.
 *
 * A vtkImageProcessingPass: its delegate renders the scene (colour and depth) into textures;
 * the subclass computes the scattered fraction per pixel; the composite writes, per pixel,
 *
 *   L = L_surface exp(-sigma_t s) + ScatteringScale * E * albedo * f * F
 *
 * with F = Integral_0^s sigma_t exp(-sigma_t t) V(t) dt the scattered fraction, s the distance
 * from the eye to the first surface (or the far plane, or MaxDistance when that is set and
 * shorter), E = Intensity * DiffuseColor of the light, f the Henyey-Greenstein phase function
 * (DESIGN.md section 2). Colour and depth are written, so passes after it keep working.
 *
 * The scattering light is the renderer's first light that is switched on and is not a
 * headlight (vtkScatteringGeometry::FindScatteringLight). Directional lights only for now: a
 * positional light, a parallel-projection camera or a degenerate configuration gets one
 * warning and the frame is rendered without scattering. With Extinction, Albedo or
 * ScatteringScale 0 the pass only copies the scene: no work the frame does not need.
 *
 * With Timing on, each stage is bracketed by glFinish and timed by the wall clock and by a
 * GL timer query (GetStageMilliseconds, GetStageTimerKind); off, nothing is measured.
 *
 * @sa vtkPrefilteredScatteringPass vtkRayMarchedScatteringPass
 */
#ifndef vtkScatteringPass_h
#define vtkScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkImageProcessingPass.h"
#include "vtkSmartPointer.h" // for members

#include <memory> // for std::unique_ptr
#include <string> // for stage names
#include <vector> // for stage times

#ifndef __VTK_WRAP__
namespace pss
{
namespace gl
{
class DelegateTarget;
}
}
#endif
class vtkLightDepthMap;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringPass : public vtkImageProcessingPass
{
public:
  vtkTypeMacro(vtkScatteringPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Extinction coefficient sigma_t of the medium, per world unit. Default 0.05, range
   * [0, 1e6]. 0 is vacuum: no scattering, no attenuation.
   */
  vtkSetClampMacro(Extinction, double, 0.0, 1e6);
  vtkGetMacro(Extinction, double);
  ///@}

  ///@{
  /// Single-scattering albedo rho = sigma_s / sigma_t. Default 1 (no absorption), range [0, 1].
  vtkSetClampMacro(Albedo, double, 0.0, 1.0);
  vtkGetMacro(Albedo, double);
  ///@}

  ///@{
  /**
   * Henyey-Greenstein anisotropy g: 0 scatters isotropically, g > 0 forward (brightest when
   * looking into the light). Default 0, range [-0.99, 0.99].
   */
  vtkSetClampMacro(Anisotropy, double, -0.99, 0.99);
  vtkGetMacro(Anisotropy, double);
  ///@}

  ///@{
  /**
   * Longest distance from the eye over which light scatters, in world units; 0 means up to
   * the far clipping plane. Default 0, range [0, 1e30].
   */
  vtkSetClampMacro(MaxDistance, double, 0.0, 1e30);
  vtkGetMacro(MaxDistance, double);
  ///@}

  ///@{
  /**
   * Factor on the in-scattered light. Default 1: then the scattering-only output is exactly
   * the quantity of DESIGN.md section 2 in the light's units. Range [0, 1e6].
   */
  vtkSetClampMacro(ScatteringScale, double, 0.0, 1e6);
  vtkGetMacro(ScatteringScale, double);
  ///@}

  ///@{
  /**
   * Write only the in-scattered term (no surface colour, no attenuation): the image the
   * accuracy tests and the benchmark compare. Use a float framebuffer to keep its values
   * (vtkScatteringCapturePass). Default off.
   */
  vtkSetMacro(ScatteringOnly, bool);
  vtkGetMacro(ScatteringOnly, bool);
  vtkBooleanMacro(ScatteringOnly, bool);
  ///@}

  ///@{
  /// Measure the time of each stage (see the class documentation). Default off.
  vtkSetMacro(Timing, bool);
  vtkGetMacro(Timing, bool);
  vtkBooleanMacro(Timing, bool);
  ///@}

  ///@{
  /**
   * The stages timed in the last frame (with Timing on): names ("scene", "shadow map",
   * "rectification" (reprojection only), "prefilter", "composite"; for the ray-marched pass
   * the march is its composite), milliseconds, and how they were measured: "timer query", or
   * "wall clock" where the timer queries read about 0 (under 5% of the wall clock: Mesa
   * llvmpipe runs compute synchronously and its queries measure nothing). The wall-clock and
   * query times are both kept (GetStageWallMilliseconds, GetStageQueryMilliseconds).
   */
  int GetNumberOfStages() const { return static_cast<int>(this->Stages.size()); }
  const char* GetStageName(int i) const;
  double GetStageMilliseconds(int i) const;
  const char* GetStageTimerKind() const;
  double GetStageWallMilliseconds(int i) const;
  double GetStageQueryMilliseconds(int i) const;
  ///@}

  /// True if the last frame added scattering (false: it only copied the scene).
  vtkGetMacro(LastFrameScattered, bool);

  /// Texture memory held by the pass's own targets, in bytes.
  virtual long long GetTextureMemoryBytes();

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkScatteringPass();
  ~vtkScatteringPass() override;

  /// What a frame's scattering stages need, in world units, computed once by Render.
  struct FrameInput;

  /**
   * The subclass's stages before the composite (shadow map, rectification, prefilter).
   * Returns false (after an error or warning macro) to render the frame without scattering.
   */
  virtual bool PrepareScattering(const vtkRenderState* s, const FrameInput& frame) = 0;
  /// GLSL declaring the uniforms and defining float pssScatteredFraction(vec3 omega, float s).
  virtual std::string GetScatteredFractionSource() = 0;
  /// Sets the uniforms of GetScatteredFractionSource() and binds its textures.
  virtual void SetScatteredFractionUniforms(vtkShaderProgram* program, const FrameInput& frame) = 0;
  /// Releases the textures bound by SetScatteredFractionUniforms.
  virtual void FinishComposite() {}
  /**
   * Releases the subclass's own GL resources; raw GL objects are deleted only when
   * @p contextCurrent (else their context is gone, and they with it).
   */
  virtual void ReleaseScatteringResources(vtkWindow* w, bool contextCurrent) = 0;

  /// Stage timing: call BeginStage before and EndStage after each stage.
  void BeginStage(const char* name);
  void EndStage();

  vtkLightDepthMap* GetLightDepthMap();
  /// A warning, once until a different one is raised (not once per frame).
  void WarnOnce(const std::string& message);
  vtkOpenGLRenderWindow* GetContext() { return this->Context; }

  double Extinction = 0.05;
  double Albedo = 1.0;
  double Anisotropy = 0.0;
  double MaxDistance = 0.0;
  double ScatteringScale = 1.0;
  bool ScatteringOnly = false;
  bool Timing = false;

private:
  vtkScatteringPass(const vtkScatteringPass&) = delete;
  void operator=(const vtkScatteringPass&) = delete;

  bool MakeFrameInput(const vtkRenderState* s, int width, int height, FrameInput& frame);
  void Composite(const FrameInput& frame);

  vtkOpenGLRenderWindow* Context = nullptr;
  std::unique_ptr<pss::gl::DelegateTarget> Scene; ///< the delegate's colour and depth
  vtkSmartPointer<vtkLightDepthMap> LightDepthMap;
  vtkOpenGLQuadHelper* CompositeQuad = nullptr;
  std::string CompositeSource; ///< GetScatteredFractionSource() of the composite built
  std::string LastWarning;
  bool LastFrameScattered = false;

  struct Stage
  {
    std::string Name;
    double WallMilliseconds = 0.0;
    double QueryMilliseconds = 0.0;
    unsigned int Query = 0;
    double WallStart = 0.0;
  };
  std::vector<Stage> Stages;
  std::vector<unsigned int> QueryPool;
};

#endif
