#include "vtkScatteringPass.h"

#include "vtkScatteringColorRangePass.h"
#include "vtkScatteringFrameReport.h"
#include "Frame/FrameInput.h"
#include "Frame/MethodState.h"
#include "Frame/Parameter.h"
#include "GL/GLObjects.h"
#include "vtkScatteringGeometry.h"
#include "Frame/PassHost.h"

#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkVolumeCollection.h"
#include "vtk_glew.h"

#include <glm/vec3.hpp>

#include <algorithm>

template <typename T>
void vtkScatteringPass::SetParameter(const char* name, T value, T min, T max, T& member)
{
  pss::SetParameter(this, name, value, min, max, member);
}
template void vtkScatteringPass::SetParameter<int>(
  const char*, int, int, int, int&);
template void vtkScatteringPass::SetParameter<double>(
  const char*, double, double, double, double&);

void vtkScatteringPass::SetMedium(vtkScatteringMedium* medium)
{
  if (!medium)
  {
    vtkErrorMacro("SetMedium(nullptr): a pass always has a medium; kept the one it has");
    return;
  }
  if (medium != this->Medium)
  {
    medium->Register(this);
    this->Medium->UnRegister(this);
    this->Medium = medium;
    this->Modified();
  }
}

vtkMTimeType vtkScatteringPass::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Medium->GetMTime());
}

void vtkScatteringPass::SetImageSampleDistance(int distance)
{
  this->SetParameter("ImageSampleDistance", distance, 1, 8, this->ImageSampleDistance);
}
void vtkScatteringPass::SetMaxDistance(double distance)
{
  this->SetParameter("MaxDistance", distance, 0.0, 1e30, this->MaxDistance);
}
void vtkScatteringPass::SetScatteringScale(double scale)
{
  this->SetParameter("ScatteringScale", scale, 0.0, 1e6, this->ScatteringScale);
}

vtkInformationKeyMacro(vtkScatteringPass, LIGHT_TEXTURE, ObjectBase);

vtkCxxSetObjectMacro(vtkScatteringPass, Controller, vtkMultiProcessController);

void vtkScatteringPass::SetLightTextureWidth(double width)
{
  this->SetParameter("LightTextureWidth", width, 0.0, 1e30, this->LightTextureWidth);
}

bool vtkScatteringPass::GradesVolumeShadows() const
{
  const bool parallel = this->Controller && this->Controller->GetNumberOfProcesses() > 1;
  return this->SupportsGradedVolumeShadows() && this->Medium->GetVolumeShadowMode() == vtkScatteringMedium::VOLUME_SHADOWS_GRADED &&
    !parallel;
}

void vtkScatteringPass::SetOutputMode(int mode)
{
  const int before = this->OutputMode;
  this->SetParameter("OutputMode", mode, int(OUTPUT_IMAGE), int(OUTPUT_HIERARCHY_STEPS), this->OutputMode);
  if (this->OutputMode == OUTPUT_HIERARCHY_STEPS && before != OUTPUT_HIERARCHY_STEPS &&
    !this->SupportsHierarchySteps())
  {
    vtkWarningMacro(<< this->GetClassName()
                    << " has no hierarchy: OUTPUT_HIERARCHY_STEPS writes the in-scattered light");
  }
}

vtkScatteringPass::Host::Host(vtkScatteringPass* pass)
  // Half float colour: a tone-mapping pass after this one gets the scene's full range.
  : Scene(GL_RGBA16F)
  , VolumeShadow(vtkSmartPointer<vtkScatteringVolumeShadow>::New())
  , Pass(pass)
{
}

void vtkScatteringPass::Host::BeginStage(const char* name)
{
  // A further light's stages carry its number: "light 2 shadow map".
  this->Timer.SetEnabled(this->Pass->Timing);
  this->Timer.Begin(
    this->CurrentLight > 0 ? "light " + std::to_string(this->CurrentLight + 1) + " " + name : name);
}

int vtkScatteringPass::Host::ClampTextureSize(const char* what, int size, const FrameInput& frame)
{
  if (size <= frame.MaxTextureSize)
  {
    return size;
  }
  this->WarnOnce(std::string(what) + " of " + std::to_string(size) +
      " texels is larger than the largest texture this OpenGL makes: clamped to " +
      std::to_string(frame.MaxTextureSize),
    what);
  return frame.MaxTextureSize;
}

void vtkScatteringPass::Host::WarnOnce(const std::string& message, const char* key)
{
  if (this->Warned.insert(key ? key : message).second)
  {
    vtkWarningWithObjectMacro(this->Pass, << message);
  }
}

void vtkScatteringPass::Host::Error(const std::string& message)
{
  vtkErrorWithObjectMacro(this->Pass, << message);
}

void vtkScatteringPass::Host::ErrorOnce(const std::string& message, const std::string& key)
{
  if (this->Warned.insert(key).second)
  {
    this->Error(message);
  }
}

vtkScatteringPass::vtkScatteringPass()
  : Internal(new Host(this))
  , LastFrame(vtkScatteringFrameReport::New())
  , Medium(vtkScatteringMedium::New())
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkScatteringPass::~vtkScatteringPass()
{
  // A window that outlives the pass would otherwise call a deleted pass on its deletion.
  if (this->Internal->Window)
  {
    this->ReleaseGraphicsResources(this->Internal->Window);
  }
  this->SetController(nullptr);
  this->LastFrame->Delete();
  this->Medium->UnRegister(this);
}

void vtkScatteringPass::Host::Watch(vtkOpenGLRenderWindow* window)
{
  if (this->Window == window)
  {
    return;
  }
  if (this->Window)
  {
    // Resources live in one context; a pass moved to another window starts afresh.
    this->Pass->ReleaseGraphicsResources(this->Window);
  }
  this->Window = window;
  this->WindowObserver =
    window ? window->AddObserver(vtkCommand::DeleteEvent, this, &Host::WindowDeleted) : 0;
}

void vtkScatteringPass::Host::WindowDeleted(vtkObject* window, unsigned long, void*)
{
  // The window is still whole (VTK fires DeleteEvent before its destructor runs), and so is
  // its context: the last moment the objects can be freed in it.
  this->Pass->ReleaseGraphicsResources(vtkWindow::SafeDownCast(window));
}

void vtkScatteringPass::ReportLastFrame()
{
  // The method's part is its first light's, which only a frame that scattered it has made.
  if (this->LastFrame->LightCount > 0)
  {
    this->ReportFrame(this->LastFrame);
  }
  const pss::gl::StageTimer& timer = this->Internal->Timer;
  for (int i = 0; i < timer.Count(); ++i)
  {
    this->LastFrame->Stages.push_back(
      { timer.Name(i), timer.Milliseconds(i), timer.WallMilliseconds(i), timer.QueryMilliseconds(i) });
  }
  this->LastFrame->StageTimerKind = timer.Kind();
}

void vtkScatteringPass::Render(const vtkRenderState* s)
{
  this->LastFrame->Clear();
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->Internal->Timer.Clear();
  if (!this->DelegatePass)
  {
    vtkWarningMacro("no delegate pass: nothing to render");
    this->ReportLastFrame();
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  this->Internal->Watch(window);
  if (this->GetMTime() != this->Internal->WarnedAtMTime)
  {
    // A parameter changed: the user is acting, and a condition that holds again deserves
    // its warning again.
    this->Internal->Warned.clear();
    this->Internal->WarnedAtMTime = this->GetMTime();
  }
  const pss::gl::Capabilities gl = pss::gl::QueryCapabilities();
  const int* actual = window->GetActualSize();
  if (actual[0] > gl.MaxTextureSize || actual[1] > gl.MaxTextureSize)
  {
    // The scene's colour and depth cannot be textures this large: the frame is the
    // delegate's own, without scattering.
    this->Internal->WarnOnce("the window (" + std::to_string(actual[0]) + "x" + std::to_string(actual[1]) +
        ") is larger than the largest texture this OpenGL makes (" +
        std::to_string(gl.MaxTextureSize) + "): rendering the scene without scattering",
      "window size");
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    this->ReportLastFrame();
    return;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);

  this->Internal->BeginStage("scene");
  this->NumberOfRenderedProps += this->Internal->Scene.Render(s, this->DelegatePass);
  vtkInformation* info = renderer->GetInformation();
  if (info->Has(vtkScatteringColorRangePass::COLOR_SCALE()))
  {
    // Under IceT the ranks' colours were divided by this to pass its 8 bits: restore them.
    this->Internal->Scene.MultiplyColor(float(info->Get(vtkScatteringColorRangePass::COLOR_SCALE())));
    info->Remove(vtkScatteringColorRangePass::COLOR_SCALE());
  }
  if (auto* depth = vtkTextureObject::SafeDownCast(info->Get(vtkScatteringColorRangePass::SCENE_DEPTH())))
  {
    // A blended composite carries no depth: the ranks' nearest surfaces, reduced.
    this->Internal->Scene.CopyDepthFrom(depth);
    info->Remove(vtkScatteringColorRangePass::SCENE_DEPTH());
  }
  this->Internal->EndStage();
  const int* viewport = this->Internal->Scene.GetLastViewport();
  const int x = viewport[0], y = viewport[1], width = viewport[2], height = viewport[3];

  // Said where it matters, so that a view holding every method can set the mode on each.
  if (this->Medium->GetVolumeShadowMode() == vtkScatteringMedium::VOLUME_SHADOWS_GRADED && renderer->GetVolumes()->GetNumberOfItems() > 0)
  {
    if (!this->SupportsGradedVolumeShadows())
    {
      this->Internal->WarnOnce(std::string(this->GetClassName()) +
          " marches binary visibility: its volumes cast VolumeShadowThreshold's binary shadow "
          "(the ray-marched and prefiltered passes grade them)",
        "graded unsupported");
    }
    else if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
    {
      // Each rank holds a piece of the volumes: their maps would need a product over the ranks.
      this->Internal->WarnOnce("graded volume shadows are made in serial views only so far: "
                               "in parallel the volumes cast VolumeShadowThreshold's binary shadow",
        "graded parallel");
    }
  }
  // The first light's frame decides whether the frame scatters; the others add theirs.
  const std::vector<vtkLight*> lights = vtkScatteringGeometry::FindScatteringLights(renderer);
  this->Internal->CurrentLight = 0;
  FrameInput frame;
  vtkLight* first = lights.empty() ? nullptr : lights[0];
  const bool scatter = this->MakeFrame(s, first, width, height, gl.MaxTextureSize, frame) &&
    (!frame.InScattering || this->PrepareScattering(s, frame));
  state->vtkglViewport(x, y, width, height);
  state->vtkglScissor(x, y, width, height);
  this->Internal->BeginStage("composite");
  if (scatter)
  {
    this->CompositeLight(frame);
  }
  else
  {
    // No scattering this frame: the scene as it is (or, scattering only, black).
    this->Internal->Scene.CopyToFramebuffer(this->ScatteringOnly());
  }
  this->Internal->EndStage();
  this->LastFrame->Scattered = scatter;
  this->LastFrame->LightCount = scatter && frame.InScattering ? 1 : 0;
  if (scatter && frame.InScattering)
  {
    this->ScatterFurtherLights(s, lights, gl.MaxTextureSize);
  }

  this->Internal->Timer.ReadQueries();
  this->ReportLastFrame();
  vtkOpenGLCheckErrorMacro("failed after Render");
}

bool vtkScatteringPass::GetCompositePlan(const FrameInput&, CompositePlan&)
{
  return false;
}

std::unique_ptr<vtkScatteringPass::MethodState> vtkScatteringPass::NewMethodState() const
{
  return nullptr;
}

double vtkScatteringPass::GetSurfaceShadingFactor()
{
  return vtkMath::Pi();
}

void vtkScatteringPass::ScatterFurtherLights(
  const vtkRenderState* s, const std::vector<vtkLight*>& lights, int maxTextureSize)
{
  const size_t count = std::min(lights.size(), size_t(MAXIMUM_NUMBER_OF_LIGHTS));
  if (lights.size() > count)
  {
    this->Internal->WarnOnce(std::to_string(lights.size()) + " lights are on: the first " +
        std::to_string(count) + " scatter (MAXIMUM_NUMBER_OF_LIGHTS), the others light the "
        "surfaces only",
      "lights");
  }
  const int* viewport = this->Internal->Scene.GetLastViewport();
  vtkOpenGLState* state = this->Internal->Window->GetState();
  for (size_t i = 1; i < count; ++i)
  {
    this->Internal->CurrentLight = int(i);
    FrameInput frame;
    const bool scatter =
      this->MakeFrame(s, lights[i], viewport[2], viewport[3], maxTextureSize, frame) &&
      frame.InScattering && this->PrepareScattering(s, frame);
    state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    state->vtkglScissor(viewport[0], viewport[1], viewport[2], viewport[3]);
    if (scatter)
    {
      this->Internal->BeginStage("composite");
      this->CompositeLight(frame);
      this->Internal->EndStage();
      ++this->LastFrame->LightCount;
    }
  }
  this->Internal->CurrentLight = 0;
}

bool vtkScatteringPass::MakeFrame(const vtkRenderState* s, vtkLight* light, int width,
  int height, int maxTextureSize, FrameInput& frame)
{
  pss::gl::FrameRequest request;
  request.State = s;
  request.Light = light;
  request.Width = width;
  request.Height = height;
  request.MaxTextureSize = maxTextureSize;
  vtkScatteringMedium* medium = this->Medium;
  request.AbsoluteExtinction = medium->GetExtinctionMode() == vtkScatteringMedium::EXTINCTION_ABSOLUTE;
  request.OpticalDepth = medium->GetOpticalDepth();
  request.Extinction = medium->GetExtinction();
  request.Albedo = medium->GetAlbedo();
  request.Anisotropy = medium->GetAnisotropy();
  request.HeightFog = medium->GetDensityMode() == vtkScatteringMedium::DENSITY_HEIGHT_FOG;
  request.ScaleHeight = medium->GetScaleHeight();
  request.FogBase = medium->GetHeightFogBase();
  const double* up = medium->GetHeightFogUp();
  request.FogUp = glm::dvec3(up[0], up[1], up[2]);
  request.DensityVolume = medium->GetDensityMode() == vtkScatteringMedium::DENSITY_VOLUME;
  request.DensityImage = medium->GetDensityVolume();
  request.DensityArray = medium->GetDensityArray();
  request.DensityScale = medium->GetDensityScale();
  request.OutsideDensity = medium->GetOutsideDensity();
  request.Density = &this->Internal->Density;
  request.MaxDistance = this->MaxDistance;
  request.ScatteringScale = this->ScatteringScale;
  request.ScatteringOnly = this->ScatteringOnly();
  vtkInformation* info = light ? light->GetInformation() : nullptr;
  request.PatternImage =
    info && info->Has(LIGHT_TEXTURE()) ? vtkImageData::SafeDownCast(info->Get(LIGHT_TEXTURE())) : nullptr;
  request.PatternWidth = this->LightTextureWidth;
  request.Pattern = &this->Internal->Current().Pattern;
  request.Controller = this->Controller;
  request.ParametersTime = double(this->GetMTime());
  request.PassName = this->GetClassName();
  request.SupportsPositionalLights = this->SupportsPositionalLights();
  request.FirstLight = this->Internal->CurrentLight == 0;
  const bool made = pss::gl::MakeFrameInput(*this->Internal, request, frame);
  if (request.FirstLight)
  {
    this->LastFrame->EffectiveExtinction = made ? frame.SigmaT : 0.0;
    this->LastFrame->ScaleHeight = made && frame.HeightFog ? frame.Fog.ScaleHeight : 0.0;
  }
  return made;
}

void vtkScatteringPass::CompositeLight(const FrameInput& frame)
{
  pss::gl::Composite::Parameters parameters;
  parameters.MaxDistance = this->MaxDistance;
  parameters.Anisotropy = this->Medium->GetAnisotropy();
  parameters.ImageSampleDistance = this->GetFrameSampleDistance(frame);
  parameters.ScatteringOnly = this->ScatteringOnly();
  parameters.Additive = this->Internal->CurrentLight > 0;
  if (!parameters.Additive)
  {
    this->LastFrame->ImageSampleDistance = parameters.ImageSampleDistance;
  }
  LightState& light = this->Internal->Current();
  const auto draw = [&] {
    this->Internal->LastFrameUpsampled = light.Composite.Draw(*this->Internal, frame, parameters,
      { this->Internal->Scene, this->Internal->Upsampling, light.Pattern, this->Internal->Density }, *this->Internal);
  };
  CompositePlan plan;
  if (parameters.Additive || !this->GetCompositePlan(frame, plan) || plan.Candidates.empty())
  {
    draw();
    return;
  }
  // The first light's composite writes every pixel, so each candidate's draw replaces the
  // last one's. A one-pixel scissor builds each program first, so that none is timed compiling.
  vtkOpenGLState* state = this->Internal->Window->GetState();
  const int* viewport = this->Internal->Scene.GetLastViewport();
  {
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglScissor(viewport[0], viewport[1], 1, 1);
    for (const std::function<void()>& candidate : plan.Candidates)
    {
      candidate();
      draw();
    }
    state->vtkglScissor(viewport[0], viewport[1], viewport[2], viewport[3]);
  }
  std::vector<double> seconds;
  for (const std::function<void()>& candidate : plan.Candidates)
  {
    candidate();
    seconds.push_back(pss::gl::FinishedSeconds(draw));
  }
  const int kept = plan.Keep(seconds);
  if (kept >= 0 && kept + 1 < int(plan.Candidates.size()))
  {
    plan.Candidates[kept]();
    draw();
  }
}

int vtkScatteringPass::ReadSilhouettePixelCount()
{
  return this->Internal->LastFrameUpsampled ? this->Internal->Upsampling.ReadSilhouetteCount() : -1;
}

pss::gl::StageHost& vtkScatteringPass::GetStageHost()
{
  return *this->Internal;
}

long long vtkScatteringPass::GetTextureMemoryBytes()
{
  long long bytes = this->Internal->Scene.Bytes() + this->Internal->Upsampling.Bytes() +
    this->Internal->Density.Bytes();
  for (const auto& light : this->Internal->Lights)
  {
    bytes += light->Bytes();
  }
  return bytes;
}

void vtkScatteringPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  // VTK calls this with the context current, or (ParaView tearing a view down) after the
  // context may be gone, or with another window than the one the objects were made in. They
  // are freed in their own window's context, made current for it. Without a frame since the
  // last release the pass holds nothing, and touches no window: the one VTK names may have
  // lost its context. VTK's own GL objects free themselves through their resource callbacks
  // when they are deleted; raw GL objects are deleted only with the context current, else
  // abandoned.
  vtkOpenGLRenderWindow* home = this->Internal->Window;
  if (!home)
  {
    return;
  }
  home->PushContext();
  const bool contextCurrent = home->IsCurrent();
  for (const auto& light : this->Internal->Lights)
  {
    light->Release(home, contextCurrent);
  }
  this->Internal->VolumeShadow->ReleaseGraphicsResources(home);
  this->Internal->Upsampling.Release(contextCurrent);
  this->Internal->Density.Release();
  this->Internal->LastFrameUpsampled = false;
  this->Internal->Scene.Release();
  this->Internal->Timer.Release(contextCurrent);
  home->PopContext();
  home->RemoveObserver(this->Internal->WindowObserver);
  this->Internal->Window = nullptr;
  this->Internal->WindowObserver = 0;
}

void vtkScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Medium:\n";
  this->Medium->PrintSelf(os, indent.GetNextIndent());
  os << indent << "MaxDistance: " << this->MaxDistance << "\n";
  os << indent << "ScatteringScale: " << this->ScatteringScale << "\n";
  static const char* const outputs[] = { "image", "in-scattering", "hierarchy steps" };
  os << indent << "OutputMode: " << outputs[this->OutputMode] << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "Timing: " << (this->Timing ? "On" : "Off") << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "LightTextureWidth: " << this->LightTextureWidth
     << (this->LightTextureWidth > 0.0 ? "" : " (0: the props' bounds' diagonal)") << "\n";
  os << indent << "LastFrame:\n";
  this->LastFrame->PrintSelf(os, indent.GetNextIndent());
}
