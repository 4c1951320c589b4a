/**
 * @class   vtkPrefilterSettings
 * @brief   The tuning knobs of the methods over a rectified shadow map, for their Custom
 *          quality: the map, the Fourier basis and the reconstruction.
 *
 * The passes' SetSettings copies them in (vtkPrefilteredScatteringPass reads all of them,
 * vtkMinMaxScatteringPass the rectified map's). Each setter checks its value as the passes
 * do (pss::CheckSettings): a value no pass runs is refused with an error, a number outside
 * its range clamped with a warning. docs/usage.md has what each one trades.
 *
 * @sa vtkPrefilteredScatteringPass::SetQuality
 */
#ifndef vtkPrefilterSettings_h
#define vtkPrefilterSettings_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr

#ifndef __VTK_WRAP__
namespace pss
{
struct PrefilterSettings;
}
#endif

class PSSRENDERINGSCATTERING_EXPORT vtkPrefilterSettings : public vtkObject
{
public:
  static vtkPrefilterSettings* New();
  vtkTypeMacro(vtkPrefilterSettings, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Rectified shadow map size: columns along the view rays, rows (epipolar slices); 0
  /// derives it from the screen. Default (0, 0), range [0, 8192] each.
  void SetShadowMapSize(int columns, int rows);
  int* GetShadowMapSize() VTK_SIZEHINT(2);
  ///@}

  enum RectificationModes
  {
    RECTIFICATION_AUTO = 0,
    RECTIFICATION_LINEAR = 1,
    RECTIFICATION_REPROJECTION = 2
  };
  ///@{
  /// Auto renders the map through the linear rectification's matrix while the view rays stay
  /// clear of the light's axis and resamples a standard map (reprojection) otherwise; Linear
  /// and Reprojection force one. Default Auto.
  void SetRectification(int mode);
  int GetRectification();
  void SetRectificationToAuto() { this->SetRectification(RECTIFICATION_AUTO); }
  void SetRectificationToLinear() { this->SetRectification(RECTIFICATION_LINEAR); }
  void SetRectificationToReprojection() { this->SetRectification(RECTIFICATION_REPROJECTION); }
  ///@}

  ///@{
  /// Radius in degrees of the disc around the epipole where the composite ray-marches the
  /// standard shadow map instead, and its steps per ray. 0: off. Default 4 (range [0, 20])
  /// and 64 steps (range [8, 1024]).
  void SetEpipoleDiscRadius(double degrees);
  double GetEpipoleDiscRadius();
  void SetEpipoleDiscSteps(int steps);
  int GetEpipoleDiscSteps();
  ///@}

  ///@{
  /// M, the Fourier frequencies: 8, 16, 32 or 64. More is sharper shadows at more memory and
  /// prefilter time. Default 16.
  void SetNumberOfCoefficients(int m);
  int GetNumberOfCoefficients();
  ///@}

  ///@{
  /// Bits per stored filtered-basis value: 8 or 16 (signed normalised) or 32 (float).
  /// Default 16.
  void SetStoragePrecision(int bits);
  int GetStoragePrecision();
  ///@}

  ///@{
  /// Independent regions per row, each restarting the prefix sum: one more lookup per
  /// region. Default 1, range [1, 3].
  void SetNumberOfRegions(int regions);
  int GetNumberOfRegions();
  ///@}

  ///@{
  /// Ringing suppression, 1.04 (V - 0.5) + 0.52 before the clamp: hides the ripple at small
  /// M, biases the result. Default off.
  void SetRingingSuppression(bool on);
  bool GetRingingSuppression();
  vtkBooleanMacro(RingingSuppression, bool);
  ///@}

  ///@{
  /// The depth offset towards the light, in 1/M of the rectified depth range, so that a
  /// ray's own surface does not shadow it. Default 0.375, range [0, 2].
  void SetDepthOffset(double offset);
  double GetDepthOffset();
  ///@}

  ///@{
  /// Lanczos' sigma factors on the ray coefficients: the series' overshoot falls from 9% to
  /// 1.2% for an edge about twice as soft. Default on.
  void SetLanczosSigma(bool on);
  bool GetLanczosSigma();
  vtkBooleanMacro(LanczosSigma, bool);
  ///@}

  ///@{
  /// The most pieces a view ray is evaluated in where its transmittance differs from its
  /// row's reference ray's; one lookup each. Default 8, range [1, 16].
  void SetMaximumPieces(int pieces);
  int GetMaximumPieces();
  ///@}

  /// Resets every knob to its default.
  void Reset();

#ifndef __VTK_WRAP__
  ///@{
  /// The knobs as the core's struct; Set checks them as the setters do.
  const pss::PrefilterSettings& Get() const { return *this->Settings; }
  void Set(const pss::PrefilterSettings& settings);
  ///@}
  ///@{
  /// Prints the rectified map's part of @p settings, and the Fourier basis's and the
  /// reconstruction's, as PrintSelf does (the passes print the parts they read).
  static void PrintMap(ostream& os, vtkIndent indent, const pss::PrefilterSettings& settings);
  static void PrintBasis(ostream& os, vtkIndent indent, const pss::PrefilterSettings& settings);
  ///@}
  /// pss::CheckSettings, its problems reported as @p reporter's errors and warnings.
  static pss::PrefilterSettings Checked(vtkObject* reporter,
    const pss::PrefilterSettings& requested, const pss::PrefilterSettings& current);
#endif

protected:
  vtkPrefilterSettings();
  ~vtkPrefilterSettings() override;

private:
  vtkPrefilterSettings(const vtkPrefilterSettings&) = delete;
  void operator=(const vtkPrefilterSettings&) = delete;

  std::unique_ptr<pss::PrefilterSettings> Settings;
};

#endif
