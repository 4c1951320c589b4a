// What vtkScatteringPass keeps between frames apart from its parameters (vtkScatteringPass::
// Host): its context, the scene's textures, the lights' states, the upsampling, the stage
// timer and the warnings given; and what its stage objects ask of it (pss::gl::StageHost) and
// the composite's view of its method (pss::gl::ScatteredFraction). Internal to the passes;
// C++ only.
#ifndef pssFramePassHost_h
#define pssFramePassHost_h

#include "vtkScatteringPass.h"

#include "Frame/Composite.h"
#include "Frame/DelegateTarget.h"
#include "Frame/LightState.h"
#include "Frame/StageHost.h"
#include "Frame/StageTimer.h"
#include "Frame/Upsampling.h"
#include "Stages/DensityTexture.h"
#include "Stages/vtkScatteringVolumeShadow.h"

#include "vtkSmartPointer.h"
#include "vtkOpenGLRenderWindow.h" // vtkWeakPointer converts to it
#include "vtkWeakPointer.h"

#include <memory>
#include <set>
#include <string>
#include <vector>

class vtkScatteringPass::Host
  : public pss::gl::StageHost
  , public pss::gl::ScatteredFraction
{
public:
  explicit Host(vtkScatteringPass* pass);

  vtkOpenGLRenderWindow* Context() override { return this->Window; }
  void BeginStage(const char* name) override;
  void EndStage() override { this->Timer.End(); }
  int ClampTextureSize(const char* what, int size, const FrameInput& frame) override;
  void WarnOnce(const std::string& message, const char* key = nullptr) override;
  void Error(const std::string& message) override;
  void ErrorOnce(const std::string& message, const std::string& key) override;

  // The composite's view of the method: the subclass's hooks.
  std::string Defines() override { return this->Pass->GetCompositeDefines(); }
  std::string Source() override { return this->Pass->GetScatteredFractionSource(); }
  void SetUniforms(vtkShaderProgram* program, const FrameInput& frame) override
  {
    this->Pass->SetScatteredFractionUniforms(program, frame);
  }
  void Finish() override { this->Pass->FinishComposite(); }

  /// The light the stages work on (made on first use).
  LightState& Current();

  /// The window whose context holds the pass's GL objects (the last frame's). Weak: a window
  /// deleted while the pass was not in it (the pass moved, or detached from its renderer)
  /// reads null, never freed memory; its DeleteEvent, which the pass observes, released the
  /// objects first while its context could still be made current.
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  unsigned long WindowObserver = 0; ///< the DeleteEvent observer's tag on Window
  /// Makes @p window the pass's (releasing what it held in another) and observes its deletion.
  void Watch(vtkOpenGLRenderWindow* window);
  void WindowDeleted(vtkObject* window, unsigned long, void*);
  pss::gl::DelegateTarget Scene; ///< the delegate's colour and depth
  /// Volumes' shadow casters, shared by every light's depth maps.
  vtkSmartPointer<vtkScatteringVolumeShadow> VolumeShadow;
  /// Each scattering light's maps, pattern, composite programs and method state.
  std::vector<std::unique_ptr<LightState>> Lights;
  int CurrentLight = 0;
  /// The lights share one: they composite one after the other.
  pss::gl::Upsampling Upsampling; ///< ImageSampleDistance > 1
  /// A density volume medium's grid and texture, which every light reads.
  pss::gl::DensityTexture Density;
  bool LastFrameUpsampled = false;
  std::set<std::string> Warned; ///< WarnOnce's keys since WarnedAtMTime
  vtkMTimeType WarnedAtMTime = 0;
  pss::gl::StageTimer Timer;

private:
  vtkScatteringPass* Pass;
};

#endif
