/**
 * @class   vtkMinMaxScatteringPass
 * @brief   The paper's peer: 1D min-max mipmap ray marching (Chen, Baran, Durand, Jarosz,
 *          "Real-time volumetric shadows using 1D min-max mipmaps", I3D 2011) over the
 *          prefiltered method's rectified shadow map.
 *
 * Each frame, after its delegate rendered the scene:
 *  1. the rectified shadow map (vtkRectifiedScatteringPass, the stage the prefiltered method
 *     also uses, at its settings' size and rectification; in a row a view ray keeps one depth);
 *  2. a compute pass builds, per rectified row (epipolar slice), a binary tree of the minimum
 *     and maximum blocker depth (pss::BuildMinMaxHierarchy, MinMaxHierarchy.h);
 *  3. the composite marches each view ray through its row's tree: an interval whose minimum
 *     lies above the ray's depth is lit and adds its exact weight at once, one whose maximum
 *     lies at or below it is in shadow, a mixed one is descended (pss::MarchRayMinMax).
 * The result equals the brute-force march over the same map (the oracle's MarchRay), which
 * converges to ray marching as the map grows; its cost per pixel grows with the shadow edges
 * the ray crosses (OutputMode OUTPUT_HIERARCHY_STEPS shows them), the prefiltered method's stays constant.
 *
 * Same medium, lights and physics as the other passes (vtkScatteringPass), and the epipole
 * disc (EpipoleDiscRadius); the map size is its quality parameter. Spot and point
 * lights, and lights with a light texture, are ray-marched (vtkRayMarchedScatteringPass, with
 * a warning): Chen et al.'s march sums the transmittance weights of whole intervals, which
 * a light's falloff or pattern along the ray would break.
 *
 * @sa vtkPrefilteredScatteringPass vtkRayMarchedScatteringPass
 */
#ifndef vtkMinMaxScatteringPass_h
#define vtkMinMaxScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkRectifiedScatteringPass.h"

#include <memory> // for std::unique_ptr

class vtkRectifiedMapSettings;

#ifndef __VTK_WRAP__
namespace pss
{
struct MinMaxHierarchy;
}
#endif

class PSSRENDERINGSCATTERING_EXPORT vtkMinMaxScatteringPass : public vtkRectifiedScatteringPass
{
public:
  static vtkMinMaxScatteringPass* New();
  vtkTypeMacro(vtkMinMaxScatteringPass, vtkRectifiedScatteringPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The tuning knobs of the rectified map (vtkRectifiedMapSettings, or the map's part of a
   * vtkPrefilterSettings), copied in and out, each value checked as the settings' setters
   * check it. The map's size is the method's quality.
   */
  void SetSettings(vtkRectifiedMapSettings* settings);
  void GetSettings(vtkRectifiedMapSettings* settings);
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /// The same as the core's struct.
  void SetSettings(const pss::RectifiedMapSettings& settings);
  const pss::RectifiedMapSettings& GetSettings() const { return this->Settings; }
  ///@}
#endif

protected:
  vtkMinMaxScatteringPass();
  ~vtkMinMaxScatteringPass() override;

  const pss::RectifiedMapSettings& GetMapSettings() const override { return this->Settings; }
  bool ProcessRows(const FrameInput& frame) override;
  const char* RowStageName() override { return "min-max mipmap"; }
  std::string RayMarchedBecause(const FrameInput& frame) const override;
  bool SupportsHierarchySteps() const override { return true; }
  std::string GetRowCompositeDefines() override;
  std::string GetRowCompositeSource() override;
  void SetRowCompositeUniforms(vtkShaderProgram* program, const FrameInput& frame) override;
  void FinishRowComposite() override;
  std::unique_ptr<MethodState> NewMethodState() const override;

  /// The rectified map's knobs, their defaults written once (PrefilterSettings.h).
  pss::RectifiedMapSettings Settings;

private:
  vtkMinMaxScatteringPass(const vtkMinMaxScatteringPass&) = delete;
  void operator=(const vtkMinMaxScatteringPass&) = delete;
  friend class vtkScatteringReadBack;
  bool ReadMinMaxHierarchy(pss::MinMaxHierarchy& out);

  struct MinMaxStages;
  MinMaxStages& Tree();
};

#endif
