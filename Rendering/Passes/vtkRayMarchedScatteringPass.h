/**
 * @class   vtkRayMarchedScatteringPass
 * @brief   The reference for single scattering: a standard shadow map and a per-pixel march.
 *
 * Same medium parameters and physics as vtkPrefilteredScatteringPass (vtkScatteringPass).
 * Each pixel's view ray is cut into StepCount uniform segments from the eye to its first hit;
 * a segment counts when its midpoint is lit in the light's shadow map, with the exact weight
 * exp(-sigma_t a) - exp(-sigma_t b) of the segment. With enough steps and a fine enough map it
 * converges to the exact integral of docs/physics.md: it is the accuracy reference and
 * the speed baseline. Its cost grows with StepCount per pixel. The shadow map is rendered
 * again only when light, geometry, camera, size or parameters changed.
 *
 * It scatters every light type of the core's model (pss::SceneLight): directional lights, and
 * VTK's positional lights, spot (cone angle 90 or less) and point, with their cone, exponent
 * and attenuation and the medium between the light and each point (docs/physics.md). A
 * positional light's shadows come from the cube faces around it that its light reaches
 * (90-degree perspective depth maps, ShadowMapSize each, default 1024). Towards a positional
 * light the segments are equal in the angle seen from it (equi-angular, Kulla and Fajardo
 * 2012; pss::MarchedInScattering) over the part of the ray inside the cone, so that
 * the falloff's peak where a ray passes near the light is not missed.
 *
 * @sa vtkPrefilteredScatteringPass
 */
#ifndef vtkRayMarchedScatteringPass_h
#define vtkRayMarchedScatteringPass_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkScatteringPass.h"

class PSSRENDERINGSCATTERING_EXPORT vtkRayMarchedScatteringPass : public vtkScatteringPass
{
public:
  static vtkRayMarchedScatteringPass* New();
  vtkTypeMacro(vtkRayMarchedScatteringPass, vtkScatteringPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Segments per view ray. Default 256, range [1, 65536].
  virtual void SetStepCount(int steps);
  vtkGetMacro(StepCount, int);
  ///@}

  ///@{
  /**
   * With Shadows off every point is lit: the unshadowed closed form
   * E albedo f (1 - exp(-sigma_t s)) exactly (the segment weights telescope), the other end of
   * the "shadow signal" the benchmark measures errors against. Default on.
   */
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  ///@}

  ///@{
  /**
   * Size of the light's shadow map in texels (of each face's, for a positional light). 0
   * means 2048 in that direction (1024 for a face). Default (0, 0),
   * range [0, 16384] each; a frame uses at most the largest texture the OpenGL makes (with a
   * warning).
   */
  void SetShadowMapSize(int width, int height);
  void SetShadowMapSize(const int size[2]) { this->SetShadowMapSize(size[0], size[1]); }
  vtkGetVector2Macro(ShadowMapSize, int);
  ///@}

protected:
  vtkRayMarchedScatteringPass() = default;
  ~vtkRayMarchedScatteringPass() override = default;

  bool PrepareScattering(const vtkRenderState* s, const FrameInput& frame) override;
  std::string GetScatteredFractionSource() override;
  void SetScatteredFractionUniforms(vtkShaderProgram* program, const FrameInput& frame) override;
  void FinishComposite() override;
  bool SupportsPositionalLights() const override { return true; }
  bool SupportsGradedVolumeShadows() const override { return true; }

  int StepCount = 256;
  bool Shadows = true;
  int ShadowMapSize[2] = { 0, 0 };

private:
  vtkRayMarchedScatteringPass(const vtkRayMarchedScatteringPass&) = delete;
  void operator=(const vtkRayMarchedScatteringPass&) = delete;
};

#endif
