/**
 * @class   vtkPrefilterSettings
 * @brief   The tuning knobs of the prefiltered method, for its Custom quality: the rectified
 *          map's (vtkRectifiedMapSettings), the Fourier basis's and the reconstruction's.
 *
 * vtkPrefilteredScatteringPass::SetSettings copies them in. Each setter checks its value as
 * the pass does (pss::CheckSettings): a value no pass runs is refused with an error, a number
 * outside its range clamped with a warning. docs/usage.md has what each one trades.
 *
 * @sa vtkPrefilteredScatteringPass::SetQuality
 */
#ifndef vtkPrefilterSettings_h
#define vtkPrefilterSettings_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkRectifiedMapSettings.h"

#include <memory> // for std::unique_ptr

#ifndef __VTK_WRAP__
namespace pss
{
struct FilteredBasisSettings;
struct PrefilterSettings;
}
#endif

class PSSRENDERINGSCATTERING_EXPORT vtkPrefilterSettings : public vtkRectifiedMapSettings
{
public:
  static vtkPrefilterSettings* New();
  vtkTypeMacro(vtkPrefilterSettings, vtkRectifiedMapSettings);
  void PrintSelf(ostream& os, vtkIndent indent) override;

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
  void Reset() override;

#ifndef __VTK_WRAP__
  ///@{
  /// The knobs as the core's struct; Set checks them as the setters do.
  pss::PrefilterSettings Get() const;
  void Set(const pss::PrefilterSettings& settings);
  ///@}
  /// Prints the filtered basis's part of @p settings as PrintSelf does.
  static void PrintBasis(ostream& os, vtkIndent indent, const pss::FilteredBasisSettings& settings);
#endif

protected:
  vtkPrefilterSettings();
  ~vtkPrefilterSettings() override;

private:
  vtkPrefilterSettings(const vtkPrefilterSettings&) = delete;
  void operator=(const vtkPrefilterSettings&) = delete;

  std::unique_ptr<pss::FilteredBasisSettings> Basis;
  void SetBasis(const pss::FilteredBasisSettings& basis);
};

#endif
