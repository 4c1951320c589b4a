/**
 * @class   vtkPVLightScatteringView
 * @brief   ParaView's render view with god rays: "Render View (Light Scattering)".
 *
 * A vtkPVRenderView whose image processing pass is a scattering pass (docs/environment.md):
 * vtkPrefilteredScatteringPass, or the ray-marched reference. Every parameter is forwarded to
 * both passes, which hold the values and their ranges (one parameter, one place); the
 * server-manager XML (LightScatteringView.xml) exposes them as properties with the passes'
 * defaults. The view owns a directional scene light, the sun, that lights the surfaces and
 * scatters; ParaView's light kit and headlight are camera lights and do not scatter.
 */
#ifndef vtkPVLightScatteringView_h
#define vtkPVLightScatteringView_h

#include "pssLightScatteringViewModule.h" // for export macro
#include "vtkNew.h"                       // for members
#include "vtkSmartPointer.h"               // for members
#include "vtkWeakPointer.h"                // for members
#include "vtkPVRenderView.h"

class vtkImageData;
class vtkLight;
class vtkLightKit;
class vtkMinMaxScatteringPass;
class vtkPrefilterSettings;
class vtkPrefilteredScatteringPass;
class vtkRayMarchedScatteringPass;
class vtkScatteringColorRangePass;
class vtkScatteringMedium;
class vtkScatteringPass;

class PSSLIGHTSCATTERINGVIEW_EXPORT vtkPVLightScatteringView : public vtkPVRenderView
{
public:
  static vtkPVLightScatteringView* New();
  vtkTypeMacro(vtkPVLightScatteringView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// 0: prefiltered (default), 1: ray-marched reference.
  void SetScatteringMethod(int method);
  /// The pass in use.
  vtkScatteringPass* GetScatteringPass();

  ///@{
  /// The medium (vtkScatteringMedium, one for every method) and the passes' parameters.
  void SetExtinctionMode(int value);
  void SetOpticalDepth(double value);
  void SetExtinction(double value);
  void SetDensityMode(int value);
  void SetScaleHeight(double value);
  void SetHeightFogBase(double value);
  void SetHeightFogUp(double x, double y, double z);
  void SetDensityScale(double value);
  void SetOutsideDensity(double value);
  void SetAlbedo(double value);
  void SetAnisotropy(double value);
  void SetMaxDistance(double value);
  void SetScatteringScale(double value);
  void SetScatteringOnly(int value);
  void SetImageSampleDistance(int value);
  ///@}

  ///@{
  /**
   * The tuning knobs (vtkPrefilterSettings): the Custom quality of the prefiltered method,
   * and the rectified map of the min-max method; under the adaptive quality the epipole disc
   * and the reconstruction (regions, ringing suppression, Lanczos, depth offset, pieces)
   * apply too, under a preset the epipole disc. The map size is also the ray march's.
   */
  void SetNumberOfCoefficients(int value);
  void SetShadowMapSize(int columns, int rows);
  void SetStoragePrecision(int value);
  void SetNumberOfRegions(int value);
  void SetRingingSuppression(int value);
  void SetLanczosSigma(int value);
  void SetDepthOffset(double value);
  void SetMaximumPieces(int value);
  void SetEpipoleDiscRadius(double degrees);
  void SetEpipoleDiscSteps(int steps);
  void SetRectification(int value);
  void SetStepCount(int value);
  /**
   * The prefiltered method's quality, vtkPrefilteredScatteringPass's values: 3 (the default)
   * adaptive, 0, 1, 2 Fast, Balanced, Accurate, 4 Custom (the knobs above; -1, Custom in
   * states saved before the values were the pass's, is read as Custom too).
   */
  void SetPreset(int preset);
  /// The adaptive preset's timed choice of the ray march for a spot or point light, and of
  /// the min-max march for a sun at Accurate (vtkPrefilteredScatteringPass::TimedMethodChoice,
  /// default on).
  void SetTimedMethodChoice(int enabled);
  /// What the last frame of the prefiltered method ran: M and the rectified map's columns and
  /// rows, after a preset or the adaptive mode's choice (information-only properties).
  int GetCoefficientsInUse();
  int* GetShadowMapSizeInUse() VTK_SIZEHINT(2);
  /// 1 if the prefiltered method's last frame ray-marched its first light (the timed choice,
  /// or a light it cannot scatter), else 0.
  int GetRayMarchedInUse();
  /// 1 if it composited its first light with the min-max march (the timed choice), else 0.
  int GetMinMaxInUse();
  ///@}

  ///@{
  /**
   * The sun: a directional scene light, travelling along SunDirection, intensity 0.6 by
   * default. While it is on it takes the place of the light kit's key light, so that with the
   * kit's other lights it shades a white surface to at most 1 at the defaults.
   */
  void SetSunEnabled(int enabled);
  void SetSunDirection(double x, double y, double z);
  void SetSunIntensity(double intensity);
  void SetSunColor(double r, double g, double b);
  ///@}

  ///@{
  /**
   * A pattern projected by the first scattering light (the Sun when it is on, else the first
   * Light Inspector light; a spot or the Sun, not a point light): an image file that
   * OpenImageIO reads, on the machine that renders (the light's vtkScatteringPass::
   * LIGHT_TEXTURE, unless it has a pattern of its own). An empty
   * name removes it; a file that cannot be read is an error and removes it.
   */
  void SetLightTextureFileName(const char* fileName);
  /// The width of the Sun's pattern in world units; 0: the scene's bounds' diagonal.
  void SetLightTextureWidth(double width);
  ///@}

  /// Volumes' shadows into the medium: threshold (0), graded (1, the default) or off (2),
  /// and the threshold's opacity (vtkScatteringMedium::VolumeShadowMode, default 0.5).
  void SetVolumeShadowMode(int mode);
  void SetVolumeShadowThreshold(double threshold);

  /**
   * Releases the four passes' GL objects while the GL context is usable: on the DeleteEvent of
   * the window that owns it (in pvbatch and pvserver each view's window borrows the process
   * window's context, vtkPVProcessWindow) or in the view's destructor; a pass that holds
   * nothing touches no window.
   */
  void ReleasePasses(vtkObject* = nullptr, unsigned long = 0, void* = nullptr);

protected:
  vtkPVLightScatteringView();
  ~vtkPVLightScatteringView() override;

  /// Makes IceT render empty images where the colour range pass is installed, then renders.
  void Render(bool interactive, bool skip_rendering) override;


private:
  vtkPVLightScatteringView(const vtkPVLightScatteringView&) = delete;
  void operator=(const vtkPVLightScatteringView&) = delete;

  vtkNew<vtkScatteringMedium> Medium;
  vtkNew<vtkPrefilteredScatteringPass> Prefiltered;
  vtkNew<vtkRayMarchedScatteringPass> RayMarched;
  vtkNew<vtkMinMaxScatteringPass> MinMax;
  vtkNew<vtkScatteringColorRangePass> ColorRange; // IceT's geometry pass, in parallel only
  bool ParallelColorRange = false;
  /// The window that owns the GL context, observed for its deletion (ReleasePasses).
  vtkWeakPointer<vtkRenderWindow> ContextOwner;
  unsigned long ContextOwnerObserver = 0;
  void WatchContextOwner();
  /// The light kit's key light; nullptr for a kit of another make.
  static vtkLight* FindKeyLight(vtkLightKit* kit);

  /// The tuning knobs as the properties set them, and the quality: given to the passes
  /// together (ApplySettings), so that the order the properties arrive in does not matter.
  vtkNew<vtkPrefilterSettings> Settings;
  int Preset = 3;
  void ApplySettings();

  vtkNew<vtkLight> Sun;
  vtkSmartPointer<vtkLight> KeyLight; // off while the Sun is on
  vtkNew<vtkImageData> LightTexture;
  bool HasLightTexture = false;
  /// The light the view gave LightTexture to, and the giving, before each render.
  vtkWeakPointer<vtkLight> PatternLight;
  void ProjectLightTexture();
  /// True where @p light's pattern is the view's LightTexture.
  bool GavePattern(vtkLight* light) const;
  int ScatteringMethod = 0;
};

#endif
