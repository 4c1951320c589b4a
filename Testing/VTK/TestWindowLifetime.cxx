// A pass outlives windows, and windows outlive passes, in any order a script or an application
// tears them down in (ParaView switches a view's method, keeping the passes it does not use;
// a Python script drops its window before its pass). For each method: the pass renders in a
// window, is detached from its renderer with its GL objects, the window is deleted, and the
// pass renders in a new window; a window is deleted while its pass still renders in it; the
// pass is deleted while its window lives and renders on. Each frame must scatter and be
// finite. Before the pass watched its window, its frame in an initialized second window
// released its objects against the deleted first one (AddressSanitizer: heap-use-after-free in
// ReleaseGraphicsResources); where a new window initialized, VTK released them against it
// instead, deleting GL names in a context that never made them.
#include "pssTestRendering.h"
#include "vtkMinMaxScatteringPass.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "vtkWeakPointer.h"

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

using namespace pss::test;

namespace
{
// One frame of the spheres with @p pass in a window of its own, the view kept alive as long as
// the caller keeps it. With @p initialized the window has rendered a frame with another pass
// first, so that VTK does not release the renderer's passes when it initializes its context:
// the pass meets the window as ParaView's view meets a method switched to.
std::unique_ptr<ScatteringView> RenderIn(vtkScatteringPass* pass, const std::string& what, bool initialized)
{
  auto view = std::make_unique<ScatteringView>();
  vtkNew<vtkRayMarchedScatteringPass> other;
  view->Setup("spheres", initialized ? static_cast<vtkScatteringPass*>(other) : pass, 96, 54);
  if (initialized)
  {
    view->Render();
    view->Attach(pass, 96, 54);
  }
  vtkSmartPointer<vtkImageData> image = view->Render();
  Check(pass->GetLastFrame()->GetScattered(), (what + ": the frame scatters").c_str());
  Check(Finite(image) && MaxValue(image) > 0.0, (what + ": a finite, lit image").c_str());
  return view;
}
} // namespace

int main()
{
  const std::function<vtkSmartPointer<vtkScatteringPass>()> makers[] = {
    [] { return vtkSmartPointer<vtkPrefilteredScatteringPass>::New(); },
    [] { return vtkSmartPointer<vtkMinMaxScatteringPass>::New(); },
    [] { return vtkSmartPointer<vtkRayMarchedScatteringPass>::New(); },
  };
  for (const auto& make : makers)
  {
    vtkSmartPointer<vtkScatteringPass> pass = make();
    const std::string name = pass->GetClassName();

    // Detached with its objects, then its window deleted: the pass moves on to a new window.
    {
      std::unique_ptr<ScatteringView> first = RenderIn(pass, name + " in its first window", false);
      first->Capture->SetDelegatePass(nullptr); // the renderer no longer reaches the pass
      vtkWeakPointer<vtkRenderWindow> window = first->Window.GetPointer();
      first.reset();
      Check(!window, (name + ": the first window is deleted").c_str());
    }
    std::unique_ptr<ScatteringView> second = RenderIn(pass, name + " after its window was deleted", true);

    // Its window deleted while the pass is still its renderer's: VTK releases it on the way.
    second.reset();
    std::unique_ptr<ScatteringView> third = RenderIn(pass, name + " in a third window", true);

    // The pass deleted first: the window must not call it when it goes.
    third->Capture->SetDelegatePass(nullptr);
    third->Pass = nullptr;
    pass = nullptr;
    third->Window->Render();
    third.reset();
    std::printf("%s: four windows and the pass torn down in three orders\n", name.c_str());
  }
  return Failures() != 0;
}
