/**
 * @class   vtkScatteringMedium
 * @brief   The participating medium a scattering pass renders: how dense it is, how much of
 *          what it removes it scatters, and in which directions.
 *
 * A medium of extinction sigma_t, stated per world unit (EXTINCTION_ABSOLUTE) or as the
 * optical depth across the visible scene (EXTINCTION_RELATIVE, the default, which follows the
 * scene's size and the view), the same everywhere, falling with height (DensityMode
 * HEIGHT_FOG) or following a scalar field (DensityMode VOLUME, a vtkImageData). It scatters albedo * sigma_t with the Henyey-Greenstein phase function of
 * Anisotropy g (docs/physics.md). The scene's volumes (vtkVolume) shadow the light in it,
 * graded by their opacity or at a threshold. Every pass has one (vtkScatteringPass::
 * GetMedium); passes given the same one render the same medium, as the ParaView view's methods
 * do. A value outside its range is clamped with one warning; a NaN is refused with an error.
 *
 * @sa vtkScatteringPass
 */
#ifndef vtkScatteringMedium_h
#define vtkScatteringMedium_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkObject.h"

class vtkImageData;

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

  enum DensityModes
  {
    DENSITY_HOMOGENEOUS = 0, ///< sigma_t the same everywhere (the default)
    DENSITY_HEIGHT_FOG = 1,  ///< sigma_t falling exponentially with height
    DENSITY_VOLUME = 2       ///< sigma_t following DensityVolume's scalars
  };
  ///@{
  /**
   * How dense the medium is where. HOMOGENEOUS (the default): sigma_t everywhere, a directional
   * light reaching every point unattenuated by it. HEIGHT_FOG, the atmosphere's form:
   * sigma_t(x) = sigma_0 exp(-(dot(x, HeightFogUp) - HeightFogBase) / ScaleHeight), sigma_0
   * the Extinction (absolute mode) or the relative mode's sigma_t; the light is attenuated by
   * the fog on its way to each point, the view by the fog up to it (both in closed form;
   * docs/physics.md, "Height fog"). The ray-marched and prefiltered passes render it; the
   * min-max pass, and the prefiltered pass for a positional light, a parallel camera or more
   * than one region, ray-march it with one warning. VOLUME: sigma_t(x) = sigma_0 DensityScale
   * rho(x), rho DensityVolume's scalars, trilinear inside its points' bounds and
   * OutsideDensity beyond them; the light is attenuated by the grid on its way to each point,
   * the view by the whole medium (docs/physics.md, "Density volume"). The ray-marched and
   * prefiltered passes render it as they render a height fog; the others ray-march it with
   * one warning.
   */
  void SetDensityMode(int mode);
  vtkGetMacro(DensityMode, int);
  void SetDensityModeToHomogeneous() { this->SetDensityMode(DENSITY_HOMOGENEOUS); }
  void SetDensityModeToHeightFog() { this->SetDensityMode(DENSITY_HEIGHT_FOG); }
  void SetDensityModeToVolume() { this->SetDensityMode(DENSITY_VOLUME); }
  ///@}

  ///@{
  /**
   * Density volume: the image whose point scalars are the density, placed by its origin,
   * spacing and direction in world coordinates. Default none: the first visible vtkVolume
   * over image data is the density (its mapper's point scalars, placed by its matrix; it
   * also shadows the light by its own opacity unless that is 0 or VolumeShadowMode is OFF),
   * as ParaView's view takes a dataset shown as Volume. Without either, or with an image it
   * cannot read, the medium is OutsideDensity everywhere, with one warning.
   */
  virtual void SetDensityVolume(vtkImageData* image);
  vtkGetObjectMacro(DensityVolume, vtkImageData);
  ///@}

  ///@{
  /// Density volume: the point array that holds the density (its first component); none or
  /// empty: the active point scalars. Default none.
  vtkSetStringMacro(DensityArray);
  vtkGetStringMacro(DensityArray);
  ///@}

  ///@{
  /// Density volume: sigma_t per unit density, in units of sigma_0 (density 1 is the
  /// Extinction, or the relative mode's sigma_t). Default 1, range [0, 1e30].
  void SetDensityScale(double scale);
  vtkGetMacro(DensityScale, double);
  ///@}

  ///@{
  /// Density volume: the density beyond the image's bounds (times DensityScale, as inside).
  /// Default 0 (vacuum), range [0, 1e30].
  void SetOutsideDensity(double density);
  vtkGetMacro(OutsideDensity, double);
  ///@}

  /// Includes the density volume's.
  vtkMTimeType GetMTime() override;

  ///@{
  /// Height fog: the height over which sigma_t falls by a factor e, in world units; 0: a
  /// quarter of the visible props' extent along HeightFogUp. Default 0, range [0, 1e30].
  void SetScaleHeight(double height);
  vtkGetMacro(ScaleHeight, double);
  ///@}

  ///@{
  /// Height fog: the height along HeightFogUp where sigma_t is sigma_0, in world units.
  /// Default 0, range [-1e30, 1e30].
  void SetHeightFogBase(double height);
  vtkGetMacro(HeightFogBase, double);
  ///@}

  ///@{
  /// Height fog: the direction of increasing height, normalised; a zero or non-finite vector
  /// is refused with an error. Default (0, 1, 0).
  void SetHeightFogUp(double x, double y, double z);
  void SetHeightFogUp(const double up[3]) { this->SetHeightFogUp(up[0], up[1], up[2]); }
  vtkGetVector3Macro(HeightFogUp, double);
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
  ~vtkScatteringMedium() override;

  int ExtinctionMode = EXTINCTION_RELATIVE;
  double OpticalDepth = 1.0;
  double Extinction = 0.05;
  double Albedo = 1.0;
  double Anisotropy = 0.0;
  int DensityMode = DENSITY_HOMOGENEOUS;
  double ScaleHeight = 0.0;
  double HeightFogBase = 0.0;
  double HeightFogUp[3] = { 0.0, 1.0, 0.0 };
  vtkImageData* DensityVolume = nullptr;
  char* DensityArray = nullptr;
  double DensityScale = 1.0;
  double OutsideDensity = 0.0;
  int VolumeShadowMode = VOLUME_SHADOWS_GRADED;
  double VolumeShadowThreshold = 0.5;

private:
  vtkScatteringMedium(const vtkScatteringMedium&) = delete;
  void operator=(const vtkScatteringMedium&) = delete;
};

#endif
