/**
 * @class   vtkScatteringMedium
 * @brief   The participating medium a scattering pass renders: how dense it is, how much of
 *          what it removes it scatters, and in which directions.
 *
 * A homogeneous medium of extinction sigma_t, stated per world unit (EXTINCTION_ABSOLUTE) or
 * as the optical depth across the visible scene (EXTINCTION_RELATIVE, the default, which
 * follows the scene's size and the view). It scatters albedo * sigma_t with the
 * Henyey-Greenstein phase function of Anisotropy g (docs/physics.md). The scene's volumes
 * (vtkVolume) shadow the light in it, graded by their opacity or at a threshold. Every pass has one
 * (vtkScatteringPass::GetMedium); passes given the same one render the same medium, as the
 * ParaView view's methods do. A value outside its range is clamped with one warning; a NaN
 * is refused with an error.
 *
 * @sa vtkScatteringPass
 */
#ifndef vtkScatteringMedium_h
#define vtkScatteringMedium_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkObject.h"

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringMedium : public vtkObject
{
public:
  static vtkScatteringMedium* New();
  vtkTypeMacro(vtkScatteringMedium, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ExtinctionModes
  {
    EXTINCTION_RELATIVE = 0, ///< OpticalDepth across the visible scene (the default)
    EXTINCTION_ABSOLUTE = 1  ///< Extinction per world unit, fixed in the scene
  };
  ///@{
  /// How the medium is stated: by OpticalDepth (it follows the scene and the view) or by
  /// Extinction. Default EXTINCTION_RELATIVE.
  void SetExtinctionMode(int mode);
  vtkGetMacro(ExtinctionMode, int);
  void SetExtinctionModeToRelative() { this->SetExtinctionMode(EXTINCTION_RELATIVE); }
  void SetExtinctionModeToAbsolute() { this->SetExtinctionMode(EXTINCTION_ABSOLUTE); }
  ///@}

  ///@{
  /// Relative mode: the optical depth from the eye to the farthest corner of the visible
  /// props' bounds (that surface keeps e^-OpticalDepth of its light). Default 1, range
  /// [0, 1e4]; 0 is vacuum.
  void SetOpticalDepth(double depth);
  vtkGetMacro(OpticalDepth, double);
  ///@}

  ///@{
  /// Absolute mode: sigma_t per world unit. Default 0.05, range [0, 1e6]; 0 is vacuum.
  void SetExtinction(double sigmaT);
  vtkGetMacro(Extinction, double);
  ///@}

  ///@{
  /// Single-scattering albedo sigma_s / sigma_t. Default 1 (no absorption), range [0, 1].
  void SetAlbedo(double albedo);
  vtkGetMacro(Albedo, double);
  ///@}

  ///@{
  /// Henyey-Greenstein anisotropy g: 0 isotropic, g > 0 brightest looking into the light.
  /// Default 0, range [-0.99, 0.99].
  void SetAnisotropy(double g);
  vtkGetMacro(Anisotropy, double);
  ///@}

  enum VolumeShadowModes
  {
    VOLUME_SHADOWS_THRESHOLD = 0, ///< a binary shadow where opacity crosses the threshold
    VOLUME_SHADOWS_GRADED = 1,    ///< the light attenuated by the volumes' transmittance
    VOLUME_SHADOWS_OFF = 2        ///< volumes cast no shadow into the medium
  };
  ///@{
  /**
   * How volumes (vtkVolume over image data) shadow the medium. GRADED (the default):
   * exp(-integral of the extinction their scalar opacity per unit distance gives;
   * docs/physics.md), a faint shaft behind a thin volume. THRESHOLD: the light is blocked
   * where their scalar opacity reaches VolumeShadowThreshold of their transfer function's
   * largest. The ray-marched and prefiltered passes grade them in serial views; the min-max
   * pass and parallel views cast THRESHOLD's shadow, with one warning.
   */
  void SetVolumeShadowMode(int mode);
  vtkGetMacro(VolumeShadowMode, int);
  void SetVolumeShadowModeToThreshold() { this->SetVolumeShadowMode(VOLUME_SHADOWS_THRESHOLD); }
  void SetVolumeShadowModeToGraded() { this->SetVolumeShadowMode(VOLUME_SHADOWS_GRADED); }
  void SetVolumeShadowModeToOff() { this->SetVolumeShadowMode(VOLUME_SHADOWS_OFF); }
  ///@}

  ///@{
  /// THRESHOLD's opacity, a fraction of the transfer function's largest, which is also what
  /// GRADED falls back to. Default 0.5, range [0.001, 1].
  void SetVolumeShadowThreshold(double threshold);
  vtkGetMacro(VolumeShadowThreshold, double);
  ///@}

protected:
  vtkScatteringMedium() = default;
  ~vtkScatteringMedium() override = default;

  int ExtinctionMode = EXTINCTION_RELATIVE;
  double OpticalDepth = 1.0;
  double Extinction = 0.05;
  double Albedo = 1.0;
  double Anisotropy = 0.0;
  int VolumeShadowMode = VOLUME_SHADOWS_GRADED;
  double VolumeShadowThreshold = 0.5;

private:
  vtkScatteringMedium(const vtkScatteringMedium&) = delete;
  void operator=(const vtkScatteringMedium&) = delete;
};

#endif
