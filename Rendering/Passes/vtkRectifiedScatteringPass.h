/**
 * @class   vtkRectifiedScatteringPass
 * @brief   Base of the methods over a rectified shadow map: its stage 1 and the composite's ray
 *          in the map, shared by the prefiltered and the min-max methods.
 *
 * Stage 1 (Sec. 3.2, 6): the *rectified shadow map*, whose rows are epipolar slices and whose
 * columns run along the view rays from the eye outwards. With the linear rectification
 * (Sec. 6.1) or a parallel camera the shadow map is rendered directly through its matrix; with
 * the reprojection a standard shadow map is resampled by a compute pass; a spot or point light
 * (Sec. 6.2) is rectified around its position from its cube-face shadow maps. A subclass
 * processes the map's rows (stage 2) and reads them in the composite. Stages 1 and 2 are
 * skipped when light, geometry, camera and parameters are unchanged. A light the method cannot
 * scatter (no compute shaders, a positional light in a parallel view, or what the subclass
 * refuses) is ray-marched as vtkRayMarchedScatteringPass does at its defaults, with one warning.
 *
 * @sa vtkPrefilteredScatteringPass vtkMinMaxScatteringPass
 */
#ifndef vtkRectifiedScatteringPass_h
#define vtkRectifiedScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkScatteringPass.h"

#ifndef __VTK_WRAP__
#include "PrefilterSettings.h" // for GetMapSettings (the wrappers need not parse the core)
#endif

#include <memory> // for std::unique_ptr
#include <vector> // for the row forms

#ifndef __VTK_WRAP__
namespace pss
{
class Rectification;
struct LightTransmittanceMap;
struct RectifiedShadowMap;
namespace gl
{
struct LightMethod;
}
}
#endif

class PSSRENDERINGSCATTERING_EXPORT vtkRectifiedScatteringPass : public vtkScatteringPass
{
public:
  vtkTypeMacro(vtkRectifiedScatteringPass, vtkScatteringPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkRectifiedScatteringPass();
  ~vtkRectifiedScatteringPass() override;

  /// Each light's stage 1 (Rectified/RectifiedStages.h); a subclass's state derives from it.
  struct RectifiedStages;
  std::unique_ptr<MethodState> NewMethodState() const override;
  /// The first light's rectification, method and map (vtkScatteringFrameReport).
  void ReportFrame(vtkScatteringFrameReport* report) override;
  RectifiedStages& MapState();
  const RectifiedStages* FirstMapState() const;

  /// The rectified map's knobs, which the method's settings hold (the only ones of min-max).
  virtual const pss::RectifiedMapSettings& GetMapSettings() const = 0;

  /// What stage 1 is rendered at: M (the columns double from M 32 on), the map's size
  /// (0: from the screen) and the rectification mode.
  struct MapQuality
  {
    int Coefficients;
    int Columns;
    int Rows;
    int Rectification; ///< a pss::RectificationMode
  };
  /// The quality of this frame's stage 1 (by default the map's settings, at M 16).
  virtual MapQuality GetMapQuality();
  /// After stage 1, before stage 2: may change @p quality and render the map again (the
  /// prefiltered method's adaptive mode); false to render without scattering.
  virtual bool RefineMapQuality(const FrameInput&, MapQuality&, std::vector<float>&) { return true; }
  /// Stage 2 on the map, and its stage's name (asked first).
  virtual bool ProcessRows(const FrameInput& frame) = 0;
  virtual const char* RowStageName() = 0;
  /// Why the method ray-marches this light instead (empty: it does not).
  virtual std::string RayMarchedBecause(const FrameInput& frame) const;
  /// After stage 1 (the map's quality known): how the method scatters this light (its own
  /// technique by default), or the plan that times its own against an alternative.
  virtual pss::gl::LightMethod ChooseMethod(const FrameInput& frame);
  ///@{
  /// The composite's part that reads the processed rows (the ray march's where the light is
  /// ray-marched): defines, source, uniforms, release.
  virtual std::string GetRowCompositeDefines() = 0;
  virtual std::string GetRowCompositeSource() = 0;
  virtual void SetRowCompositeUniforms(vtkShaderProgram* program, const FrameInput& frame) = 0;
  virtual void FinishRowComposite() {}
  ///@}

  /// Stage 1 at @p quality: the rectification, its row forms (@p rowRays) and the map.
  bool RenderRectifiedMap(const FrameInput& frame, const MapQuality& quality, std::vector<float>& rowRays);
  /// The rectified shadow map stage 2 reads (R32F, or the depth map rendered rectified).
  vtkTextureObject* GetRectifiedShadowMap();
  /// The composite's ray in the map (pssRectifiedRay.glsl, which the methods' composites
  /// include): its defines (the epipole disc where the frame needs it), its uniforms;
  /// FinishRectifiedRay releases its textures.
  std::string GetRectifiedRayDefines();
  /// The composites' define of the rectification kind, which their common part reads.
  std::string GetRectificationKindDefine();
  void SetRectifiedRayUniforms(vtkShaderProgram* program, const FrameInput& frame);
  void FinishRectifiedRay();

private:
  vtkRectifiedScatteringPass(const vtkRectifiedScatteringPass&) = delete;
  void operator=(const vtkRectifiedScatteringPass&) = delete;
  friend class vtkScatteringReadBack;
  const pss::Rectification* GetLastRectification() const;
  const pss::LightTransmittanceMap* GetVolumeTransmittance() const;
  const std::vector<double>& GetRowTexelDistanceForms() const;
  bool ReadRectifiedShadowMap(pss::RectifiedShadowMap& out);

  bool PrepareScattering(const vtkRenderState* s, const FrameInput& frame) final;
  std::string GetCompositeDefines() final;
  std::string GetScatteredFractionSource() final;
  void SetScatteredFractionUniforms(vtkShaderProgram* program, const FrameInput& frame) final;
  void FinishComposite() final;
  bool SupportsPositionalLights() const final { return true; }

  /// The row forms' texture, then stage 2.
  bool FinishRows(const FrameInput& frame, const std::vector<float>& rowRays);
};

#endif
