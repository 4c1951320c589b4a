#include "vtkPVLightScatteringView.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkRenderer.h"
#include "vtkRenderWindow.h"
#include "vtkObjectFactory.h"
#include "vtkCommand.h"
#include "vtkPVProcessWindow.h"
#include "vtkProcessModule.h"
#include "vtkMinMaxScatteringPass.h"
#include "vtkMultiProcessController.h"
#include "vtkPVDefaultPass.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkPrefilterSettings.h"
#include "vtkScatteringMedium.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"
#include "vtkScatteringColorRangePass.h"
#include "vtkScatteringGeometry.h"
#include "vtkScatteringImageIO.h"

#include <string>
#include <vector>


vtkStandardNewMacro(vtkPVLightScatteringView);

vtkPVLightScatteringView::vtkPVLightScatteringView()
{
  this->Sun->SetLightTypeToSceneLight();
  this->Sun->SetPositional(false);
  this->SetSunDirection(-0.3, -0.85, -0.43);
  // The light kit less its key light shades a white surface up to 0.40 (docs/physics.md).
  this->Sun->SetIntensity(0.6);
  this->AddLight(this->Sun);
  // While the sun is on it takes the place of the light kit's key light (SetSunIntensity).
  this->KeyLight = FindKeyLight(this->LightKit);
  if (!this->KeyLight)
  {
    vtkWarningMacro("unexpected light kit: the sun is added to all of it");
  }
  this->SetSunEnabled(1);
  // One medium for every method, so that switching the method compares like with like.
  this->Prefiltered->SetMedium(this->Medium);
  this->RayMarched->SetMedium(this->Medium);
  this->MinMax->SetMedium(this->Medium);
  // ParaView sets the pass's delegate (its camera pass and the geometry). In parallel that
  // delegate composites the ranks' images through IceT, and the pass needs the composited
  // depth as well as the colour.
  this->SynchronizedRenderers->SetImageProcessingPass(this->Prefiltered);
  this->SynchronizedRenderers->SetUseDepthBuffer(true);
  // IceT reads each rank's colour in 8 bits: under MPI the colour range pass renders the
  // rank's geometry in float and scales it into [0, 1] first (vtkScatteringColorRangePass).
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    vtkNew<vtkPVDefaultPass> geometry;
    this->ColorRange->SetDelegatePass(geometry);
    this->SynchronizedRenderers->SetRenderPass(this->ColorRange);
    this->ParallelColorRange = true;
  }
}

vtkPVLightScatteringView::~vtkPVLightScatteringView()
{
  // The passes' GL objects go now while the context's owner lives; if it went first, they
  // went with it (ReleasePasses). Either way nothing is left for the base view's destructor,
  // which releases its renderer's passes only after the context may be gone: a texture freed
  // then would make a window current that is gone.
  if (this->ContextOwner)
  {
    this->ReleasePasses();
    this->ContextOwner->RemoveObserver(this->ContextOwnerObserver);
  }
  // A Light Inspector light outlives the view: it keeps no pattern of the view's.
  if (this->PatternLight && this->GavePattern(this->PatternLight))
  {
    this->PatternLight->GetInformation()->Remove(vtkScatteringPass::LIGHT_TEXTURE());
  }
  this->RemoveLight(this->Sun);
}

void vtkPVLightScatteringView::WatchContextOwner()
{
  // In pvbatch and pvserver each view's window is an offscreen one that borrows the process
  // window's context; in the client (pvpython, the GUI) the view's window owns its own.
  vtkRenderWindow* owner = this->GetRenderWindow();
  vtkProcessModule* pm = vtkProcessModule::GetProcessModule();
  if (pm && pm->GetProcessType() != vtkProcessModule::PROCESS_CLIENT && vtkPVProcessWindow::GetRenderWindow())
  {
    owner = vtkPVProcessWindow::GetRenderWindow();
  }
  if (owner == this->ContextOwner)
  {
    return;
  }
  if (this->ContextOwner)
  {
    this->ContextOwner->RemoveObserver(this->ContextOwnerObserver);
  }
  this->ContextOwner = owner;
  this->ContextOwnerObserver =
    owner ? owner->AddObserver(vtkCommand::DeleteEvent, this, &vtkPVLightScatteringView::ReleasePasses) : 0;
}

void vtkPVLightScatteringView::ReleasePasses(vtkObject*, unsigned long, void*)
{
  // Each pass makes its own window's context current for it (vtkScatteringPass::
  // ReleaseGraphicsResources); a pass that holds nothing touches no window.
  vtkRenderWindow* window = this->GetRenderWindow();
  this->Prefiltered->ReleaseGraphicsResources(window);
  this->RayMarched->ReleaseGraphicsResources(window);
  this->MinMax->ReleaseGraphicsResources(window);
  this->ColorRange->ReleaseGraphicsResources(window);
}

void vtkPVLightScatteringView::SetScatteringMethod(int method)
{
  method = method == 1 || method == 2 ? method : 0;
  if (method != this->ScatteringMethod)
  {
    this->ScatteringMethod = method;
    this->SynchronizedRenderers->SetImageProcessingPass(this->GetScatteringPass());
    this->Modified();
  }
}

vtkScatteringPass* vtkPVLightScatteringView::GetScatteringPass()
{
  return this->ScatteringMethod == 1 ? static_cast<vtkScatteringPass*>(this->RayMarched)
    : this->ScatteringMethod == 2     ? static_cast<vtkScatteringPass*>(this->MinMax)
                                      : static_cast<vtkScatteringPass*>(this->Prefiltered);
}

#define pssForwardToMedium(Name, Type)                                                          \
  void vtkPVLightScatteringView::Set##Name(Type value) { this->Medium->Set##Name(value); }
pssForwardToMedium(ExtinctionMode, int);
pssForwardToMedium(OpticalDepth, double);
pssForwardToMedium(Extinction, double);
pssForwardToMedium(DensityMode, int);
pssForwardToMedium(ScaleHeight, double);
pssForwardToMedium(HeightFogBase, double);
pssForwardToMedium(DensityScale, double);
pssForwardToMedium(OutsideDensity, double);
pssForwardToMedium(Albedo, double);
pssForwardToMedium(Anisotropy, double);
pssForwardToMedium(VolumeShadowThreshold, double);
pssForwardToMedium(VolumeShadowMode, int);
#undef pssForwardToMedium
void vtkPVLightScatteringView::SetHeightFogUp(double x, double y, double z)
{
  this->Medium->SetHeightFogUp(x, y, z);
}

// The rendering parameters: the same on every pass.
#define pssForwardToBoth(Name, Type)                                                            \
  void vtkPVLightScatteringView::Set##Name(Type value)                                          \
  {                                                                                              \
    this->Prefiltered->Set##Name(value);                                                         \
    this->RayMarched->Set##Name(value);                                                          \
    this->MinMax->Set##Name(value);                                                              \
  }
pssForwardToBoth(MaxDistance, double);
pssForwardToBoth(ScatteringScale, double);
pssForwardToBoth(ImageSampleDistance, int);
#undef pssForwardToBoth

void vtkPVLightScatteringView::SetScatteringOnly(int value)
{
  const int mode = value ? vtkScatteringPass::OUTPUT_IN_SCATTERING : vtkScatteringPass::OUTPUT_IMAGE;
  this->Prefiltered->SetOutputMode(mode);
  this->RayMarched->SetOutputMode(mode);
  this->MinMax->SetOutputMode(mode);
}

// The knobs: each property changes the view's settings, which go to the passes as a whole.
#define pssSetting(Name, Type, Arg)                                                           \
  void vtkPVLightScatteringView::Set##Name(Type value)                                      \
  {                                                                                          \
    this->Settings->Set##Name(Arg);                                                          \
    this->ApplySettings();                                                                   \
  }
pssSetting(NumberOfCoefficients, int, value);
pssSetting(StoragePrecision, int, value);
pssSetting(NumberOfRegions, int, value);
pssSetting(RingingSuppression, int, value != 0);
pssSetting(LanczosSigma, int, value != 0);
pssSetting(DepthOffset, double, value);
pssSetting(MaximumPieces, int, value);
pssSetting(EpipoleDiscRadius, double, value);
pssSetting(EpipoleDiscSteps, int, value);
pssSetting(Rectification, int, value);
#undef pssSetting

void vtkPVLightScatteringView::SetShadowMapSize(int columns, int rows)
{
  this->Settings->SetShadowMapSize(columns, rows);
  this->ApplySettings();
  this->RayMarched->SetShadowMapSize(columns, rows);
}

void vtkPVLightScatteringView::SetStepCount(int value)
{
  this->RayMarched->SetStepCount(value);
}

void vtkPVLightScatteringView::SetPreset(int preset)
{
  this->Preset = preset;
  this->ApplySettings();
}

void vtkPVLightScatteringView::SetTimedMethodChoice(int enabled)
{
  this->Prefiltered->SetTimedMethodChoice(enabled != 0);
}

void vtkPVLightScatteringView::ApplySettings()
{
  this->MinMax->SetSettings(this->Settings);
  // The settings first (they select Custom), then the quality: the adaptive one keeps their
  // disc and reconstruction, a preset their disc.
  this->Prefiltered->SetSettings(this->Settings);
  switch (this->Preset)
  {
    case vtkPrefilteredScatteringPass::QUALITY_CUSTOM:
    case -1: // Custom's value in states saved before it was the pass's
      break;
    case vtkPrefilteredScatteringPass::QUALITY_FAST:
    case vtkPrefilteredScatteringPass::QUALITY_BALANCED:
    case vtkPrefilteredScatteringPass::QUALITY_ACCURATE:
      this->Prefiltered->SetQuality(this->Preset);
      break;
    default:
      this->Prefiltered->SetQualityToAdaptive();
  }
}

vtkLight* vtkPVLightScatteringView::FindKeyLight(vtkLightKit* kit)
{
  // vtkLightKit exposes no lights of its own: they are read from a scratch renderer, in the
  // order vtkLightKit::AddLightsToRenderer adds them (head, key, fill, back, back).
  vtkNew<vtkRenderer> scratch;
  kit->AddLightsToRenderer(scratch);
  vtkLightCollection* lights = scratch->GetLights();
  return lights->GetNumberOfItems() == 5 ? vtkLight::SafeDownCast(lights->GetItemAsObject(1))
                                         : nullptr;
}

int vtkPVLightScatteringView::GetCoefficientsInUse()
{
  return this->Prefiltered->GetLastFrame()->GetCoefficients();
}

int vtkPVLightScatteringView::GetRayMarchedInUse()
{
  return this->Prefiltered->GetLastFrame()->GetRayMarched() ? 1 : 0;
}

int vtkPVLightScatteringView::GetMinMaxInUse()
{
  return this->Prefiltered->GetLastFrame()->GetMinMax() ? 1 : 0;
}

int* vtkPVLightScatteringView::GetShadowMapSizeInUse()
{
  return this->Prefiltered->GetLastFrame()->GetShadowMapSize();
}

void vtkPVLightScatteringView::Render(bool interactive, bool skip_rendering)
{
  // The colour range pass reduces over the ranks each frame: IceT must draw on every rank,
  // those with nothing in view too. The base view resets the flag on each update.
  this->RenderEmptyImages = this->RenderEmptyImages || this->ParallelColorRange;
  // Ordered compositing (volumes, translucency) blends the ranks' colour and carries no depth:
  // the colour range pass reduces it instead, and IceT is not asked for a depth it lacks.
  const bool blended = this->ParallelColorRange && this->GetUseOrderedCompositing();
  this->ColorRange->SetReduceDepth(blended);
  this->SynchronizedRenderers->SetUseDepthBuffer(!blended);
  this->WatchContextOwner();
  this->ProjectLightTexture();
  this->Superclass::Render(interactive, skip_rendering);
}

void vtkPVLightScatteringView::ProjectLightTexture()
{
  // The first light that scatters projects the pattern, as the user's lights come and go;
  // one with a pattern of its own keeps it.
  const std::vector<vtkLight*> lights =
    vtkScatteringGeometry::FindScatteringLights(this->GetRenderer());
  vtkLight* light = this->HasLightTexture && !lights.empty() ? lights[0] : nullptr;
  if (light && light->GetInformation()->Has(vtkScatteringPass::LIGHT_TEXTURE()) &&
    !this->GavePattern(light))
  {
    light = nullptr;
  }
  if (this->PatternLight && this->PatternLight != light && this->GavePattern(this->PatternLight))
  {
    this->PatternLight->GetInformation()->Remove(vtkScatteringPass::LIGHT_TEXTURE());
  }
  if (light)
  {
    light->GetInformation()->Set(vtkScatteringPass::LIGHT_TEXTURE(), this->LightTexture);
  }
  this->PatternLight = light;
}

bool vtkPVLightScatteringView::GavePattern(vtkLight* light) const
{
  return light->GetInformation()->Get(vtkScatteringPass::LIGHT_TEXTURE()) ==
    this->LightTexture.GetPointer();
}

void vtkPVLightScatteringView::SetSunEnabled(int enabled)
{
  this->Sun->SetSwitch(enabled != 0);
  if (this->KeyLight)
  {
    this->KeyLight->SetSwitch(enabled == 0);
  }
}

void vtkPVLightScatteringView::SetSunDirection(double x, double y, double z)
{
  // A directional light travels from its position towards its focal point.
  this->Sun->SetPosition(-x, -y, -z);
  this->Sun->SetFocalPoint(0.0, 0.0, 0.0);
}

void vtkPVLightScatteringView::SetSunIntensity(double intensity)
{
  this->Sun->SetIntensity(intensity);
}

void vtkPVLightScatteringView::SetSunColor(double r, double g, double b)
{
  this->Sun->SetColor(r, g, b);
}

void vtkPVLightScatteringView::SetLightTextureFileName(const char* fileName)
{
  this->HasLightTexture = false;
  if (fileName && *fileName)
  {
    vtkNew<vtkScatteringImageIO> io;
    if (io->Read(fileName, this->LightTexture))
    {
      this->LightTexture->Modified();
      this->HasLightTexture = true;
    }
    else
    {
      vtkErrorMacro("cannot read the light texture '" << fileName << "': the light projects none");
    }
  }
}

void vtkPVLightScatteringView::SetLightTextureWidth(double width)
{
  this->Prefiltered->SetLightTextureWidth(width);
  this->RayMarched->SetLightTextureWidth(width);
  this->MinMax->SetLightTextureWidth(width);
}


void vtkPVLightScatteringView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Sun: "
     << (this->Sun->GetSwitch() ? "on, the light kit's key light off" : "off")
     << ", intensity " << this->Sun->GetIntensity() << "\n";
  os << indent << "ScatteringMethod: "
     << (this->ScatteringMethod == 1 ? "ray-marched" : this->ScatteringMethod == 2 ? "min-max" : "prefiltered")
     << "\n";
  this->GetScatteringPass()->PrintSelf(os, indent.GetNextIndent());
}
