/**
 * @class   vtkRectifiedMapSettings
 * @brief   The tuning knobs of the rectified shadow map, for the Custom quality of the methods
 *          over it: its size, its rectification and the composite's epipole disc.
 *
 * vtkMinMaxScatteringPass reads these; vtkPrefilteredScatteringPass reads them and the
 * filtered basis's (vtkPrefilterSettings, which derives from this class, so that either
 * object can be given to the min-max pass). Each setter checks its value as the passes do
 * (pss::CheckSettings): a NaN is refused with an error, a number outside its range clamped
 * with a warning. docs/usage.md has what each one trades.
 *
 * @sa vtkPrefilterSettings vtkMinMaxScatteringPass::SetSettings
 */
#ifndef vtkRectifiedMapSettings_h
#define vtkRectifiedMapSettings_h

#include "pssRenderingScatteringModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr

#ifndef __VTK_WRAP__
namespace pss
{
struct RectifiedMapSettings;
}
#endif

class PSSRENDERINGSCATTERING_EXPORT vtkRectifiedMapSettings : public vtkObject
{
public:
  static vtkRectifiedMapSettings* New();
  vtkTypeMacro(vtkRectifiedMapSettings, vtkObject);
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

  /// Resets every knob to its default.
  virtual void Reset();

#ifndef __VTK_WRAP__
  ///@{
  /// The knobs as the core's struct; Set checks them as the setters do.
  const pss::RectifiedMapSettings& Get() const { return *this->Map; }
  void Set(const pss::RectifiedMapSettings& settings);
  ///@}
  /// Prints @p settings as PrintSelf does.
  static void PrintMap(ostream& os, vtkIndent indent, const pss::RectifiedMapSettings& settings);
  /**
   * @p requested, checked as the setters check it (pss::CheckSettings), into @p settings: its
   * problems as @p reporter's errors (refused) and warnings (clamped); true if @p settings
   * changed. For the core's RectifiedMapSettings, FilteredBasisSettings and PrefilterSettings.
   */
  template <typename Settings>
  static bool CheckInto(vtkObject* reporter, const Settings& requested, Settings& settings);
#endif

protected:
  vtkRectifiedMapSettings();
  ~vtkRectifiedMapSettings() override;

private:
  vtkRectifiedMapSettings(const vtkRectifiedMapSettings&) = delete;
  void operator=(const vtkRectifiedMapSettings&) = delete;

  std::unique_ptr<pss::RectifiedMapSettings> Map;
};

#endif
