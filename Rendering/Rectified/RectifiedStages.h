// What a method over the rectified shadow map keeps for one light between frames
// (vtkRectifiedScatteringPass::RectifiedStages). Internal to the passes; C++ only.
#ifndef pssRectifiedStages_h
#define pssRectifiedStages_h

#include "vtkRectifiedScatteringPass.h"

#include "Frame/LightMethod.h"
#include "Frame/MethodState.h"
#include "GL/GLObjects.h"
#include "Stages/RayMarch.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include "Rectification.h"

#include <memory>
#include <vector>

namespace pss
{
namespace gl
{
class ShadowMaps;
class StageHost;
}
}
class vtkOpenGLRenderWindow;

/**
 * One light's stage 1 (Rectified/RectifiedShadowMap.cxx): the rectification chosen for the frame,
 * each row's reference ray, and the rectified shadow map, rendered through the linear or
 * parallel matrix or resampled from the light's standard map or cube faces; its GL objects
 * and the cache key of stages 1-2.
 */
struct vtkRectifiedScatteringPass::RectifiedStages : vtkScatteringPass::MethodState
{
  /// Stage 1 at @p quality into this light's maps; @p rowRays: each row's reference form, also
  /// uploaded as RowRays. False (after a warning or error) to render without scattering.
  bool RenderMap(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, const FrameInput& frame,
    const MapQuality& quality, std::vector<float>& rowRays);
  /// The rectified shadow map stage 2 reads (R32F, or the depth map rendered rectified).
  vtkTextureObject* Map(pss::gl::ShadowMaps& maps);

  vtkSmartPointer<vtkTextureObject> RectifiedShadowMap; ///< R32F, columns x rows (resampled)
  pss::gl::StorageBuffer RowRays; ///< each row's reference form, for stage 2
  vtkSmartPointer<vtkTextureObject> RowFormsTexture; ///< the same, rows x 1 RGBA32F, for the composite
  pss::gl::ComputeProgram RectifyProgram;
  pss::gl::ComputeProgram RectifyPositionalProgram;
  /// Graded volume shadows: the volumes' transmittance towards the light, which stage 2
  /// integrates along each texel's light ray; their casters are then left out of the map.
  pss::gl::TransmittanceMap Volumes;
  bool VolumeCastersSkipped = false;

  /// How the light is scattered: its technique (the pass's own, the min-max march, the ray
  /// march: RayMarchedBecause, no compute shaders, or the choice after stage 1), and the plan.
  pss::gl::LightMethod Method;
  /// A plan adds to each composite's time the seconds of what else its technique ran this
  /// frame: stage 2 (the subclass's ProcessRows times it), the march's shadow maps.
  double PlanRowsSeconds = 0.0;
  double PlanMarchMapsSeconds = 0.0;
  std::unique_ptr<pss::Rectification> Rectification;
  std::vector<double> RowForms; ///< each row's 4 texel-distance numbers (TexelDistanceForm)
  bool EpipoleDisc = false;
  int ShadowMapSize[2] = { 0, 0 };
  std::vector<double> PrefilterKey;
  int PrefilterCount = 0;
  bool RowFormsBound = false; ///< by the composite, released by FinishRectifiedRay
  /// The composite's pssRectifiedRayBlock while it draws (SetRectifiedRayUniforms to
  /// FinishRectifiedRay).
  std::unique_ptr<pss::gl::ScopedUniformBuffer> RayBlock;

  /// The kind of the last rectification made (the reprojection before the first).
  pss::RectificationKind Kind() const
  {
    return this->Rectification ? this->Rectification->Kind() : pss::RectificationKind::Reprojection;
  }
  bool Is(pss::RectificationKind kind) const { return this->Kind() == kind; }
  /// Stage 1 rendered the rectified map itself (linear, parallel): no resampling stage.
  bool RenderedDirectly() const
  {
    return this->Rectification && this->Rectification->RenderMatrix() != nullptr;
  }
  /// The map's pssRectifiedRayBlock (without the epipole disc) bound to @p program, for as
  /// long as the returned buffer lives: what stages 1b and 2 read of the rectification.
  std::unique_ptr<pss::gl::ScopedUniformBuffer> BindRayBlock(pss::gl::ComputeProgram& program) const;
  void Release(bool contextCurrent) override;
  long long Bytes() const override;

private:
  bool RenderPositionalMap(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps,
    const FrameInput& frame, const MapQuality& quality, std::vector<float>& rowRays);
  bool Rectify(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, const FrameInput& frame);
  bool RectifyPositional(
    pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, const FrameInput& frame);
  void AllocateRectifiedShadowMap(vtkOpenGLRenderWindow* context, int columns, int rows);
  /// Each row's reference-ray texel distances (RowForms), as stage 2's buffer (RowRays).
  std::vector<float> MakeRowForms(const pss::Rectification& rect, int columns, int rows);
};

#endif
